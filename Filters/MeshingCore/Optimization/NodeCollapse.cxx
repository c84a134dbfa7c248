#include "NodeCollapse.h"

#include "ParallelFor.h"
#include "Predicates.h"
#include "Quality.h"
#include "TetAdjacency.h"

#include <algorithm>
#include <cstdint>
#include <limits>

namespace afm
{
namespace
{

using Tet = std::array<int, 4>;

// The quality the optimizer's targets count tets above (S >= 0.8).
constexpr double kGood = 0.8;

// One thread's buffers, reused from candidate to candidate.
struct CollapseScratch
{
  std::vector<int> neighbours;
  std::vector<std::uint64_t> faces; // link edges as keys (interior)
  std::vector<Tet> trial;
};

struct Collapser
{
  const std::vector<Eigen::Vector3d>& points;
  const std::vector<Tet>& tets;
  NodeTets adj;
  std::vector<double> tetS;
  std::vector<char> touched;
  double meshMean = 1, meshFraction = 1; // the reference mean S and fraction >= kGood

  const Eigen::Vector3d& p(int v) const { return points[static_cast<std::size_t>(v)]; }
  const int* begin(int v) const
  {
    return adj.ids.data() + adj.offsets[static_cast<std::size_t>(v)];
  }
  const int* end(int v) const
  {
    return adj.ids.data() + adj.offsets[static_cast<std::size_t>(v) + 1];
  }
  double quality(const Tet& t) const { return tetRadiusRatio(p(t[0]), p(t[1]), p(t[2]), p(t[3])); }
  bool positive(const Tet& t) const { return orient3d(p(t[0]), p(t[1]), p(t[2]), p(t[3])) > 0; }

  // True when every face of a's star through a is shared by two tets of the star: a is on no
  // boundary face (and its link is closed). Each face is the edge of the link opposite a, as
  // one 64-bit key (min << 32 | max: the keys sort as the pairs), so the sort is of integers.
  bool interior(int a, std::vector<std::uint64_t>& faces) const
  {
    faces.clear();
    for (const int* it = begin(a); it != end(a); ++it)
    {
      const Tet& t = tets[static_cast<std::size_t>(*it)];
      std::array<int, 3> others{};
      std::size_t m = 0;
      for (int v : t)
        if (v != a)
          others[m++] = v;
      for (int k = 0; k < 3; ++k)
      {
        const int x = others[static_cast<std::size_t>(k)],
                  y = others[static_cast<std::size_t>((k + 1) % 3)];
        faces.push_back(static_cast<std::uint64_t>(std::min(x, y)) << 32 |
                        static_cast<std::uint32_t>(std::max(x, y)));
      }
    }
    std::sort(faces.begin(), faces.end());
    for (std::size_t i = 0; i < faces.size(); i += 2)
      if (i + 1 >= faces.size() || faces[i] != faces[i + 1] ||
          (i + 2 < faces.size() && faces[i + 2] == faces[i]))
        return false;
    return true;
  }

