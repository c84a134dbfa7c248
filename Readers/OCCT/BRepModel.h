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
};

struct BRepSummary
{
  int solids = 0;
  int shells = 0;
  int closedShells = 0;
  int faces = 0;
  int edges = 0;
  int freeEdges = 0;
  double volume = 0;
  std::array<double, 6> bounds{ { 0, 0, 0, 0, 0, 0 } }; // xmin,xmax,ymin,ymax,zmin,zmax
  std::string unit;                                     // output length unit name
  std::string fileUnit;                                 // unit written in the file
  double sewingToleranceUsed = 0;                       // absolute; 0 if no sewing
};

struct BRepLoadResult
{
  bool ok = false;
  std::string error; // set when !ok: what is wrong with the file
  std::vector<std::string> warnings;
  TopoDS_Shape shape; // compound of solids, then open shells / loose faces
  BRepSummary summary;
};

// Returns the format implied by the file name's extension (any case), or Auto if unknown.
CADFormat formatFromExtension(const std::string& fileName);

BRepLoadResult loadBRepFile(const std::string& fileName, const BRepLoadOptions& options);

// Topology counts, volume and bounds of a shape (the unit fields are left empty).
BRepSummary summarizeShape(const TopoDS_Shape& shape);

// The exact shape as BRepTools ASCII text (geometry and topology, no triangulation) and back.
std::string shapeToText(const TopoDS_Shape& shape);
bool shapeFromText(const std::string& text, TopoDS_Shape& shape, std::string& error);

// The short IGES name of a length unit ("INCH" -> "IN", "millimetre" -> "MM").
std::string canonicalUnitName(const std::string& unitName);

// Millimetres per unit for an IGES/STEP length unit name ("MM", "INCH", "M", ...); 0 if unknown.
double millimetresPerUnit(const std::string& unitName);
}

#endif
