// Loading a CAD file into an exact OCCT B-Rep shape: read, sew, build solids, heal.
// Private to the project's VTK modules; OCCT types stay behind this header.
#ifndef afm_BRepModel_h
#define afm_BRepModel_h

#include <TopoDS_Shape.hxx>

#include <array>
#include <functional>
#include <string>
#include <vector>

namespace afm
{
enum class CADFormat
{
  Auto = 0, // from the file extension
  IGES = 1,
  STEP = 2,
  BRep = 3
};

struct BRepLoadOptions
{
  CADFormat format = CADFormat::Auto;
  // Largest sewing tolerance, relative to the bounding-box diagonal. Sewing tries
  // tolerances from 1e-3 of it upwards and keeps the first that closes every shell.
  double sewingTolerance = 1e-3;
  bool heal = true;
  // Output length unit ("MM", "M", "IN", ...); empty keeps the file's own unit.
  std::string outputUnit;
  std::function<void(double)> progress; // 0..1
  // Wall-clock budget of one load in seconds (<= 0: none). The stages that report progress
  // (transfer, sewing, healing, gluing) stop when it is spent and the load fails with
  // "timed out after N s while sewing". Reading the file itself cannot be interrupted.
  double timeBudgetSeconds = 300;
  // Load in a forked worker process and take the shape back as BRep text, so that what OCCT
  // does wrong on a malformed file (heap corruption, an abort, a hang in a stage that cannot be
  // interrupted) ends the worker, not the caller: the load fails with "OCCT crashed while
  // transferring ..." or "timed out ..." (the worker is killed 30 s after the budget). Without it (or if fork() fails) crashes that raise a
  // signal are still caught in-process (OCCTGuard.h), but memory corruption is not.
  bool isolate = true;
};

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

struct BRepLoadResult
{
  bool ok = false;
  // Set when !ok: "<file name>: what is wrong", e.g. "a.igs: OCCT crashed while healing: ...".
  std::string error;
  std::vector<std::string> warnings;
  TopoDS_Shape shape;    // compound of solids, then open shells / loose faces
  std::string shapeText; // when ok: `shape` as BRepTools text (what shapeToText gives)
  BRepSummary summary;
};

// Returns the format implied by the file name's extension (any case), or Auto if unknown.
CADFormat formatFromExtension(const std::string& fileName);

// Never throws and never lets a crash inside OCCT end the process (see OCCTGuard.h).
BRepLoadResult loadBRepFile(const std::string& fileName, const BRepLoadOptions& options);

// Topology counts, volume and bounds of a shape (the unit fields are left empty). Throws
// std::runtime_error (OCCTStageError) if OCCT fails or crashes on the shape.
BRepSummary summarizeShape(const TopoDS_Shape& shape);

// The exact shape as BRepTools ASCII text (geometry and topology, no triangulation) and back.
// shapeToText returns "" if OCCT fails or crashes; the three-argument form says why.
std::string shapeToText(const TopoDS_Shape& shape);
bool shapeToText(const TopoDS_Shape& shape, std::string& text, std::string& error);
bool shapeFromText(const std::string& text, TopoDS_Shape& shape, std::string& error);

// The short IGES name of a length unit ("INCH" -> "IN", "millimetre" -> "MM").
std::string canonicalUnitName(const std::string& unitName);

// Millimetres per unit for an IGES/STEP length unit name ("MM", "INCH", "M", ...); 0 if unknown.
double millimetresPerUnit(const std::string& unitName);
}

#endif
