// Topological improvement: 2-3 swaps (interior face -> three tets around a new edge), 3-2 swaps
// (interior edge with three tets -> two tets) and edge removal (interior edge with 4..6 tets ->
// 2(n-2) tets on a fan of its ring), accepted only when they raise the local worst S.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <vector>

namespace afm
{

struct SwapCounts
{
  int twoThree = 0;
  int threeTwo = 0;
  int edgeRemoval = 0; ///< interior edges with 4..6 tets removed (4-4 and its generalizations)
};

/// One sweep over the tets, worst S first (ties by index); each tet takes part in at most one swap
/// per sweep, so the result does not depend on anything but the input. A tet tries the edges and
/// faces it is the worst tet of (so each candidate is tried once) and takes the candidate whose
/// new worst S is highest, if it beats its own. Removed tets are dropped, new ones are appended
/// with origin -1. Boundary faces are never touched: only faces shared by two tets and edges
/// closed by a ring of 3..6 tets are swapped. With `activeNodes` (one flag per point), only tets
/// with an active node are tried, and on return the flags mark the nodes of the new tets: with
/// the points unchanged, those are the only places where the next sweep can find a swap. Tets
/// with S >= `qualityCutoff` try nothing (a swap from them could only trade good tets). The
/// candidates are evaluated on `threads` threads; the result does not depend on their number.
SwapCounts swapTetMeshSweep(const std::vector<Eigen::Vector3d>& points,
                            std::vector<std::array<int, 4>>& tets,
                            std::vector<int>& origin,
                            bool allowTwoThree = true,
                            bool allowThreeTwo = true,
                            bool allowEdgeRemoval = true,
                            std::vector<char>* activeNodes = nullptr,
                            double qualityCutoff = 1.0,
                            int threads = 1);

} // namespace afm
