// Quality optimization of a tetrahedral mesh: smoothing of free nodes, 2-3 / 3-2 swaps, removal
// of interior edges with 4..6 tets and removal of free interior nodes by edge collapse, all driven
// by S = 3r/R of the elements they touch; last, node insertion at slivers (small dihedral angles).
#pragma once

#include <Eigen/Dense>

#include <array>
#include <functional>
#include <vector>

namespace afm
{

/// The number of optimization passes every layer defaults to (the pipeline's options and the
/// filter's OptimizationPasses property too).
constexpr int defaultOptimizationPasses = 3;

struct TetOptimizationOptions
{
  /// At most this many passes of one smoothing sweep + swap sweeps.
  int passes = defaultOptimizationPasses;
  bool swaps = true; ///< enable 2-3, 3-2 swaps and edge removal
  /// Stop after a pass that raised the mean S by less than this (1e-4 runs twice as many passes
  /// on advancing-front meshes for +0.001).
  double minMeanGain = 2e-3;
  /// Threads for smoothing (nodes of one colour in parallel); the result is the same for any
  /// count. 0: std::thread::hardware_concurrency().
  int threads = 1;
  int minNodesPerThread = 256; ///< smaller colours use fewer threads (thread start-up costs)
  /// After the max-min ascent, smoothing raises sum(log S) around a node, keeping the node's
  /// worst S >= max(the mesh's worst S, min(its worst S before, smoothingRelaxedFloor)).
  bool smoothObjective = true;
  /// 1 (default) keeps every node's worst S from dropping, as smoothing must; lower lets a node
  /// whose tets are all above this trade worst S down to it for the others (0.6: mean S +0.01
  /// on advancing-front meshes), and skips the max-min ascent for it (half the smoothing time).
  double smoothingRelaxedFloor = 1.0;
  int smoothingIterations = 3; ///< gradient steps on sum(log S) per node and sweep
  /// Only tets with S below this look for a swap.
  double swapQualityCutoff = 0.8;
  /// Enable node removal by edge collapse: a free interior node is merged into a neighbour when
  /// that raises the worst S of its star and, to first order, lowers neither the input mesh's
  /// mean S nor its fraction of tets >= 0.8 (NodeCollapse.h); removed nodes are compacted away,
  /// see TetOptimizationReport::nodeOrigin.
  bool collapses = true;
  /// Only nodes whose star has a tet with S below this try a collapse (0.5-0.7: fewer
  /// candidates, no better; 0.9-1: the same quality for 10-25% more time, see README.md).
  double collapseQualityCutoff = 0.8;
  /// After the passes, a "worst elements" phase raises the minimum S: up to this many smoothing
  /// sweeps, max-min only, on the free nodes of the tets with S below worstElementCutoff, while
  /// the minimum S over the tets with a free node rises (README.md). A move there strictly raises
  /// its node's worst S, lowers the sum of S of its tets by at most worstElementSumLoss times that
  /// rise and keeps their count with S >= 0.8. 0: off.
  int worstElementSweeps = 5;
  /// 0.5: min S raised on fewer meshes; 0.7: mean S -0.0003..-0.0008 on CAD models.
  double worstElementCutoff = 0.6;
  /// Infinity lets the max-min moves trade the mean (mean S 0.809 -> 0.808 on a mesh whose
  /// worst tets are forced by the surface); 4 leaves forging_die's minimum at 0.498.
  double worstElementSumLoss = 8;
  /// Last, sweeps of sliver removal by node insertion (SliverNodeInsertion.h) on the tets whose
  /// smallest dihedral angle is below sliverDihedralCutoff: the only step that reaches slivers
  /// with four fixed nodes. Each new tet keeps S >= the mesh's minimum S. More than 2 sweeps
  /// cascade where the surface forces slivers (a cone tip's cap triangles: mean S -0.003 per
  /// sweep, no gain in min dihedral). 0: off.
  int sliverSweeps = 2;
  double sliverDihedralCutoff = 15; ///< degrees
  /// Polled between sweeps; true stops early (the mesh is valid after every sweep).
  std::function<bool()> abortRequested;
  /// Called after each pass with the fraction of `passes` done.
  std::function<void(double)> progress;
};

struct TetOptimizationReport
{
  double minSBefore = 0, minSAfter = 0, meanSBefore = 0, meanSAfter = 0;
  int nodesMoved = 0;                           ///< distinct nodes whose position changed
  int swaps = 0;                                ///< 2-3, 3-2 swaps and edge removals performed
  int collapses = 0;                            ///< nodes removed by edge collapse
  int passes = 0;                               ///< passes run
  std::vector<double> passMeanS;                ///< mean S after each pass
  double smoothingSeconds = 0, swapSeconds = 0; ///< wall time of the two kinds of step
  double collapseSeconds = 0;                   ///< wall time of the collapse sweeps
  int sliverInsertions = 0;                     ///< nodes inserted at slivers
  int worstElementSweeps = 0;     ///< smoothing sweeps run by the worst-elements phase
  double worstElementSeconds = 0; ///< wall time of the worst-elements phase
  /// For each output node, its index in the input `points` (ascending: surviving nodes keep
  /// their order, so the nodes before the first removed one, e.g. fixed nodes the caller put
  /// first, keep their indices); -1 marks a node inserted at a sliver (they come last).
  std::vector<int> nodeOrigin;
};

/// Improves `tets` (4-node, positively oriented) in place. Only nodes with fixed[i] == false
/// move or are removed (collapses: `points` then loses them, the tets are renumbered, and the
/// report's nodeOrigin gives each output node's input index); swaps and collapses replace tets
/// and update `origin` (the input tet a tet comes from, -1 for tets made by a swap or collapse).
/// Every boundary face (a face used by one tet) keeps its three nodes; the mesh-wide minimum S
/// never drops (a swap always raises the worst S of the tets it replaces; a smoothing move never
/// takes a tet below the mesh's worst S at the start of its sweep, nor the node's worst S below
/// min(where it was, smoothingRelaxedFloor)), and every tet stays positively oriented (exact
/// orient3d). After the passes, the worst-elements phase (worstElementSweeps) moves free nodes of
/// the poorest tets only where their worst S strictly rises; then free nodes may be inserted at
/// slivers (sliverSweeps; every new tet keeps S >= the mesh's minimum). Deterministic, and the same
/// for every thread count. A free node on the boundary would move off the surface: the caller fixes
/// every node that must stay where it is.
TetOptimizationReport optimizeTetMesh(std::vector<Eigen::Vector3d>& points,
                                      std::vector<std::array<int, 4>>& tets,
                                      std::vector<int>& origin,
                                      const std::vector<bool>& fixed,
                                      const TetOptimizationOptions& options = {});

} // namespace afm
