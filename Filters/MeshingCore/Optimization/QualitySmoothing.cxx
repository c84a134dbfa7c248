#include "QualitySmoothing.h"

#include "ParallelFor.h"
#include "Predicates.h"
#include "Quality.h"
#include "BatchedRadiusRatios.h"
#include "TetAdjacency.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace afm
{
namespace
{

// Smaller gains (of the worst S, or of sum(log S)) are rounding noise: a node at its optimum
// would otherwise keep moving by an ulp and keep its neighbours active.
constexpr double kMinGain = 1e-9;

// Quality of a node's star at a trial position: worst S and sum(log S).
struct StarValue
{
  double worst = 0;
  double logSum = -std::numeric_limits<double>::infinity();
  double sum = 0;    ///< sum of S
  int good = 0;      ///< tets with S >= 0.8
  int worstTet = -1; ///< index in the star
};

// The incident tets of one node, with each tet's fixed face prepared, so candidates are cheap
// to score.
struct Star
{
  const std::vector<Eigen::Vector3d>& points;
  const std::vector<std::array<int, 4>>& tets;
  const int* begin;
  const int* end;
  int node;
  // Per thread, reused from node to node: S of each tet, and those values at a trial position.
  StarRadiusRatios& quality;
  std::vector<double>& values;

  Star(const std::vector<Eigen::Vector3d>& points_,
       const std::vector<std::array<int, 4>>& tets_,
       const int* begin_,
       const int* end_,
       int node_,
       StarRadiusRatios& quality_,
       std::vector<double>& values_)
    : points(points_)
    , tets(tets_)
    , begin(begin_)
    , end(end_)
    , node(node_)
    , quality(quality_)
    , values(values_)
  {
    const std::size_t count = static_cast<std::size_t>(end - begin);
    quality.resize(count);
    values.resize(count);
    for (const int* it = begin; it != end; ++it)
    {
      const std::array<int, 4>& t = tets[static_cast<std::size_t>(*it)];
      const std::array<Eigen::Vector3d, 4> p = { points[static_cast<std::size_t>(t[0])],
                                                 points[static_cast<std::size_t>(t[1])],
                                                 points[static_cast<std::size_t>(t[2])],
                                                 points[static_cast<std::size_t>(t[3])] };
      const int moving = static_cast<int>(std::find(t.begin(), t.end(), node) - t.begin());
      quality.set(static_cast<std::size_t>(it - begin), p, moving);
    }
  }

  Eigen::Vector3d corner(int t, int k, const Eigen::Vector3d& q) const
  {
    int v = tets[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)];
    return v == node ? q : points[static_cast<std::size_t>(v)];
  }

  StarValue value(const Eigen::Vector3d& q) const
  {
    StarValue r;
    r.worst = std::numeric_limits<double>::infinity();
    // sum(log S) as the log of the product: one log per star instead of one per tet, the
    // product rescaled before it could underflow.
    double logSum = 0, product = 1;
    quality.evaluate(q, values.data());
    for (std::size_t i = 0; i < values.size(); ++i)
    {
      const double s = values[i];
      if (s < r.worst)
      {
        r.worst = s;
        r.worstTet = static_cast<int>(i);
      }
      r.sum += s;
      r.good += s >= 0.8 ? 1 : 0;
      product *= s;
      if (product < 1e-100)
      {
        logSum += std::log(product);
        product = 1;
      }
    }
    r.logSum = logSum + std::log(product);
    return r;
  }

  // Exact check: S > 0 in floating point does not prove the orientation.
  bool allPositive(const Eigen::Vector3d& q) const
  {
    for (const int* it = begin; it != end; ++it)
      if (orient3d(corner(*it, 0, q), corner(*it, 1, q), corner(*it, 2, q), corner(*it, 3, q)) <= 0)
        return false;
    return true;
  }
};

// The new position of free node v (its start position when no move is accepted). Reads only the
// positions of v's star.
Eigen::Vector3d smoothNode(const std::vector<Eigen::Vector3d>& points,
                           const std::vector<std::array<int, 4>>& tets,
                           const NodeTets& adj,
                           int v,
                           const SmoothingSweepOptions& options,
                           double meshMin)
{
  const std::size_t sv = static_cast<std::size_t>(v);
  thread_local StarRadiusRatios quality;
  thread_local std::vector<double> values;
  const Star star(points,
                  tets,
                  adj.ids.data() + adj.offsets[sv],
                  adj.ids.data() + adj.offsets[sv + 1],
                  v,
                  quality,
                  values);
  const Eigen::Vector3d start = points[sv];

  // Centroid of the neighbours (with multiplicity) and a local length scale.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double length = 0;
  int count = 0;
  for (const int* it = star.begin; it != star.end; ++it)
    for (int u : tets[static_cast<std::size_t>(*it)])
      if (u != v)
      {
        centroid += points[static_cast<std::size_t>(u)];
        length += (points[static_cast<std::size_t>(u)] - start).norm();
        ++count;
      }
  centroid /= count;
  length /= count;

  Eigen::Vector3d best = start;
  StarValue bestValue = star.value(start);
  const double startWorst = bestValue.worst;
  // The positions taken, in order. S > 0 in floating point does not prove the orientation: the
  // exact check runs once, on the last one, and on the ones before only if that fails. Each of
  // them keeps the worst S at least where it started.
  std::array<Eigen::Vector3d, 16> taken;
  std::size_t numTaken = 0;
  auto take = [&](const Eigen::Vector3d& q, const StarValue& value)
  {
    best = q;
    bestValue = value;
    if (numTaken == taken.size())
    {
      // Full (not with the default iteration counts): forget the oldest.
      std::copy(taken.begin() + 1, taken.end(), taken.begin());
      --numTaken;
    }
    taken[numTaken++] = q;
  };
  auto finish = [&]() -> Eigen::Vector3d
  {
    while (numTaken > 0)
      if (star.allPositive(taken[--numTaken]))
        return taken[numTaken];
    return start;
  };

  // Phase 1, max-min: a candidate is taken when it strictly raises the worst S.
  const StarValue startValue = bestValue;
  auto tryMaxMin = [&](const Eigen::Vector3d& q)
  {
    StarValue value = star.value(q);
    if (value.worst > bestValue.worst + kMinGain &&
        startValue.sum - value.sum <= options.maxMinSumLoss * (value.worst - startWorst) &&
        (!options.maxMinKeepsGood || value.good >= startValue.good))
    {
      take(q, value);
      return true;
    }
    return false;
  };

  // Phase 1 only below the relaxed floor: above it, the log phase may trade worst S down to the
  // floor, and a max-min step every sweep would undo that every sweep.
  const bool maxMin = startWorst < options.maxMinBelow &&
                      (!options.smoothObjective || startWorst < options.relaxedFloor);
  // Laplacian line search: the full step first, shorter ones if it does not help.
  for (double t : { 1.0, 0.5, 0.25, 0.1 })
    if (maxMin && tryMaxMin(start + t * (centroid - start)))
      break;

  // Ascent on the worst tet's S (finite-difference gradient); the line search over all
  // incident tets keeps a step from trading one bad tet for another.
  const double h = 1e-6 * length;
  for (int iter = 0; iter < (maxMin ? 3 : 0); ++iter)
  {
    const int worstTet = bestValue.worstTet;
    Eigen::Vector3d grad;
    for (int d = 0; d < 3; ++d)
    {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[d] = h;
      const std::size_t worst = static_cast<std::size_t>(worstTet);
      grad[d] = (star.quality(worst, best + e) - star.quality(worst, best - e)) / (2 * h);
    }
    double norm = grad.norm();
    if (!(norm > 0))
      break;
    grad /= norm;
    bool improved = false;
    for (double step : { 0.2, 0.1, 0.05, 0.02, 0.005 })
      if (tryMaxMin(best + step * length * grad))
      {
        improved = true;
        break;
      }
    if (!improved)
      break;
  }
  if (!options.smoothObjective)
    return finish();

  // Phase 2: ascent on sum(log S), the worst S kept at least where it was before phase 1 (not
  // where phase 1 left it: at the max-min point two or more tets are tied worst and nearly every
  // direction lowers one of them), or at least at the relaxed floor when it was above it, and
  // never below the mesh's worst S. A log barrier weighs the poor tets most and cannot move a
  // tet to S = 0.
  const double floor = std::max(meshMin, std::min(startWorst, options.relaxedFloor));
  auto tryLog = [&](const Eigen::Vector3d& q)
  {
    StarValue value = star.value(q);
    if (value.worst >= floor && value.logSum > bestValue.logSum + kMinGain)
    {
      take(q, value);
      return true;
    }
    return false;
  };
  double step = 0.1;
  for (int iter = 0; iter < options.logIterations; ++iter)
  {
    // Forward differences: half the cost of central ones, and the direction is all that is used.
    Eigen::Vector3d grad;
    for (int d = 0; d < 3; ++d)
    {
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      e[d] = h;
      grad[d] = (star.value(best + e).logSum - bestValue.logSum) / h;
    }
    double norm = grad.norm();
    if (!(norm > 0) || !std::isfinite(norm))
      break;
    grad /= norm;
    bool improved = false;
    for (int k = 0; k < 4 && !improved; ++k, step *= 0.25)
      improved = tryLog(best + step * length * grad);
    if (!improved)
      break;
    step = std::min(0.2, step * 2);
  }
  return finish();
}

// Greedy colouring of the free nodes to smooth, in index order: a node takes the smallest colour
// none of the nodes sharing a tet with it has. Returns the nodes grouped by colour, each group
// ascending.
std::vector<std::vector<int>> colourNodes(const std::vector<int>& nodes,
                                          const std::vector<std::array<int, 4>>& tets,
                                          const NodeTets& adj,
                                          std::size_t numPoints)
{
  std::vector<int> colour(numPoints, -1);
  std::vector<std::vector<int>> groups;
  std::vector<char> taken;
  for (int v : nodes)
  {
    taken.assign(groups.size() + 1, 0);
    const std::size_t sv = static_cast<std::size_t>(v);
    for (int i = adj.offsets[sv]; i < adj.offsets[sv + 1]; ++i)
      for (int u : tets[static_cast<std::size_t>(adj.ids[static_cast<std::size_t>(i)])])
      {
        int c = colour[static_cast<std::size_t>(u)];
        if (c >= 0)
          taken[static_cast<std::size_t>(c)] = 1;
      }
    std::size_t c = 0;
    while (taken[c])
      ++c;
    colour[sv] = static_cast<int>(c);
    if (c == groups.size())
      groups.emplace_back();
    groups[c].push_back(v);
  }
  return groups;
}

} // namespace

