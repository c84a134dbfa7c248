#include "BRepModel.h"

#include "AssemblyGlue.h"
#include "IsolatedWorker.h"
#include "OCCTGuard.h"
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
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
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
                      double& toleranceUsed,
                      OCCTDeadline& deadline)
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
      sewing.Perform(deadline.range());
      deadline.check("sewing");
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
                         BRepLoadResult& result,
                         OCCTDeadline& deadline)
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
  runOCCTStage("building solids from the faces of an assembly",
               [&]
               {
                 if (!looseFaces.empty() && hasCoincidentFaces(looseFaces, maxTolerance * 1e-3))
                 {
                   assembled = solidsFromFaces(looseFaces, maxTolerance * 1e-3, deadline.range());
                   deadline.check("building solids from the faces of an assembly");
                   result.summary.sewingToleranceUsed = maxTolerance * 1e-3;
                 }
               });
  if (!assembled.empty())
  {
    solids.insert(solids.end(), assembled.begin(), assembled.end());
  }
  else if (!looseFaces.empty())
  {
    double toleranceUsed = 0;
    TopoDS_Shape sewn;
    runOCCTStage("sewing",
                 [&] { sewn = sewFaces(looseFaces, maxTolerance, toleranceUsed, deadline); });
    result.summary.sewingToleranceUsed = toleranceUsed;
    if (sewn.IsNull())
    {
      openParts = looseFaces;
    }
    else
    {
      runOCCTStage("making solids from closed shells",
                   [&]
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
                     // A single face closed on itself (a periodic NURBS sphere) is a shell of its
                     // own.
                     for (TopExp_Explorer ex(sewn, TopAbs_FACE, TopAbs_SHELL); ex.More(); ex.Next())
                     {
                       TopoDS_Shell shell;
                       builder.MakeShell(shell);
                       builder.Add(shell, ex.Current());
                       addShellOrSolid(shell);
                     }
                   });
    }
  }

  runOCCTStage("gluing touching solids",
               [&]
               {
                 solids = glueTouchingSolids(solids,
                                             std::max(maxTolerance * 1e-3, Precision::Confusion()),
                                             result.warnings,
                                             deadline.range());
                 deadline.check("gluing touching solids");
               });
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
              std::string& error,
              OCCTDeadline& deadline)
{
  Interface_Static::SetCVal("xstep.cascade.unit", "MM");
  IGESControl_Reader reader;
  IFSelect_ReturnStatus status = IFSelect_RetVoid;
  runOCCTStage("reading", [&] { status = reader.ReadFile(fileName.c_str()); });
  if (status != IFSelect_RetDone)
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
  int roots = 0;
  runOCCTStage("listing the entities to transfer", [&] { roots = reader.NbRootsForTransfer(); });
  if (roots == 0)
  {
    error = "the IGES file has no entity that can be transferred to a shape";
    return false;
  }
  runOCCTStage("transferring the entities to shapes",
               [&]
               {
                 reader.TransferRoots(deadline.range());
                 deadline.check("transferring the entities to shapes");
                 shape = reader.OneShape();
               });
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
              std::string& error,
              OCCTDeadline& deadline)
{
  Interface_Static::SetCVal("xstep.cascade.unit", "MM");
  STEPControl_Reader reader;
  IFSelect_ReturnStatus status = IFSelect_RetVoid;
  runOCCTStage("reading", [&] { status = reader.ReadFile(fileName.c_str()); });
  if (status != IFSelect_RetDone)
  {
    error = "not a readable STEP file";
    return false;
  }
  int roots = 0;
  runOCCTStage("listing the entities to transfer",
               [&]
               {
                 TColStd_SequenceOfAsciiString lengthUnits, angleUnits, solidAngleUnits;
                 reader.FileUnits(lengthUnits, angleUnits, solidAngleUnits);
                 fileUnit =
                   lengthUnits.IsEmpty() ? "MM" : stepUnitName(lengthUnits.First().ToCString());
                 roots = reader.NbRootsForTransfer();
               });
  if (roots == 0)
  {
    error = "the STEP file has no entity that can be transferred to a shape";
    return false;
  }
  runOCCTStage("transferring the entities to shapes",
               [&]
               {
                 reader.TransferRoots(deadline.range());
                 deadline.check("transferring the entities to shapes");
                 shape = reader.OneShape();
               });
  return true;
}

bool readBRep(const std::string& fileName,
              TopoDS_Shape& shape,
              std::string& fileUnit,
              std::string& error)
{
  BRep_Builder builder;
  bool read = false;
  runOCCTStage("reading", [&] { read = BRepTools::Read(shape, fileName.c_str(), builder); });
  if (!read || shape.IsNull())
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
  runOCCTStage("summarizing the shape",
               [&]
               {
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
                 // Tight bounds of the geometry, without the shape tolerances Bnd_Box adds by
                 // default.
                 Bnd_Box box;
                 BRepBndLib::AddOptimal(shape, box, Standard_False, Standard_False);
                 if (!box.IsVoid())
                 {
                   box.Get(
                     s.bounds[0], s.bounds[2], s.bounds[4], s.bounds[1], s.bounds[3], s.bounds[5]);
                 }
               });
  return s;
}

