// Zero-angle corners: where two edges of a face leave a vertex in the same direction (a chamfer
// cone tangent to a flat, a crescent between tangent fillets), the face tapers to nothing and
// its triangle at the tip is a needle whose angle is the angle its two far corners make seen
// from the tip. Where the edges part faster than linearly, that angle grows with the length of
// the first segments, while the face's narrowness asks for short ones: the tip triangle (and
// the tets on it) came out with angles of a degree or two. The first node on both edges is
// pinned where the tip triangle's angle is good enough instead.
#ifndef afm_TangentCorners_h
#define afm_TangentCorners_h

#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Pnt.hxx>

#include <functional>
#include <vector>

namespace afm
{

/// Arc lengths at which an edge's first node after each end is pinned (0: not pinned), by the
/// ends of the edge in its forward orientation.
struct TangentCornerPin
{
  double fromFirst = 0;
  double fromLast = 0;
};

/// For every edge of `edges` (by index - 1): the pins of the zero-angle corners of `faces` at
/// its ends. A corner is one whose two edges' tangents, and chords to a hundredth of the shorter
/// edge, make an angle below 3 degrees. Its pin is the shortest length, no shorter than size(tip),
/// at which the tip triangle's angle reaches 30 degrees (else the length where it is largest),
/// at most 0.45 of either edge, 5 size(tip) (the neighbouring faces still take it) and
/// maxLength(edge index - 1); none where that would not make the angle at least 1.5 times the
/// one at size(tip), or where the tip triangle lies off the face (a corner of 360 degrees).
std::vector<TangentCornerPin> tangentCornerPins(
  const TopTools_IndexedMapOfShape& faces,
  const TopTools_IndexedMapOfShape& edges,
  const std::function<std::vector<TopoDS_Edge>(const TopoDS_Wire&, const TopoDS_Face&)>& wireEdges,
  const std::function<double(const gp_Pnt&)>& size,
  const std::function<double(int)>& maxLength);

} // namespace afm

#endif
