#include "BRepModel.h"

#include "AssemblyGlue.h"
#include "OCCTMessages.h"

#include <BRepAdaptor_Curve.hxx>
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <GProp_GProps.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESModel.hxx>
#include <Interface_Static.hxx>
#include <Precision.hxx>
#include <STEPControl_Reader.hxx>
#include <ShapeFix_Shape.hxx>
#include <ShapeFix_Solid.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_SequenceOfAsciiString.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <sstream>

namespace afm
{
namespace
{
std::string upper(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
  return s;
}

std::string trim(const std::string& s)
{
  const auto first = s.find_first_not_of(" \t\r\n");
  const auto last = s.find_last_not_of(" \t\r\n");
  return first == std::string::npos ? std::string() : s.substr(first, last - first + 1);
}

double boundingDiagonal(const TopoDS_Shape& shape)
{
  Bnd_Box box;
  BRepBndLib::Add(shape, box, Standard_False);
  if (box.IsVoid())
  {
    return 0;
  }
  return std::sqrt(box.SquareExtent());
}

// An edge bounds the region of its face only if it is neither a seam (both sides on the
// same face), nor degenerate (a pole), nor collapsed to a point within its tolerance.
bool isBoundaryCandidate(const TopoDS_Edge& edge)
{
  if (BRep_Tool::Degenerated(edge))
  {
    return false;
  }
  if (!BRep_Tool::IsGeometric(edge))
  {
    return true;
  }
  BRepAdaptor_Curve curve(edge);
  const double length = GCPnts_AbscissaPoint::Length(curve);
  return length > 2 * BRep_Tool::Tolerance(edge);
}

// Edges used by exactly one face (once), i.e. holes in the boundary.
int countFreeEdges(const TopoDS_Shape& shape)
{
  TopTools_IndexedDataMapOfShapeListOfShape edgeFaces;
  TopExp::MapShapesAndUniqueAncestors(shape, TopAbs_EDGE, TopAbs_FACE, edgeFaces);
  int count = 0;
  for (int i = 1; i <= edgeFaces.Extent(); ++i)
  {
    const TopTools_ListOfShape& faces = edgeFaces(i);
    if (faces.Extent() != 1)
    {
      continue;
    }
    const TopoDS_Edge& edge = TopoDS::Edge(edgeFaces.FindKey(i));
    const TopoDS_Face& face = TopoDS::Face(faces.First());
    if (BRep_Tool::IsClosed(edge, face) || !isBoundaryCandidate(edge))
    {
      continue;
    }
    ++count;
  }
  return count;
}

// Sews loose faces at tolerances growing by decades up to maxTolerance, keeping the first
// result without free edges (or the one with the fewest). Sewing first runs without cutting
// edges: cutting joins an edge to part of a longer one, which is needed when CAD faces are split
// differently on the two sides of an edge, but it also fuses separate bodies that merely touch
// along a line (a box standing on a larger box) into one non-manifold shell.
TopoDS_Shape sewFaces(const std::vector<TopoDS_Shape>& faces,
                      double maxTolerance,
                      double& toleranceUsed)
{
  TopoDS_Shape best;
  int bestFree = -1;
  for (const bool cutting : { false, true })
  {
    for (double tol = maxTolerance * 1e-3; tol <= maxTolerance * 1.0001; tol *= 10)
    {
      BRepBuilderAPI_Sewing sewing(tol, Standard_True, Standard_True, cutting, Standard_False);
      for (const auto& f : faces)
      {
        sewing.Add(f);
      }
      sewing.Perform();
      TopoDS_Shape sewn = sewing.SewedShape();
      if (sewn.IsNull())
      {
        continue;
      }
      const int freeEdges = countFreeEdges(sewn);
      if (bestFree < 0 || freeEdges < bestFree)
      {
        best = sewn;
        bestFree = freeEdges;
        toleranceUsed = tol;
      }
      if (freeEdges == 0)
      {
        return best;
      }
    }
  }
  return best;
}

// Turns a closed shell into a solid whose boundary normals point outwards.
bool solidFromClosedShell(const TopoDS_Shell& shell, TopoDS_Solid& solid)
{
  if (countFreeEdges(shell) != 0)
  {
    return false;
  }
  solid = ShapeFix_Solid().SolidFromShell(shell);
  if (solid.IsNull())
  {
    return false;
  }
  GProp_GProps props;
  BRepGProp::VolumeProperties(solid, props);
  // SolidFromShell can orient the shell inwards (seen on OCCT's BIGES.igs): then build the solid
  // from the shell as sewn, or reversed, whichever encloses a positive volume.
  for (const TopoDS_Shape& candidate : { TopoDS_Shape(shell), shell.Reversed() })
  {
    if (props.Mass() > 0)
    {
      break;
    }
    BRep_Builder builder;
    builder.MakeSolid(solid);
    builder.Add(solid, candidate);
    BRepGProp::VolumeProperties(solid, props);
  }
  return props.Mass() > 0;
}

// Keeps the solids of the file; sews the faces outside any solid and makes a solid of every
// shell that closes (loose faces of an assembly, with coincident faces, go through Maker
// Volume instead). Touching solids are glued so they share their common faces. Open shells and
// lone faces are kept too.
TopoDS_Shape buildSolids(const TopoDS_Shape& input,
                         double relativeSewingTolerance,
                         BRepLoadResult& result)
{
  std::vector<TopoDS_Shape> solids, openParts;
  for (TopExp_Explorer ex(input, TopAbs_SOLID); ex.More(); ex.Next())
  {
    solids.push_back(ex.Current());
  }
  std::vector<TopoDS_Shape> looseFaces;
  for (TopExp_Explorer ex(input, TopAbs_FACE, TopAbs_SOLID); ex.More(); ex.Next())
  {
    looseFaces.push_back(ex.Current());
  }

  const double diagonal = boundingDiagonal(input);
  const double maxTolerance = relativeSewingTolerance * diagonal;
  std::vector<TopoDS_Shape> assembled;
  if (!looseFaces.empty() && hasCoincidentFaces(looseFaces, maxTolerance * 1e-3))
  {
    assembled = solidsFromFaces(looseFaces, maxTolerance * 1e-3);
    result.summary.sewingToleranceUsed = maxTolerance * 1e-3;
  }
  if (!assembled.empty())
  {
    solids.insert(solids.end(), assembled.begin(), assembled.end());
  }
  else if (!looseFaces.empty())
  {
    double toleranceUsed = 0;
    TopoDS_Shape sewn = sewFaces(looseFaces, maxTolerance, toleranceUsed);
    result.summary.sewingToleranceUsed = toleranceUsed;
    if (sewn.IsNull())
    {
      openParts = looseFaces;
    }
    else
    {
      BRep_Builder builder;
      auto addShellOrSolid = [&](const TopoDS_Shell& shell)
      {
        TopoDS_Solid solid;
        if (solidFromClosedShell(shell, solid))
          solids.push_back(solid);
        else
          openParts.push_back(shell);
      };
      for (TopExp_Explorer ex(sewn, TopAbs_SHELL); ex.More(); ex.Next())
      {
        addShellOrSolid(TopoDS::Shell(ex.Current()));
      }
      // A single face closed on itself (a periodic NURBS sphere) is a shell of its own.
      for (TopExp_Explorer ex(sewn, TopAbs_FACE, TopAbs_SHELL); ex.More(); ex.Next())
      {
        TopoDS_Shell shell;
        builder.MakeShell(shell);
        builder.Add(shell, ex.Current());
        addShellOrSolid(shell);
      }
    }
  }

  solids = glueTouchingSolids(
    solids, std::max(maxTolerance * 1e-3, Precision::Confusion()), result.warnings);
  BRep_Builder builder;
  TopoDS_Compound compound;
  builder.MakeCompound(compound);
  for (const auto& s : solids)
  {
    builder.Add(compound, s);
  }
  for (const auto& part : openParts)
  {
    builder.Add(compound, part);
  }
  return compound;
}

bool readIGES(const std::string& fileName,
              TopoDS_Shape& shape,
              std::string& fileUnit,
              std::string& error)
{
  Interface_Static::SetCVal("xstep.cascade.unit", "MM");
  IGESControl_Reader reader;
  if (reader.ReadFile(fileName.c_str()) != IFSelect_RetDone)
  {
    error = "not a readable IGES file (the Start/Global/Directory/Parameter sections could not "
            "be parsed)";
    return false;
  }
  const Handle(IGESData_IGESModel) model = reader.IGESModel();
  if (model.IsNull() || model->NbEntities() == 0)
  {
    error = "the IGES file holds no entities";
    return false;
  }
  const IGESData_GlobalSection& global = model->GlobalSection();
  fileUnit = global.UnitName().IsNull() ? std::string() : trim(global.UnitName()->ToCString());
  if (millimetresPerUnit(fileUnit) == 0)
  {
    static const char* flagNames[] = { "",  "IN", "MM",  "",   "FT", "MI",
                                       "M", "KM", "MIL", "UM", "CM", "UIN" };
    const int flag = global.UnitFlag();
    fileUnit = (flag >= 1 && flag <= 11 && flag != 3) ? flagNames[flag] : "MM";
  }
  reader.SetReadVisible(Standard_False);
  if (reader.NbRootsForTransfer() == 0)
  {
    error = "the IGES file has no entity that can be transferred to a shape";
    return false;
  }
  reader.TransferRoots();
  shape = reader.OneShape();
  return true;
}

std::string stepUnitName(const std::string& name)
{
  const std::string n = upper(name);
  if (n.find("MILLI") != std::string::npos)
    return "MM";
  if (n.find("CENTI") != std::string::npos)
    return "CM";
  if (n.find("MICRO") != std::string::npos)
    return "UM";
  if (n.find("KILO") != std::string::npos)
    return "KM";
  if (n.find("INCH") != std::string::npos)
    return "IN";
  if (n.find("FOOT") != std::string::npos || n.find("FEET") != std::string::npos)
    return "FT";
  if (n.find("METRE") != std::string::npos || n.find("METER") != std::string::npos)
    return "M";
  return "MM";
}

bool readSTEP(const std::string& fileName,
              TopoDS_Shape& shape,
              std::string& fileUnit,
              std::string& error)
{
  Interface_Static::SetCVal("xstep.cascade.unit", "MM");
  STEPControl_Reader reader;
  if (reader.ReadFile(fileName.c_str()) != IFSelect_RetDone)
  {
    error = "not a readable STEP file";
    return false;
  }
  TColStd_SequenceOfAsciiString lengthUnits, angleUnits, solidAngleUnits;
  reader.FileUnits(lengthUnits, angleUnits, solidAngleUnits);
  fileUnit = lengthUnits.IsEmpty() ? "MM" : stepUnitName(lengthUnits.First().ToCString());
  if (reader.NbRootsForTransfer() == 0)
  {
    error = "the STEP file has no entity that can be transferred to a shape";
    return false;
  }
  reader.TransferRoots();
  shape = reader.OneShape();
  return true;
}

bool readBRep(const std::string& fileName,
              TopoDS_Shape& shape,
              std::string& fileUnit,
              std::string& error)
{
  BRep_Builder builder;
  if (!BRepTools::Read(shape, fileName.c_str(), builder) || shape.IsNull())
  {
    error = "not a readable OCCT BRep file";
    return false;
  }
  fileUnit = "MM"; // BRep files carry no unit; OCCT's convention is millimetres.
  return true;
}

TopoDS_Shape scaled(const TopoDS_Shape& shape, double factor)
{
  gp_Trsf trsf;
  trsf.SetScale(gp_Pnt(0, 0, 0), factor);
  BRepBuilderAPI_Transform transform(shape, trsf, Standard_True);
  return transform.Shape();
}
}

std::string canonicalUnitName(const std::string& unitName)
{
  static const char* names[][2] = { { "MILLIMETRE", "MM" }, { "MILLIMETER", "MM" },
                                    { "METRE", "M" },       { "METER", "M" },
                                    { "MICRON", "UM" },     { "INCH", "IN" },
                                    { "FOOT", "FT" },       { "MILE", "MI" } };
  const std::string u = upper(trim(unitName));
  for (const auto& pair : names)
  {
    if (u == pair[0])
      return pair[1];
  }
  return u;
}

CADFormat formatFromExtension(const std::string& fileName)
{
  const auto dot = fileName.find_last_of('.');
  if (dot == std::string::npos)
  {
    return CADFormat::Auto;
  }
  const std::string ext = upper(fileName.substr(dot + 1));
  if (ext == "IGS" || ext == "IGES")
    return CADFormat::IGES;
  if (ext == "STP" || ext == "STEP")
    return CADFormat::STEP;
  if (ext == "BREP" || ext == "BRP")
    return CADFormat::BRep;
  return CADFormat::Auto;
}

double millimetresPerUnit(const std::string& unitName)
{
  const std::string u = upper(trim(unitName));
  if (u == "MM" || u == "MILLIMETRE" || u == "MILLIMETER")
    return 1.0;
  if (u == "CM")
    return 10.0;
  if (u == "M" || u == "METRE" || u == "METER")
    return 1000.0;
  if (u == "KM")
    return 1e6;
  if (u == "UM" || u == "MICRON")
    return 1e-3;
  if (u == "IN" || u == "INCH")
    return 25.4;
  if (u == "FT" || u == "FOOT")
    return 304.8;
  if (u == "MI" || u == "MILE")
    return 1609344.0;
  if (u == "MIL")
    return 0.0254;
  if (u == "UIN")
    return 25.4e-6;
  return 0;
}

BRepSummary summarizeShape(const TopoDS_Shape& shape)
{
  BRepSummary s;
  TopTools_IndexedMapOfShape solids, shells, faces, edges;
  TopExp::MapShapes(shape, TopAbs_SOLID, solids);
  TopExp::MapShapes(shape, TopAbs_SHELL, shells);
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  TopExp::MapShapes(shape, TopAbs_EDGE, edges);
  s.solids = solids.Extent();
  s.shells = shells.Extent();
  s.faces = faces.Extent();
  s.edges = edges.Extent();
  for (int i = 1; i <= shells.Extent(); ++i)
  {
    if (countFreeEdges(shells(i)) == 0)
    {
      ++s.closedShells;
    }
  }
  s.freeEdges = countFreeEdges(shape);
  for (int i = 1; i <= solids.Extent(); ++i)
  {
    // The adaptive integration: the default Gauss rule is ~1% off on NURBS faces.
    GProp_GProps props;
    BRepGProp::VolumeProperties(solids(i), props, 1e-9);
    s.volume += props.Mass();
  }
  // Tight bounds of the geometry, without the shape tolerances Bnd_Box adds by default.
  Bnd_Box box;
  BRepBndLib::AddOptimal(shape, box, Standard_False, Standard_False);
  if (!box.IsVoid())
  {
    box.Get(s.bounds[0], s.bounds[2], s.bounds[4], s.bounds[1], s.bounds[3], s.bounds[5]);
  }
  return s;
}

std::string shapeToText(const TopoDS_Shape& shape)
{
  std::ostringstream out;
  BRepTools::Write(shape, out, Standard_False, Standard_False, TopTools_FormatVersion_CURRENT);
  return out.str();
}

bool shapeFromText(const std::string& text, TopoDS_Shape& shape, std::string& error)
{
  try
  {
    std::istringstream in(text);
    BRep_Builder builder;
    BRepTools::Read(shape, in, builder);
  }
  catch (const Standard_Failure& failure)
  {
    error = std::string("the BRep text could not be parsed: ") + failure.GetMessageString();
    return false;
  }
  if (shape.IsNull())
  {
    error = "the BRep text holds no shape";
    return false;
  }
  return true;
}

BRepLoadResult loadBRepFile(const std::string& fileName, const BRepLoadOptions& options)
{
  BRepLoadResult result;
  auto fail = [&](const std::string& why)
  {
    result.ok = false;
    result.error = why;
    return result;
  };
  auto progress = [&](double f)
  {
    if (options.progress)
      options.progress(f);
  };

  if (fileName.empty())
  {
    return fail("no file name given");
  }
  {
    std::ifstream probe(fileName, std::ios::binary | std::ios::ate);
    if (!probe)
    {
      return fail("the file does not exist or cannot be opened");
    }
    if (probe.tellg() <= 0)
    {
      return fail("the file is empty");
    }
  }
  CADFormat format =
    options.format == CADFormat::Auto ? formatFromExtension(fileName) : options.format;
  if (format == CADFormat::Auto)
  {
    format = CADFormat::IGES;
  }

  std::vector<std::string> occtMessages;
  try
  {
    ScopedOCCTMessageCapture capture(occtMessages);
    TopoDS_Shape shape;
    std::string fileUnit, error;
    progress(0.05);
    bool read = false;
    switch (format)
    {
      case CADFormat::STEP:
        read = readSTEP(fileName, shape, fileUnit, error);
        break;
      case CADFormat::BRep:
        read = readBRep(fileName, shape, fileUnit, error);
        break;
      default:
        read = readIGES(fileName, shape, fileUnit, error);
    }
    if (!read)
    {
      return fail(error);
    }
    progress(0.5);
    if (shape.IsNull() || !TopExp_Explorer(shape, TopAbs_FACE).More())
    {
      return fail("the file contains no surface geometry (no faces could be built from it)");
    }

    shape = buildSolids(shape, options.sewingTolerance, result);
    progress(0.8);
    if (options.heal && !BRepCheck_Analyzer(shape).IsValid())
    {
      ShapeFix_Shape fix(shape);
      fix.Perform();
      shape = fix.Shape();
      result.warnings.emplace_back("the shape failed the B-Rep validity check and was healed");
    }

    const std::string outputUnit = options.outputUnit.empty() ? fileUnit : options.outputUnit;
    const double outMM = millimetresPerUnit(outputUnit);
    if (outMM == 0)
    {
      return fail("unknown output unit '" + outputUnit + "'");
    }
    if (std::abs(outMM - 1.0) > 1e-12)
    {
      shape = scaled(shape, 1.0 / outMM);
      result.summary.sewingToleranceUsed /= outMM;
    }

    const double sewTol = result.summary.sewingToleranceUsed;
    result.summary = summarizeShape(shape);
    result.summary.sewingToleranceUsed = sewTol;
    result.summary.unit = canonicalUnitName(outputUnit);
    result.summary.fileUnit = canonicalUnitName(fileUnit);
    result.shape = shape;
    progress(1.0);
  }
  catch (const Standard_Failure& failure)
  {
    return fail(std::string("OpenCASCADE failed on the file: ") + failure.GetMessageString());
  }
  catch (const std::exception& e)
  {
    return fail(std::string("reading failed: ") + e.what());
  }

  if (result.summary.freeEdges > 0)
  {
    result.warnings.push_back(
      "the model is not closed: " + std::to_string(result.summary.freeEdges) +
      " free edge(s) remain after sewing");
  }
  result.ok = true;
  return result;
}
}
