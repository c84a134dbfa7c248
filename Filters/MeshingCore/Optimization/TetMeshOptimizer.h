// Quality optimization of a tetrahedral mesh: smoothing of free nodes, 2-3 / 3-2 swaps and
// removal of interior edges with 4..6 tets, all driven by the worst S = 3r/R of the elements
// they touch.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <vector>

namespace afm
{

struct TetOptimizationOptions
{
  int passes = 3;    ///< smoothing sweep + swap sweeps, repeated this many times
  bool swaps = true; ///< enable 2-3, 3-2 swaps and edge removal
};

struct TetOptimizationReport
{
  double minSBefore = 0, minSAfter = 0, meanSBefore = 0, meanSAfter = 0;
  int nodesMoved = 0; ///< distinct nodes whose position changed
  int swaps = 0;      ///< 2-3, 3-2 swaps and edge removals performed
};

/// Improves `tets` (4-node, positively oriented) in place. Only nodes with fixed[i] == false
/// move; swaps replace tets and update `origin` (the input tet a tet comes from, -1 for tets made
/// by a swap). Every boundary face (a face used by one tet) keeps its three nodes; neither step
/// ever lowers the worst S of the elements it changes, and every tet stays positively oriented
/// (exact orient3d). Deterministic. A free node on the boundary would move off the surface: the
/// caller fixes every node that must stay where it is.
TetOptimizationReport optimizeTetMesh(std::vector<Eigen::Vector3d>& points,
                                      std::vector<std::array<int, 4>>& tets,
                                      std::vector<int>& origin,
                                      const std::vector<bool>& fixed,
                                      const TetOptimizationOptions& options = {});

} // namespace afm
