#include "EdgeFaceSwaps.h"

#include "ParallelFor.h"
#include "Predicates.h"
#include "Quality.h"
#include "TetAdjacency.h"

#include <algorithm>

namespace afm
{
namespace
{

using Tet = std::array<int, 4>;

constexpr int kEdges[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };

// What a tet's candidates give: the best swap (kind -1: none), its removed and new tets.
struct SwapPlan
{
  int kind = -1; // 0: 3-2, 1: edge removal, 2: 2-3
  std::vector<Tet> created;
  std::vector<int> removed;
};

// One thread's buffers, reused from candidate to candidate.
struct SwapScratch
{
  std::vector<int> edge, around;
  std::vector<Tet> fan, trial;
};

struct Swapper
{
  const std::vector<Eigen::Vector3d>& points;
  const std::vector<Tet>& tets;
  NodeTets adj;
  std::vector<char> touched;
  std::vector<double> tetS; // S of every input tet, asked for once per edge and face
  std::vector<Tet> created;

  const Eigen::Vector3d& p(int v) const { return points[static_cast<std::size_t>(v)]; }
  const Tet& tet(int t) const { return tets[static_cast<std::size_t>(t)]; }
  double quality(const Tet& t) const { return tetRadiusRatio(p(t[0]), p(t[1]), p(t[2]), p(t[3])); }
  double oldS(int t) const { return tetS[static_cast<std::size_t>(t)]; }
  bool positive(const Tet& t) const { return orient3d(p(t[0]), p(t[1]), p(t[2]), p(t[3])) > 0; }
  static bool has(const Tet& t, int v) { return std::find(t.begin(), t.end(), v) != t.end(); }

  // Tets containing both a and b: the intersection of two ascending lists.
  const std::vector<int>& edgeTets(int a, int b, std::vector<int>& out) const
  {
    out.clear();
    const int* ia = adj.ids.data() + adj.offsets[static_cast<std::size_t>(a)];
    const int* ea = adj.ids.data() + adj.offsets[static_cast<std::size_t>(a) + 1];
    const int* ib = adj.ids.data() + adj.offsets[static_cast<std::size_t>(b)];
    const int* eb = adj.ids.data() + adj.offsets[static_cast<std::size_t>(b) + 1];
    std::set_intersection(ia, ea, ib, eb, std::back_inserter(out));
    return out;
  }

  // The tets of a candidate are ordered by (S, index); a candidate is tried from its worst tet
  // only, so each is tried once per sweep, and every candidate of tet t has the old worst S S(t).
  bool worse(int t, int r) const { return oldS(t) < oldS(r) || (oldS(t) == oldS(r) && t < r); }

  // Removal of interior edge (a,b) whose tets `around` form a closed ring of 3..kMaxRing tets:
  // the ring polygon is triangulated as a fan from one of its nodes and every triangle joined
  // to a and b (3-2 for three ring nodes, 4-4 for four). The fan with the best worst S above
  // `bound` goes to `out`; returns its worst S, or `bound` when none beats it.
  static constexpr std::size_t kMaxRing = 6;
  double edgeRemoval(const std::vector<int>& around,
                     int a,
                     int b,
                     double bound,
                     std::vector<Tet>& out,
                     std::vector<Tet>& fan) const
  {
    const std::size_t n = around.size();
    // Each tet gives the ordered pair (x,y) with (a,b,x,y) positive; chained, the pairs give the
    // ring in one direction. A boundary edge does not close its chain.
    std::array<std::array<int, 2>, kMaxRing> pairs{};
    for (std::size_t i = 0; i < n; ++i)
    {
      std::array<int, 2> xy{};
      std::size_t m = 0;
      for (int v : tet(around[i]))
        if (v != a && v != b)
          xy[m++] = v;
      if (orient3d(p(a), p(b), p(xy[0]), p(xy[1])) < 0)
        std::swap(xy[0], xy[1]);
      pairs[i] = xy;
    }
    std::array<int, kMaxRing + 1> ring{};
    ring[0] = pairs[0][0];
    ring[1] = pairs[0][1];
    std::size_t len = 2;
    std::array<char, kMaxRing> used{};
    used[0] = 1;
    while (len < n + 1)
    {
      std::size_t next = n;
      for (std::size_t i = 0; i < n; ++i)
        if (!used[i] && pairs[i][0] == ring[len - 1])
          next = i;
      if (next == n)
        return bound;
      used[next] = 1;
      ring[len++] = pairs[next][1];
    }
    if (ring[n] != ring[0])
      return bound;

    // With this ring direction a lies below every ring-ordered triangle and b above: the new
    // tets (y,x,z,a) and (x,y,z,b) must all be positive (exact), which makes them a valid
    // triangulation of the same cavity. With three ring nodes there is one fan (the 3-2 swap).
    double bestMin = bound;
    for (std::size_t apex = 0; apex < (n == 3 ? 1 : n); ++apex)
    {
      fan.clear();
      double fanMin = 1;
      for (std::size_t i = 1; i + 1 < n && fanMin > bestMin; ++i)
      {
        int x = ring[apex], y = ring[(apex + i) % n], z = ring[(apex + i + 1) % n];
        Tet ta{ y, x, z, a }, tb{ x, y, z, b };
        fanMin = std::min({ fanMin, quality(ta), quality(tb) });
        if (!(fanMin > bestMin))
          break;
        if (!positive(ta) || !positive(tb))
        {
          fanMin = 0;
          break;
        }
        fan.push_back(ta);
        fan.push_back(tb);
      }
      if (fanMin > bestMin)
      {
        bestMin = fanMin;
        out = fan;
      }
    }
    return bestMin;
  }