bool shapeToText(const TopoDS_Shape& shape, std::string& text, std::string& error)
{
  try
  {
    runOCCTStage("writing the shape as BRep text",
                 [&]
                 {
                   std::ostringstream out;
                   BRepTools::Write(
                     shape, out, Standard_False, Standard_False, TopTools_FormatVersion_CURRENT);
                   if (!out)
                   {
                     throw std::runtime_error("the stream failed");
                   }
                   text = out.str();
                 });
  }
  catch (const OCCTStageError& e)
  {
    text.clear();
    error = e.what();
    return false;
  }
  return true;
}

std::string shapeToText(const TopoDS_Shape& shape)
{
  std::string text, error;
  shapeToText(shape, text, error);
  return text;
}

bool shapeFromText(const std::string& text, TopoDS_Shape& shape, std::string& error)
{
  try
  {
    runOCCTStage("parsing the BRep text",
                 [&]
                 {
                   std::istringstream in(text);
                   BRep_Builder builder;
                   BRepTools::Read(shape, in, builder);
                 });
  }
  catch (const OCCTStageError& e)
  {
    shape.Nullify();
    error = std::string("the BRep text could not be parsed: ") + e.what();
    return false;
  }
  if (shape.IsNull())
  {
    error = "the BRep text holds no shape";
    return false;
  }
  return true;
}

