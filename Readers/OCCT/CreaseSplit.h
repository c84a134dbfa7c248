// Faces with a crease inside: a line of the parameter plane (a knot line where the surface is
// only C0) across which the surface's derivative turns or changes its length abruptly, such as
// the corners of a degree-1 section or a flat cap joined to a wall within one B-spline. The
// surface metric jumps there, so triangles of the parameter plane that straddle the line get
// chords that cut across their neighbours. The surface mesher meshes such a face as the pieces
// between its creases (OCCT's ShapeUpgrade_ShapeDivide), and reports the pieces under the
// face's own FaceId. The reader divides the faces of touching solids before gluing them: a flat
// cap inside one B-spline with the walls hides the face where two parts meet from the General
// Fuse. Knot lines where the surface stays smooth (C0 in its parameters, but the
// derivative keeps its direction and nearly its length) are left alone.
#ifndef afm_CreaseSplit_h
#define afm_CreaseSplit_h

#include <TopoDS_Shape.hxx>

#include <vector>

namespace afm
{
struct CreaseSplit
{
  TopoDS_Shape shape;            // the input with its creased faces divided, or the input itself
  std::vector<int> originalFace; // per face of `shape` (TopExp::MapShapes order, 0-based): the
                                 // index of the input face it is part of
  int inputFaces = 0;            // faces of the input
  int creasedFaces = 0;          // input faces that were divided
};

// Divides the faces of `input` at their creases. Where OCCT cannot, or the division would
// change the solids, returns the input unchanged (with the identity in originalFace).
CreaseSplit splitFacesAtCreases(const TopoDS_Shape& input);
}

#endif
