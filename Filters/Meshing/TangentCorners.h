// Zero-angle corners: where two edges of a face leave a vertex in the same direction (a chamfer
// cone tangent to a flat, a crescent between tangent fillets), the face tapers to nothing and
// its triangle at the tip is a needle whose angle is the angle its two far corners make seen
// from the tip. Where the edges part faster than linearly, that angle grows with the length of
// the first segments, while the face's narrowness asks for short ones: the tip triangle (and
// the tets on it) came out with angles of a degree or two. The first node on both edges is
// pinned where the tip triangle's angle is good enough instead. Where the edges part so slowly
// that no pin gets there (a crescent between tangent fillets, 1.3 degrees), the tip is zipped:
// the two edges share their nodes from the vertex as far as the strip between them stays much
// narrower than an element, so that the face's mesh starts where it is wide enough and its
// neighbours meet along the zipped part. A hole whose wire touches another wire of the face at a
// vertex they share, tangentially (a bore tangent to its plate's edge), makes such corners too,
// between an edge of each wire: those are pinned only (a zip would join the two loops).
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

/// Two edges of a zero-angle corner zipped from their common vertex: their first `nodes` nodes
/// after it are shared, the k-th (k = 1..nodes) midway between their points at arc length
/// length * k / nodes from the vertex. Both edges' pins at these ends are `length`.
struct TangentCornerZip
{
  int edge[2];       // in the edge map, from 0
  bool atFirst[2];   // the vertex is the edge's first (forward orientation)
  double length = 0; // along both edges
  int nodes = 1;
};

struct TangentCorners
{
  std::vector<TangentCornerPin> pins; // by edge index - 1
  std::vector<TangentCornerZip> zips;
};

/// For every edge of `edges` (by index - 1): the pins of the zero-angle corners of `faces` at
/// its ends. A corner is one whose two edges' tangents, and chords to a hundredth of the shorter
/// edge, make an angle below 3 degrees. Its pin is the shortest length, no shorter than size(tip),
/// at which the tip triangle's angle reaches 30 degrees (else the length where it is largest),
/// at most 0.45 of either edge, 5 size(tip) (the neighbouring faces still take it) and
/// maxLength(edge index - 1); none where that would not make the angle at least 1.5 times the
/// one at size(tip), or where the tip triangle lies off the face (a corner of 360 degrees).
/// A corner whose best pin leaves the tip below 15 degrees is zipped instead, over the longest
/// length (at most 0.45 of either edge) along which the edges stay within a quarter of
/// size(tip) of each other, when that is at least size(tip), its two edge ends take part in no
/// other corner and the faces across its two edges are two other faces (no seam, no face that
/// would touch itself); its nodes are at most size(tip) and maxLength apart.
TangentCorners tangentCorners(
  const TopTools_IndexedMapOfShape& faces,
  const TopTools_IndexedMapOfShape& edges,
  const std::function<std::vector<TopoDS_Edge>(const TopoDS_Wire&, const TopoDS_Face&)>& wireEdges,
  const std::function<double(const gp_Pnt&)>& size,
  const std::function<double(int)>& maxLength);

} // namespace afm

#endif