namespace
{
// The whole load in the calling process; the errors do not name the file yet.
BRepLoadResult loadHere(const std::string& fileName, const BRepLoadOptions& options)
{
  BRepLoadResult result;
  auto fail = [&](const std::string& why)
  {
    result.ok = false;
    result.error = why;
    result.shape.Nullify();
    return result;
  };
  auto progress = [&](double f)
  {
    if (options.progress)
      options.progress(f);
  };

  CADFormat format =
    options.format == CADFormat::Auto ? formatFromExtension(fileName) : options.format;
  if (format == CADFormat::Auto)
  {
    format = CADFormat::IGES;
  }

  std::vector<std::string> occtMessages;
  OCCTDeadline deadline(options.timeBudgetSeconds);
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
        read = readSTEP(fileName, shape, fileUnit, error, deadline);
        break;
      case CADFormat::BRep:
        read = readBRep(fileName, shape, fileUnit, error);
        break;
      default:
        read = readIGES(fileName, shape, fileUnit, error, deadline);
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

    shape = buildSolids(shape, options.sewingTolerance, result, deadline);
    progress(0.8);
    if (options.heal)
    {
      runOCCTStage("healing",
                   [&]
                   {
                     if (BRepCheck_Analyzer(shape).IsValid())
                     {
                       return;
                     }
                     deadline.check("checking the shape");
                     ShapeFix_Shape fix(shape);
                     fix.Perform(deadline.range());
                     deadline.check("healing");
                     shape = fix.Shape();
                     result.warnings.emplace_back(
                       "the shape failed the B-Rep validity check and was healed");
                   });
    }

    const std::string outputUnit = options.outputUnit.empty() ? fileUnit : options.outputUnit;
    const double outMM = millimetresPerUnit(outputUnit);
    if (outMM == 0)
    {
      return fail("unknown output unit '" + outputUnit + "'");
    }
    if (std::abs(outMM - 1.0) > 1e-12)
    {
      runOCCTStage("converting units", [&] { shape = scaled(shape, 1.0 / outMM); });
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
  catch (const OCCTStageError& e)
  {
    return fail(e.what());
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

// The worker process sends its progress, stages and result as records (IsolatedWorker.h).
void putField(std::string& out, const std::string& field)
{
  out += std::to_string(field.size());
  out += ':';
  out += field;
}

std::string exactText(double value)
{
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%a", value);
  return buffer;
}

std::string encodeResult(const BRepLoadResult& r, const std::string& text)
{
  std::string out;
  putField(out, r.ok ? "1" : "0");
  putField(out, r.error);
  putField(out, std::to_string(r.warnings.size()));
  for (const auto& w : r.warnings)
    putField(out, w);
  const BRepSummary& s = r.summary;
  for (const int n : { s.solids, s.shells, s.closedShells, s.faces, s.edges, s.freeEdges })
    putField(out, std::to_string(n));
  putField(out, exactText(s.volume));
  for (const double b : s.bounds)
    putField(out, exactText(b));
  putField(out, s.unit);
  putField(out, s.fileUnit);
  putField(out, exactText(s.sewingToleranceUsed));
  putField(out, text);
  return out;
}

class FieldReader
{
public:
  explicit FieldReader(const std::string& data)
    : Data(data)
  {
  }
  std::string next()
  {
    const size_t colon = Data.find(':', Pos);
    if (colon == std::string::npos)
      throw std::runtime_error("the worker's result is cut short");
    const size_t size = std::stoul(Data.substr(Pos, colon - Pos));
    if (colon + 1 + size > Data.size())
      throw std::runtime_error("the worker's result is cut short");
    std::string field = Data.substr(colon + 1, size);
    Pos = colon + 1 + size;
    return field;
  }
  int integer() { return std::stoi(next()); }
  double real() { return std::strtod(next().c_str(), nullptr); }

private:
  const std::string& Data;
  size_t Pos = 0;
};

void loadInWorkerProcess(WorkerChannel& channel,
                         const std::string& fileName,
                         const BRepLoadOptions& options)
{
  setOCCTStageListener([&channel](const char* stage) { channel.put('S', stage); });
  BRepLoadOptions here = options;
  here.progress = [&channel](double f) { channel.put('P', exactText(f)); };
  BRepLoadResult result = loadHere(fileName, here);
  std::string text, error;
  if (result.ok && !shapeToText(result.shape, text, error))
  {
    result.ok = false;
    result.error = error;
  }
  channel.put('R', encodeResult(result, text));
}

// Loads in a forked worker. Returns false (and leaves `result` alone) if no worker could be
// started, so that the caller loads in its own process instead.
bool loadInWorker(const std::string& fileName,
                  const BRepLoadOptions& options,
                  BRepLoadResult& result)
{
  std::string stage = "starting", payload;
  bool haveResult = false;
  WorkerLimits limits;
  // The worker stops its interruptible stages itself at the budget; this is for the others.
  if (options.timeBudgetSeconds > 0)
    limits.totalSeconds = options.timeBudgetSeconds + 30;
  const WorkerOutcome outcome =
    runInWorker([&](WorkerChannel& channel) { loadInWorkerProcess(channel, fileName, options); },
                [&](char type, std::string& body)
                {
                  if (type == 'S')
                    stage = body;
                  else if (type == 'P' && options.progress)
                    options.progress(std::strtod(body.c_str(), nullptr));
                  else if (type == 'R')
                  {
                    payload = std::move(body);
                    haveResult = true;
                  }
                },
                limits);
  if (!outcome.started)
    return false;

  result = BRepLoadResult();
  if (outcome.timedOut)
  {
    std::ostringstream out;
    out << "timed out after " << options.timeBudgetSeconds << " s while " << stage
        << " (the worker process was stopped)";
    result.error = out.str();
    return true;
  }
  if (!haveResult)
  {
    if (outcome.signal != 0)
      result.error = "OCCT crashed while " + stage + ": " + signalName(outcome.signal) +
                     " in the reader's worker process";
    else
      result.error = "the reader's worker process stopped while " + stage + " (" +
                     outcome.endDescription() + ")";
    return true;
  }
  try
  {
    FieldReader in(payload);
    result.ok = in.integer() == 1;
    result.error = in.next();
    const int warnings = in.integer();
    for (int i = 0; i < warnings; ++i)
      result.warnings.push_back(in.next());
    BRepSummary& s = result.summary;
    for (int* n : { &s.solids, &s.shells, &s.closedShells, &s.faces, &s.edges, &s.freeEdges })
      *n = in.integer();
    s.volume = in.real();
    for (double& b : s.bounds)
      b = in.real();
    s.unit = in.next();
    s.fileUnit = in.next();
    s.sewingToleranceUsed = in.real();
    result.shapeText = in.next();
    if (result.ok)
    {
      std::string error;
      if (!shapeFromText(result.shapeText, result.shape, error))
      {
        result.ok = false;
        result.error = "the worker's shape could not be read back: " + error;
      }
    }
  }
  catch (const std::exception& e)
  {
    result = BRepLoadResult();
    result.error = e.what();
  }
  return true;
}
}

BRepLoadResult loadBRepFile(const std::string& fileName, const BRepLoadOptions& options)
{
  BRepLoadResult result;
  auto fail = [&](const std::string& why)
  {
    result.ok = false;
    result.error = (fileName.empty() ? std::string("(no file name)") : fileName) + ": " + why;
    result.shape.Nullify();
    result.shapeText.clear();
    return result;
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
  if (!options.isolate || !loadInWorker(fileName, options, result))
  {
    result = loadHere(fileName, options);
    std::string error;
    if (result.ok && !shapeToText(result.shape, result.shapeText, error))
    {
      result.ok = false;
      result.error = error;
    }
  }
  if (!result.ok)
  {
    return fail(result.error.empty() ? "the reader failed without saying why" : result.error);
  }
  return result;
}
}
