// The exact shape as BRepTools ASCII text (geometry and topology, no triangulation) and back:
// how the reader's worker process hands its shape over, and what the reader's output carries.
#ifndef afm_ShapeText_h
#define afm_ShapeText_h

#include <TopoDS_Shape.hxx>

#include <string>

namespace afm
{
// shapeToText returns "" if OCCT fails or crashes; the three-argument form says why.
std::string shapeToText(const TopoDS_Shape& shape);
bool shapeToText(const TopoDS_Shape& shape, std::string& text, std::string& error);
bool shapeFromText(const std::string& text, TopoDS_Shape& shape, std::string& error);
}

#endif
