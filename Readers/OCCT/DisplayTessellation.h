// The reader's display tessellation: triangles per face and polylines per edge, for drawing only.
// OCCT's BRepMesh can run for many minutes on one face (seen on a helical NURBS spring, inside
// BRepMesh_Delaun::frontierAdjust), so each face and edge is tessellated in a worker process
// with a time limit; what fails or runs out is tried again with a coarser deflection, then shown
// by its edges only, with a warning. It never blocks the exact shape from reaching the output.
#ifndef afm_DisplayTessellation_h
#define afm_DisplayTessellation_h

#include <TopoDS_Shape.hxx>

#include <functional>
#include <string>
#include <vector>

namespace afm
{
struct DisplayTessellationOptions
{
  double deflection = 0;     // absolute chordal deflection of the first attempt
  double angle = 0.35;       // angular deflection (radians) of the first attempt
  double coarsening = 10;    // the second attempt's deflection is this many times larger
  double itemSeconds = 10;   // the longest one face or edge may take (half in the second attempt)
  double totalSeconds = 120; // the whole first attempt; what is left then goes to the second
  bool isolate = true;       // in a forked worker process (else in this one, guarded)
  std::function<void(double)> progress; // 0..1
  std::function<bool()> abortRequested; // polled; true stops the work
};

// Level of detail an item ended with.
enum class DisplayLevel
{
  Requested = 0, // the requested deflection
  Coarse = 1,    // the coarser second attempt
  None = 2       // nothing (a face is then drawn by its edges only)
};

struct DisplayFaceMesh
{
  std::vector<double> points; // x y z, in the shape's coordinates
  std::vector<int> triangles; // 0-based, in the face's forward orientation
  DisplayLevel level = DisplayLevel::None;
};

struct DisplayEdgeLine
{
  std::vector<double> points; // x y z along the edge; empty for degenerate edges
  DisplayLevel level = DisplayLevel::None;
};

struct DisplayTessellation
{
  bool aborted = false;
  std::vector<DisplayFaceMesh> faces; // in the order of TopExp::MapShapes(shape, TopAbs_FACE)
  std::vector<DisplayEdgeLine> edges; // in the order of TopExp::MapShapes(shape, TopAbs_EDGE)
  std::vector<std::string> warnings;  // which faces or edges fell back, and why
};

// Never throws and never lets a crash or a hang inside OCCT reach the caller.
DisplayTessellation tessellateForDisplay(const TopoDS_Shape& shape,
                                         const DisplayTessellationOptions& options);
}

#endif