  // 2-3 on the face of tet t opposite its local node k, when t is the worse of the two tets
  // sharing the face: the three new tets go to `out`, their worst S is returned (`bound` when
  // not better). `neighbor` gets the other tet. Tets marked in `busy` (when given) take no part.
  double twoThree(int t,
                  int k,
                  double bound,
                  const std::vector<char>* busy,
                  std::vector<Tet>& out,
                  int& neighbor,
                  std::vector<int>& edge) const
  {
    const Tet& t1 = tet(t);
    int d = t1[static_cast<std::size_t>(k)];
    std::array<int, 3> f{};
    for (int i = 0, n = 0; i < 4; ++i)
      if (i != k)
        f[static_cast<std::size_t>(n++)] = t1[static_cast<std::size_t>(i)];
    // Removing an even-indexed node leaves an odd permutation: swap to make (a,b,c,d) positive.
    if (k % 2 == 0)
      std::swap(f[0], f[1]);
    const int a = f[0], b = f[1], c = f[2];

    neighbor = -1;
    for (int r : edgeTets(a, b, edge))
      if (r != t && has(tet(r), c))
      {
        if (neighbor >= 0)
          return bound; // non-manifold face
        neighbor = r;
      }
    if (neighbor < 0 || (busy && (*busy)[static_cast<std::size_t>(neighbor)]) ||
        !worse(t, neighbor))
      return bound; // boundary face, busy this sweep, or tried from the neighbour
    int e = -1;
    for (int v : tet(neighbor))
      if (v != a && v != b && v != c)
        e = v;

    // Valid exactly when segment d-e crosses the interior of triangle abc.
    std::array<Tet, 3> fresh{ Tet{ a, b, e, d }, Tet{ b, c, e, d }, Tet{ c, a, e, d } };
    double newMin = std::min({ quality(fresh[0]), quality(fresh[1]), quality(fresh[2]) });
    if (!(newMin > bound))
      return bound;
    for (const Tet& n : fresh)
      if (!positive(n))
        return bound;
    out.assign(fresh.begin(), fresh.end());
    return newMin;
  }

  // The best swap of tet t's candidates; with `busy`, tets marked there take no part. A plan
  // made without `busy` is the plan with it as long as no tet sharing an edge with t is busy.
  void plan(int t,
            bool allowTwoThree,
            bool allowThreeTwo,
            bool allowEdgeRemoval,
            const std::vector<char>* busy,
            SwapScratch& scratch,
            SwapPlan& out) const
  {
    out.kind = -1;
    const Tet tt = tets[static_cast<std::size_t>(t)];
    double bestMin = oldS(t);
    for (int e = 0; (allowThreeTwo || allowEdgeRemoval) && e < 6; ++e)
    {
      const int a = tt[static_cast<std::size_t>(kEdges[e][0])];
      const int b = tt[static_cast<std::size_t>(kEdges[e][1])];
      const std::vector<int>& ring = edgeTets(a, b, scratch.around);
      const std::size_t n = ring.size();
      if (n < 3 || n > kMaxRing || (n == 3 && !allowThreeTwo) || (n > 3 && !allowEdgeRemoval))
        continue;
      bool ok = true;
      for (int r : ring)
        if ((busy && (*busy)[static_cast<std::size_t>(r)]) || (r != t && !worse(t, r)))
          ok = false;
      if (!ok)
        continue;
      const double m = edgeRemoval(ring, a, b, bestMin, scratch.trial, scratch.fan);
      if (m > bestMin)
      {
        bestMin = m;
        out.kind = n == 3 ? 0 : 1;
        out.created.swap(scratch.trial);
        out.removed = ring;
      }
    }
    for (int k = 0; allowTwoThree && k < 4; ++k)
    {
      int neighbor = -1;
      const double m = twoThree(t, k, bestMin, busy, scratch.trial, neighbor, scratch.edge);
      if (m > bestMin)
      {
        bestMin = m;
        out.kind = 2;
        out.created.swap(scratch.trial);
        out.removed = { t, neighbor };
      }
    }
  }

