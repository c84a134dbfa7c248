#include "TetMeshOptimizer.h"

#include "EdgeFaceSwaps.h"
#include "NodeCollapse.h"
#include "ParallelFor.h"
#include "Quality.h"
#include "QualitySmoothing.h"
#include "SliverNodeInsertion.h"

#include <algorithm>
#include <chrono>
#include <limits>

namespace afm
{
namespace
{

double tetS(const std::vector<Eigen::Vector3d>& points, const std::array<int, 4>& t)
{
  return tetRadiusRatio(points[static_cast<std::size_t>(t[0])],
                        points[static_cast<std::size_t>(t[1])],
                        points[static_cast<std::size_t>(t[2])],
                        points[static_cast<std::size_t>(t[3])]);
}

// Minimum and mean S and, if asked, the fraction of tets with S >= 0.8, in one pass.
void qualityStats(const std::vector<Eigen::Vector3d>& points,
                  const std::vector<std::array<int, 4>>& tets,
                  double& minS,
                  double& meanS,
                  double* fractionGood = nullptr)
{
  minS = tets.empty() ? 0 : std::numeric_limits<double>::infinity();
  double sum = 0, good = 0;
  for (const auto& t : tets)
  {
    const double s = tetS(points, t);
    minS = std::min(minS, s);
    sum += s;
    good += s < 0.8 ? 0 : 1;
  }
  meanS = tets.empty() ? 0 : sum / static_cast<double>(tets.size());
  if (fractionGood)
    *fractionGood = tets.empty() ? 0 : good / static_cast<double>(tets.size());
}

double since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The worst-elements phase (after the passes): max-min sweeps on the free nodes of the tets below
// the cutoff, repeated while the minimum S over the tets with a free node rises. A move strictly
// raises its node's worst S (so no tet goes below the mesh's minimum), lowers the star's sum of S
// by at most `worstElementSumLoss` times that rise and keeps its count of tets >= 0.8.
template<class Aborted>
void improveWorstElements(std::vector<Eigen::Vector3d>& points,
                          const std::vector<std::array<int, 4>>& tets,
                          const std::vector<bool>& fixed,
                          std::vector<bool>& moved,
                          SmoothingSweepOptions smoothing,
                          const TetOptimizationOptions& options,
                          TetOptimizationReport& report,
                          const Aborted& aborted)
{
  const double cutoff = options.worstElementCutoff;
  smoothing.smoothObjective = false;
  smoothing.maxMinBelow = cutoff;
  smoothing.maxMinSumLoss = options.worstElementSumLoss;
  smoothing.maxMinKeepsGood = true;
  const std::size_t n = points.size();
  // A node whose star did not change since it was last tried would not move: after the first
  // sweep, only the nodes of poor tets that a move touched are tried.
  std::vector<char> active(n), changed(n, 1);
  // The minimum S over the tets smoothing can change (with a free node): a tet of four fixed
  // nodes, often the mesh's worst, would otherwise stop the phase at once.
  double movableMin = -std::numeric_limits<double>::infinity();
  for (int sweep = 0; sweep < options.worstElementSweeps && !aborted(); ++sweep)
  {
    std::fill(active.begin(), active.end(), 0);
    bool any = false;
    double newMin = std::numeric_limits<double>::infinity();
    for (const auto& t : tets)
    {
      if (fixed[static_cast<std::size_t>(t[0])] && fixed[static_cast<std::size_t>(t[1])] &&
          fixed[static_cast<std::size_t>(t[2])] && fixed[static_cast<std::size_t>(t[3])])
        continue;
      const double s = tetS(points, t);
      newMin = std::min(newMin, s);
      if (s < cutoff)
        for (int v : t)
          if (changed[static_cast<std::size_t>(v)] && !fixed[static_cast<std::size_t>(v)])
          {
            active[static_cast<std::size_t>(v)] = 1;
            any = true;
          }
    }
    // The first sweep always runs; a later one only when the one before raised the minimum.
    if (!any || !(newMin > movableMin))
      break;
    movableMin = newMin;
    std::fill(changed.begin(), changed.end(), 0);
    ++report.worstElementSweeps;
    if (smoothTetMeshSweep(points, tets, fixed, moved, smoothing, &active, &changed) == 0)
      break;
  }
}

} // namespace

TetOptimizationReport optimizeTetMesh(std::vector<Eigen::Vector3d>& points,
                                      std::vector<std::array<int, 4>>& tets,
                                      std::vector<int>& origin,
                                      const std::vector<bool>& fixed,
                                      const TetOptimizationOptions& options)
{
  TetOptimizationReport report;
  // Collapses keep, to first order, the input mesh's mean S and fraction of tets >= 0.8 from
  // dropping (fixed references: whether a node collapses then depends only on its star).
  double fractionBefore = 0;
  qualityStats(points, tets, report.minSBefore, report.meanSBefore, &fractionBefore);
  std::vector<bool> moved(points.size(), false);
  SmoothingSweepOptions smoothing;
  smoothing.smoothObjective = options.smoothObjective;
  smoothing.logIterations = options.smoothingIterations;
  smoothing.minNodesPerThread = options.minNodesPerThread;
  smoothing.relaxedFloor = options.smoothingRelaxedFloor;
  smoothing.threads = resolveThreadCount(options.threads);
  // A bound on swap sweeps per pass; after the first, a sweep only visits where the last one
  // changed something.
  constexpr int kMaxSwapSweeps = 8;
  // Where something can have changed: a node's smoothing result depends only on the positions
  // and tets of its star, a swap candidate only on its tets' nodes. Skipping the others gives the
  // same mesh as visiting them.
  const std::size_t n = points.size();
  std::vector<char> smoothActive(n, 1), swapActive(n, 1), changed(n, 0);
  // A collapse of node a depends only on a's star: tried when a node of it moved or its tets
  // changed. `removed` marks the nodes collapsed away (no tet uses them any more).
  constexpr int kMaxCollapseSweeps = 4;
  std::vector<char> collapseActive(n, 1), removed(n, 0);
  double mean = report.meanSBefore;
  const auto aborted = [&options]() { return options.abortRequested && options.abortRequested(); };
  for (int pass = 0; pass < options.passes && !aborted(); ++pass)
  {
    ++report.passes;
    auto start = std::chrono::steady_clock::now();
    std::fill(changed.begin(), changed.end(), 0);
    int changes =
      smoothTetMeshSweep(points, tets, fixed, moved, smoothing, &smoothActive, &changed);
    report.smoothingSeconds += since(start);
    start = std::chrono::steady_clock::now();
    // Next smoothing: the nodes whose star moved, and (below) those of new tets.
    smoothActive = changed;
    for (std::size_t i = 0; i < n; ++i)
    {
      swapActive[i] = static_cast<char>(swapActive[i] | changed[i]);
      collapseActive[i] = static_cast<char>(collapseActive[i] | changed[i]);
    }
    for (int sweep = 0; options.collapses && sweep < kMaxCollapseSweeps && !aborted(); ++sweep)
    {
      const int collapsed = collapseNodesSweep(points,
                                               tets,
                                               origin,
                                               fixed,
                                               removed,
                                               &collapseActive,
                                               options.collapseQualityCutoff,
                                               report.meanSBefore,
                                               fractionBefore,
                                               smoothing.threads);
      report.collapses += collapsed;
      changes += collapsed;
      // collapseActive now holds the nodes of the new tets: their stars changed.
      for (std::size_t i = 0; i < n; ++i)
      {
        smoothActive[i] = static_cast<char>(smoothActive[i] | collapseActive[i]);
        swapActive[i] = static_cast<char>(swapActive[i] | collapseActive[i]);
      }
      if (collapsed == 0)
        break;
    }
    report.collapseSeconds += since(start);
    start = std::chrono::steady_clock::now();
    for (int sweep = 0; options.swaps && sweep < kMaxSwapSweeps && !aborted(); ++sweep)
    {
      SwapCounts c = swapTetMeshSweep(points,
                                      tets,
                                      origin,
                                      true,
                                      true,
                                      true,
                                      &swapActive,
                                      options.swapQualityCutoff,
                                      smoothing.threads);
      int swaps = c.twoThree + c.threeTwo + c.edgeRemoval;
      report.swaps += swaps;
      changes += swaps;
      // swapActive now holds the nodes of the new tets.
      for (std::size_t i = 0; i < n; ++i)
      {
        smoothActive[i] = static_cast<char>(smoothActive[i] | swapActive[i]);
        collapseActive[i] = static_cast<char>(collapseActive[i] | swapActive[i]);
      }
      if (swaps == 0)
        break;
    }
    report.swapSeconds += since(start);
    if (changes == 0)
      break;
    double minS = 0, newMean = 0;
    qualityStats(points, tets, minS, newMean);
    report.passMeanS.push_back(newMean);
    const double gain = newMean - mean;
    mean = newMean;
    if (options.progress)
      options.progress(static_cast<double>(pass + 1) / options.passes);
    if (gain < options.minMeanGain)
      break;
  }
  if (options.worstElementSweeps > 0 && !aborted())
  {
    const auto start = std::chrono::steady_clock::now();
    improveWorstElements(points, tets, fixed, moved, smoothing, options, report, aborted);
    report.worstElementSeconds = since(start);
  }
  if (options.sliverSweeps > 0 && !aborted())
  {
    double minS = 0, meanS = 0;
    qualityStats(points, tets, minS, meanS);
    SliverInsertionOptions insertion;
    insertion.dihedralCutoff = options.sliverDihedralCutoff;
    insertion.minRadiusRatio = minS; // the mesh-wide minimum S never drops
    for (int sweep = 0; sweep < options.sliverSweeps && !aborted(); ++sweep)
    {
      const int added = insertNodesAtSlivers(points, tets, origin, insertion);
      report.sliverInsertions += added;
      if (added == 0)
        break;
    }
    removed.resize(points.size(), 0);
    moved.resize(points.size(), false); // an inserted node had no position to move from
  }
  for (std::size_t i = 0; i < n; ++i)
    if (removed[i])
      moved[i] = false;
  report.nodesMoved = static_cast<int>(std::count(moved.begin(), moved.end(), true));
  report.nodeOrigin = compactNodes(points, tets, removed);
  for (int& from : report.nodeOrigin)
    if (from >= static_cast<int>(n))
      from = -1; // inserted at a sliver
  qualityStats(points, tets, report.minSAfter, report.meanSAfter);
  return report;
}

} // namespace afm
