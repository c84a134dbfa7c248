// Repair of 10-node tetrahedra that are inverted somewhere (det J <= 0 at some point, decided
// exactly with the Bezier bounds of QuadraticTetJacobian.h) after the curved boundary mid-nodes
// were put on the CAD geometry: move free nodes (no corner tetrahedron made a sliver), straighten a
// boundary edge only as the last resort.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <vector>

namespace afm
{

struct CurvedRepairReport
{
  int invalidBefore = 0;
  int repairedByInteriorMoves = 0; // invalid before, valid before any straightening happened
  int straightenedEdges = 0;       // boundary mid-nodes moved to their edge's straight midpoint
  int straightenedElements = 0;    // elements made straight-sided (all six mid-nodes) at the end
  int invalidAfter = 0;
};

/// points: all mesh nodes (moved in place); tets: 10-node connectivity (VTK order, a mid-node is
/// shared by every tet around its edge); fixed[i]: node i may not move (corner nodes on the
/// boundary, boundary mid-nodes on the CAD geometry). allowStraightening: as the last resort a
/// fixed mid-node may be moved to its edge's straight midpoint (counted), and what is still invalid
/// after that is made straight-sided (counted), so that with it no element whose corner
/// tetrahedron is positive stays invalid (only elements with broken mid-nodes can). No element that
/// is valid everywhere on input is invalid on output; the result is deterministic and the same for
/// any number of `threads` (>= 1; they check the elements' validity, the repair itself is local).
CurvedRepairReport repairCurvedTets(std::vector<Eigen::Vector3d>& points,
                                    const std::vector<std::array<int, 10>>& tets,
                                    const std::vector<bool>& fixed,
                                    bool allowStraightening = true,
                                    int threads = 1);

} // namespace afm