  // The best collapse of a: the neighbour b whose new tets (a's star without the tets of edge ab,
  // a replaced by b) are all positive, have the highest worst S above `bound`, and do not lower
  // the mesh's mean S or fraction >= kGood (to first order). Returns that worst S (`bound` when
  // none beats it); the new tets go to `out`.
  double bestCollapse(int a, double bound, std::vector<Tet>& out, CollapseScratch& scratch) const
  {
    std::vector<int>& neighbours = scratch.neighbours;
    std::vector<Tet>& trial = scratch.trial;
    neighbours.clear();
    for (const int* it = begin(a); it != end(a); ++it)
      for (int v : tets[static_cast<std::size_t>(*it)])
        if (v != a)
          neighbours.push_back(v);
    std::sort(neighbours.begin(), neighbours.end());
    neighbours.erase(std::unique(neighbours.begin(), neighbours.end()), neighbours.end());
    int oldBelow = 0;
    double oldSum = 0;
    for (const int* it = begin(a); it != end(a); ++it)
    {
      oldBelow += tetS[static_cast<std::size_t>(*it)] < kGood ? 1 : 0;
      oldSum += tetS[static_cast<std::size_t>(*it)];
    }
    const int oldCount = static_cast<int>(end(a) - begin(a));
    double best = bound;
    for (int b : neighbours)
    {
      trial.clear();
      double newMin = 1;
      int newBelow = 0;
      double newSum = 0;
      for (const int* it = begin(a); it != end(a) && newMin > best; ++it)
      {
        Tet t = tets[static_cast<std::size_t>(*it)];
        if (std::find(t.begin(), t.end(), b) != t.end())
          continue; // a tet of edge ab: it disappears
        *std::find(t.begin(), t.end(), a) = b;
        const double q = quality(t);
        newMin = std::min(newMin, q);
        newBelow += q < kGood ? 1 : 0;
        newSum += q;
        trial.push_back(t);
      }
      if (!(newMin > best))
        continue;
      // The collapse removes k tets: to first order it lowers neither a mesh's mean S nor its
      // fraction of tets >= kGood, when those are the references, if the sum of S and the number
      // of tets >= kGood of the star drop by at most k times them.
      const int k = oldCount - static_cast<int>(trial.size());
      const int aboveChange = (static_cast<int>(trial.size()) - newBelow) - (oldCount - oldBelow);
      if (newSum - oldSum < -k * meshMean || aboveChange < -k * meshFraction)
        continue;
      // S > 0 in floating point does not prove the orientation.
      if (!std::all_of(trial.begin(), trial.end(), [&](const Tet& t) { return positive(t); }))
        continue;
      best = newMin;
      out = trial;
    }
    return best;
  }
};

} // namespace

int collapseNodesSweep(const std::vector<Eigen::Vector3d>& points,
                       std::vector<std::array<int, 4>>& tets,
                       std::vector<int>& origin,
                       const std::vector<bool>& fixed,
                       std::vector<char>& removed,
                       std::vector<char>* activeNodes,
                       double qualityCutoff,
                       double referenceMeanS,
                       double referenceFraction,
                       int threads)
{
  Collapser c{ points,
               tets,
               buildNodeTets(static_cast<int>(points.size()), tets),
               tetRadiusRatios(points, tets, threads),
               {} };
  c.touched.assign(tets.size(), 0);
  c.meshMean = referenceMeanS;
  c.meshFraction = referenceFraction;

  // Candidates: free nodes with a tet below the cutoff, worst star first.
  std::vector<std::pair<double, int>> order;
  for (int v = 0; v < static_cast<int>(points.size()); ++v)
  {
    const std::size_t sv = static_cast<std::size_t>(v);
    if (fixed[sv] || removed[sv] || c.begin(v) == c.end(v) || (activeNodes && !(*activeNodes)[sv]))
      continue;
    double worst = std::numeric_limits<double>::infinity();
    for (const int* it = c.begin(v); it != c.end(v); ++it)
      worst = std::min(worst, c.tetS[static_cast<std::size_t>(*it)]);
    if (worst < qualityCutoff)
      order.emplace_back(worst, v);
  }
  std::sort(order.begin(), order.end());

  // A candidate's collapse depends only on its star, which stays as it was for as long as the
  // candidate can be taken (a taken star marks its tets): so all candidates are evaluated at
  // once on all threads, then taken in order, the one-thread result bit for bit.
  constexpr std::size_t kBlock = std::size_t(1) << 15; // bounds the evaluations' memory
  std::vector<std::vector<Tet>> collapses;             // a candidate's new tets; empty: no collapse
  std::vector<Tet> created;
  // Nodes of the new tets, and candidates skipped because a collapse this sweep took a tet of
  // their star (those are nodes of new tets too: every node of a's link is).
  std::vector<int> retry;
  int count = 0;
  for (std::size_t blockStart = 0; blockStart < order.size(); blockStart += kBlock)
  {
    const std::size_t blockSize = std::min(kBlock, order.size() - blockStart);
    collapses.assign(blockSize, {});
    parallelFor(blockSize,
                threads,
                256,
                [&](std::size_t first, std::size_t last)
                {
                  CollapseScratch scratch;
                  for (std::size_t i = first; i < last; ++i)
                  {
                    const auto& [worst, a] = order[blockStart + i];
                    // bestCollapse writes collapses[i] only when a collapse beats `worst`.
                    if (c.interior(a, scratch.faces))
                      c.bestCollapse(a, worst, collapses[i], scratch);
                  }
                });
    for (std::size_t i = 0; i < blockSize; ++i)
    {
      const int a = order[blockStart + i].second;
      if (std::any_of(c.begin(a),
                      c.end(a),
                      [&](int t) { return c.touched[static_cast<std::size_t>(t)] != 0; }))
      {
        retry.push_back(a);
        continue;
      }
      if (collapses[i].empty())
        continue;
      for (const int* it = c.begin(a); it != c.end(a); ++it)
        c.touched[static_cast<std::size_t>(*it)] = 1;
      removed[static_cast<std::size_t>(a)] = 1;
      created.insert(created.end(), collapses[i].begin(), collapses[i].end());
      ++count;
    }
  }
  if (activeNodes)
  {
    std::fill(activeNodes->begin(), activeNodes->end(), 0);
    for (const Tet& t : created)
      for (int v : t)
        (*activeNodes)[static_cast<std::size_t>(v)] = 1;
    for (int v : retry)
      (*activeNodes)[static_cast<std::size_t>(v)] = 1;
  }
  if (created.empty())
    return count;

  replaceTouchedTets(tets, origin, c.touched, created);
  return count;
}

std::vector<int> compactNodes(std::vector<Eigen::Vector3d>& points,
                              std::vector<std::array<int, 4>>& tets,
                              const std::vector<char>& removed)
{
  std::vector<int> nodeOrigin, newIndex(points.size(), -1);
  nodeOrigin.reserve(points.size());
  std::size_t n = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!removed[i])
    {
      newIndex[i] = static_cast<int>(n);
      nodeOrigin.push_back(static_cast<int>(i));
      points[n++] = points[i];
    }
  points.resize(n);
  for (Tet& t : tets)
    for (int& v : t)
      v = newIndex[static_cast<std::size_t>(v)];
  return nodeOrigin;
}

} // namespace afm
