// Quality-driven smoothing: each free node moves to raise the worst S of its incident tets, then
// the sum of log S of its incident tets, its worst S kept above a floor.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <limits>
#include <vector>

namespace afm
{

struct SmoothingSweepOptions
{
  /// After the max-min ascent, gradient steps on sum(log S) of the node's tets that keep their
  /// worst S above the floor below.
  bool smoothObjective = true;
  int logIterations = 3; ///< gradient steps on sum(log S) per node and sweep
  /// The log phase keeps the node's worst S >= max(the mesh's worst S at the start of the sweep,
  /// min(the node's worst S before, relaxedFloor)); 1: never below where it was. The max-min
  /// ascent runs only for nodes whose worst S is below it.
  double relaxedFloor = 0.6;
  /// The max-min ascent runs only for nodes whose worst S is below this (with smoothObjective,
  /// also below relaxedFloor); without the log phase, the others do not move.
  double maxMinBelow = std::numeric_limits<double>::infinity();
  /// A max-min candidate is taken only when the sum of S of the node's tets is below where the
  /// node started by at most this times the rise of their worst S (infinity: no limit) ...
  double maxMinSumLoss = std::numeric_limits<double>::infinity();
  /// ... and, when true, when no fewer of them have S >= 0.8 than at the start.
  bool maxMinKeepsGood = false;
  /// Nodes of one colour are smoothed in parallel; the result does not depend on it.
  int threads = 1;
  int minNodesPerThread = 256; ///< a colour with fewer nodes per thread uses fewer threads
};

/// One Gauss-Seidel sweep over the free nodes, colour by colour (greedy colouring in index order:
/// no two nodes of a colour share a tet, so a colour's nodes are independent and the result is
/// the same for every thread count), index order within a colour. A move is accepted only when
/// every incident tet stays positively oriented (exact) and either the incident worst S strictly
/// rises (within maxMinSumLoss and maxMinKeepsGood), or sum(log S) strictly rises with the incident
/// worst S at least at the floor of `relaxedFloor` (so no tet goes below the mesh's worst S at the
/// start of the sweep). With `active` (one flag per point) only flagged nodes are tried, and those
/// of a later colour whose star a move of this sweep changed: a node whose star (positions and
/// tets) is as it was when it was last tried without moving would not move (the mesh's worst S,
/// which can raise its floor, only rises; up to the rounding of sums taken in tet order, which
/// swaps renumber). Sets moved[v] = true for each node moved and, with `changed`, changed[u] = 1
/// for every node u of a tet of a moved node (the nodes whose neighbourhood changed). Returns the
/// number of accepted moves.
int smoothTetMeshSweep(std::vector<Eigen::Vector3d>& points,
                       const std::vector<std::array<int, 4>>& tets,
                       const std::vector<bool>& fixed,
                       std::vector<bool>& moved,
                       const SmoothingSweepOptions& options = {},
                       const std::vector<char>* active = nullptr,
                       std::vector<char>* changed = nullptr);

} // namespace afm
