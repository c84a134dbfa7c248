// What a loaded shape holds: topology counts, closedness, volume and bounds.
#ifndef afm_ShapeSummary_h
#define afm_ShapeSummary_h

#include <TopoDS_Shape.hxx>

#include <array>
#include <string>

namespace afm
{
struct BRepSummary
{
  int solids = 0;
  int shells = 0;
  int closedShells = 0;
  int faces = 0;
  int edges = 0;
  int freeEdges = 0;
  double volume = 0; // sum of the solids' volumes, each counted positive
  std::array<double, 6> bounds{ { 0, 0, 0, 0, 0, 0 } }; // xmin,xmax,ymin,ymax,zmin,zmax
  std::string unit;                                     // output length unit name
  std::string fileUnit;                                 // unit written in the file
  double sewingToleranceUsed = 0;                       // absolute; 0 if no sewing
};

// Topology counts, volume and bounds of a shape (the unit fields are left empty). Throws
// std::runtime_error (OCCTStageError) if OCCT fails or crashes on the shape.
BRepSummary summarizeShape(const TopoDS_Shape& shape);

// Edges used by exactly one face (once), i.e. holes in the boundary; seams, poles and edges
// collapsed to a point do not count.
int countFreeEdges(const TopoDS_Shape& shape);
}

#endif
