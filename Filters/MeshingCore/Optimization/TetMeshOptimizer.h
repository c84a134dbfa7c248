// Quality optimization of a tetrahedral mesh: smoothing of free nodes and 2-3 / 3-2 swaps, both
// driven by the worst S = 3r/R of the elements they touch.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <vector>

namespace afm
{

struct TetOptimizationOptions
{
  int passes = 3;    ///< smoothing sweep + swap sweeps, repeated this many times
  bool swaps = true; ///< enable 2-3 and 3-2 swaps
};

struct TetOptimizationReport
{
  double minSBefore = 0, minSAfter = 0, meanSBefore = 0, meanSAfter = 0;
  int nodesMoved = 0; ///< distinct nodes whose position changed
  int swaps = 0;      ///< 2-3 plus 3-2 swaps performed
};

/// Improves `tets` (4-node, positively oriented) in place. Only nodes with fixed[i] == false
/// move; swaps replace tets and update `origin` (the input tet a tet comes from, -1 for tets made
/// by a swap). Every boundary face (a face used by one tet) keeps its three nodes; neither step
/// ever lowers the worst S of the elements it changes, and every tet stays positively oriented
/// (exact orient3d). Deterministic.
TetOptimizationReport optimizeTetMesh(std::vector<Eigen::Vector3d>& points,
                                      std::vector<std::array<int, 4>>& tets,
                                      std::vector<int>& origin,
                                      const std::vector<bool>& fixed,
                                      const TetOptimizationOptions& options = {});

} // namespace afm