int smoothTetMeshSweep(std::vector<Eigen::Vector3d>& points,
                       const std::vector<std::array<int, 4>>& tets,
                       const std::vector<bool>& fixed,
                       std::vector<bool>& moved,
                       const SmoothingSweepOptions& options,
                       const std::vector<char>* active,
                       std::vector<char>* changed)
{
  const NodeTets adj = buildNodeTets(static_cast<int>(points.size()), tets);
  std::vector<int> nodes;
  for (std::size_t v = 0; v < points.size(); ++v)
    if (!fixed[v] && adj.offsets[v] != adj.offsets[v + 1])
      nodes.push_back(static_cast<int>(v));
  const std::vector<std::vector<int>> groups = colourNodes(nodes, tets, adj, points.size());
  // A node is tried when flagged at the start or when a node of its star moved earlier in this
  // sweep (the flags are only raised between colours, so that stays thread-independent).
  std::vector<char> tryNode = active ? *active : std::vector<char>(points.size(), 1);

  // The relaxed floor of the log phase never goes below the mesh's worst S at the start.
  double meshMin = options.relaxedFloor < 1 ? 1 : 0;
  if (options.relaxedFloor < 1)
    for (const auto& t : tets)
      meshMin = std::min(meshMin,
                         tetRadiusRatio(points[static_cast<std::size_t>(t[0])],
                                        points[static_cast<std::size_t>(t[1])],
                                        points[static_cast<std::size_t>(t[2])],
                                        points[static_cast<std::size_t>(t[3])]));
  int moves = 0;
  std::vector<Eigen::Vector3d> result;
  std::vector<int> group;
  const int threads = std::max(1, options.threads);
  for (const std::vector<int>& colour : groups)
  {
    group.clear();
    for (int v : colour)
      if (tryNode[static_cast<std::size_t>(v)])
        group.push_back(v);
    // No node of the group is in another's star: each result reads only positions the group
    // does not change, whatever the order or the thread computing it.
    result.resize(group.size());
    auto work = [&](std::size_t first, std::size_t last)
    {
      for (std::size_t i = first; i < last; ++i)
        result[i] = smoothNode(points, tets, adj, group[i], options, meshMin);
    };
    const std::size_t n = group.size();
    parallelFor(n, threads, static_cast<std::size_t>(std::max(1, options.minNodesPerThread)), work);
    for (std::size_t i = 0; i < n; ++i)
    {
      const std::size_t v = static_cast<std::size_t>(group[i]);
      if (result[i] == points[v])
        continue;
      points[v] = result[i];
      moved[v] = true;
      ++moves;
      for (int k = adj.offsets[v]; k < adj.offsets[v + 1]; ++k)
        for (int u : tets[static_cast<std::size_t>(adj.ids[static_cast<std::size_t>(k)])])
        {
          tryNode[static_cast<std::size_t>(u)] = 1;
          if (changed)
            (*changed)[static_cast<std::size_t>(u)] = 1;
        }
    }
  }
  return moves;
}

} // namespace afm
