#pragma once
// How narrow a face is across itself at its boundary: where a hole comes close to the outer
// boundary or to another hole (a ligament between two pockets, a bore tangent to its plate's
// edge), the triangles between the two curves can only be needles unless the elements there are
// shorter than the gap. The surface mesher sizes by these gaps as it sizes by wall thickness
// (Netgen's close-edge refinement is in the same spirit).
#include <Eigen/Core>

#include <array>
#include <functional>
#include <vector>

namespace afm
{

/// One B-Rep edge as it bounds one face: its nodes in order, and for each segment the unit
/// direction from the segment into the face, across it (zero where unknown).
struct FaceBoundaryCurve
{
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3d> inward; // one per segment
  std::array<int, 2> ends{ -1, -1 };   // the edge's vertices: curves sharing one are neighbours
};

struct BoundaryGap
{
  Eigen::Vector3d at; // a node or segment midpoint of a curve
  double width;       // the distance across the face to another curve there
};

/// Where a curve's node or segment midpoint p has, within reach(p), a segment of another curve of
/// the face that shares no vertex with it, seen across the face (the direction from p to the
/// closest point q enters the face at p, and the direction back enters it at q): the distance
/// |p - q| to the closest such segment. Curves that meet at a vertex (a corner, even a sharp one)
/// are never each other's gap; a curve is never its own.
std::vector<BoundaryGap> gapsAcrossFace(const std::vector<FaceBoundaryCurve>& curves,
                                        const std::function<double(const Eigen::Vector3d&)>& reach);

} // namespace afm
