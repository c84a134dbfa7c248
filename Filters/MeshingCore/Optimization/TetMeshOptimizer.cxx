#include "TetMeshOptimizer.h"

#include "EdgeFaceSwaps.h"
#include "Quality.h"
#include "QualitySmoothing.h"

#include <algorithm>
#include <limits>

namespace afm
{
namespace
{

void qualityStats(const std::vector<Eigen::Vector3d>& points,
                  const std::vector<std::array<int, 4>>& tets,
                  double& minS,
                  double& meanS)
{
  minS = tets.empty() ? 0 : std::numeric_limits<double>::infinity();
  double sum = 0;
  for (const auto& t : tets)
  {
    double s = normalizedRadiusRatio(points[static_cast<std::size_t>(t[0])],
                                     points[static_cast<std::size_t>(t[1])],
                                     points[static_cast<std::size_t>(t[2])],
                                     points[static_cast<std::size_t>(t[3])]);
    minS = std::min(minS, s);
    sum += s;
  }
  meanS = tets.empty() ? 0 : sum / static_cast<double>(tets.size());
}

} // namespace

TetOptimizationReport optimizeTetMesh(std::vector<Eigen::Vector3d>& points,
                                      std::vector<std::array<int, 4>>& tets,
                                      std::vector<int>& origin,
                                      const std::vector<bool>& fixed,
                                      const TetOptimizationOptions& options)
{
  TetOptimizationReport report;
  qualityStats(points, tets, report.minSBefore, report.meanSBefore);
  std::vector<bool> moved(points.size(), false);
  // A bound on swap sweeps per pass; after the first, a sweep only visits where the last one
  // changed something.
  constexpr int kMaxSwapSweeps = 8;
  std::vector<char> active;
  for (int pass = 0; pass < options.passes; ++pass)
  {
    int changes = smoothTetMeshSweep(points, tets, fixed, moved);
    // Smoothing moved nodes: the first sweep of a pass visits everything.
    active.assign(points.size(), 1);
    for (int sweep = 0; options.swaps && sweep < kMaxSwapSweeps; ++sweep)
    {
      SwapCounts c = swapTetMeshSweep(points, tets, origin, true, true, true, &active);
      int n = c.twoThree + c.threeTwo + c.edgeRemoval;
      report.swaps += n;
      changes += n;
      if (n == 0)
        break;
    }
    if (changes == 0)
      break;
  }
  report.nodesMoved = static_cast<int>(std::count(moved.begin(), moved.end(), true));
  qualityStats(points, tets, report.minSAfter, report.meanSAfter);
  return report;
}

} // namespace afm