  // Whether a tet sharing an edge with t is touched this sweep.
  bool edgeNeighbourTouched(int t, std::vector<int>& edge) const
  {
    const Tet& tt = tets[static_cast<std::size_t>(t)];
    for (const auto& e : kEdges)
      for (int r :
           edgeTets(tt[static_cast<std::size_t>(e[0])], tt[static_cast<std::size_t>(e[1])], edge))
        if (touched[static_cast<std::size_t>(r)])
          return true;
    return false;
  }
};

// Candidates planned at once: bounds the plans' memory.
constexpr std::size_t kPlanBlock = std::size_t(1) << 15;

} // namespace

SwapCounts swapTetMeshSweep(const std::vector<Eigen::Vector3d>& points,
                            std::vector<std::array<int, 4>>& tets,
                            std::vector<int>& origin,
                            bool allowTwoThree,
                            bool allowThreeTwo,
                            bool allowEdgeRemoval,
                            std::vector<char>* activeNodes,
                            double qualityCutoff,
                            int threads)
{
  Swapper s{ points,
             tets,
             buildNodeTets(static_cast<int>(points.size()), tets),
             std::vector<char>(tets.size(), 0),
             tetRadiusRatios(points, tets, threads),
             {} };
  // Worst tets first: each tries every edge and face it is the worst tet of and takes the
  // candidate whose new worst S is highest, when that beats its own S.
  std::vector<int> order;
  for (int t = 0; t < static_cast<int>(tets.size()); ++t)
  {
    if (!(s.oldS(t) < qualityCutoff))
      continue;
    if (activeNodes)
    {
      const Tet& tt = tets[static_cast<std::size_t>(t)];
      if (!std::any_of(tt.begin(),
                       tt.end(),
                       [&](int v) { return (*activeNodes)[static_cast<std::size_t>(v)] != 0; }))
        continue;
    }
    order.push_back(t);
  }
  std::sort(order.begin(), order.end(), [&](int x, int y) { return s.worse(x, y); });
  // Each candidate's plan is made on all threads as if nothing were touched yet (its inputs do
  // not change during the sweep); taken in order, a plan is redone only when a tet sharing an
  // edge with it was touched since. A plan without a swap needs no redo (touched tets only take
  // candidates away). So the result is the one-thread order's, bit for bit.
  SwapCounts counts;
  std::vector<SwapPlan> plans;
  SwapPlan redone;
  SwapScratch scratch;
  for (std::size_t blockStart = 0; blockStart < order.size(); blockStart += kPlanBlock)
  {
    const std::size_t blockSize = std::min(kPlanBlock, order.size() - blockStart);
    plans.assign(blockSize, SwapPlan());
    parallelFor(blockSize,
                threads,
                256,
                [&](std::size_t first, std::size_t last)
                {
                  SwapScratch own;
                  for (std::size_t i = first; i < last; ++i)
                    s.plan(order[blockStart + i],
                           allowTwoThree,
                           allowThreeTwo,
                           allowEdgeRemoval,
                           nullptr,
                           own,
                           plans[i]);
                });
    for (std::size_t i = 0; i < blockSize; ++i)
    {
      const int t = order[blockStart + i];
      if (s.touched[static_cast<std::size_t>(t)] || plans[i].kind < 0)
        continue;
      const SwapPlan* chosen = &plans[i];
      if (s.edgeNeighbourTouched(t, scratch.edge))
      {
        s.plan(t, allowTwoThree, allowThreeTwo, allowEdgeRemoval, &s.touched, scratch, redone);
        chosen = &redone;
      }
      if (chosen->kind < 0)
        continue;
      (chosen->kind == 0   ? counts.threeTwo
       : chosen->kind == 1 ? counts.edgeRemoval
                           : counts.twoThree)++;
      for (int r : chosen->removed)
        s.touched[static_cast<std::size_t>(r)] = 1;
      s.created.insert(s.created.end(), chosen->created.begin(), chosen->created.end());
    }
  }
  if (activeNodes)
  {
    // Points do not move between sweeps, so only candidates whose tets changed can have become
    // possible: those all hold a node of a created tet.
    std::fill(activeNodes->begin(), activeNodes->end(), 0);
    for (const Tet& n : s.created)
      for (int v : n)
        (*activeNodes)[static_cast<std::size_t>(v)] = 1;
  }
  if (s.created.empty())
    return counts;

  replaceTouchedTets(tets, origin, s.touched, s.created);
  return counts;
}

} // namespace afm
