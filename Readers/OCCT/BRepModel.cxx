#include "BRepModel.h"

#include "AssemblyGlue.h"
#include "IsolatedWorker.h"
#include "OCCTGuard.h"
#include "OCCTMessages.h"

#include <BRepAdaptor_Curve.hxx>
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepCheck.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepCheck_ListOfStatus.hxx>
#include <BRepCheck_Result.hxx>
#include <BRepGProp.hxx>
#include <BRepLib.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <GProp_GProps.hxx>
#include <GeomAPI_ProjectPointOnCurve.hxx>
#include <Geom_Curve.hxx>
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
#include <TopoDS_Edge.hxx>
#include <TopoDS_Iterator.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>
#include <TopoDS_Vertex.hxx>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <set>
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

// Whether an edge of the shell bounds more than two of its faces: sewing joins the faces of
// parts that touch along a common edge (two blocks side by side on a plate) into one such shell,
// and a solid made of it is not valid (and often inside out in part).
bool hasNonManifoldEdges(const TopoDS_Shape& shell)
{
  TopTools_IndexedDataMapOfShapeListOfShape edgeFaces;
  TopExp::MapShapesAndUniqueAncestors(shell, TopAbs_EDGE, TopAbs_FACE, edgeFaces);
  for (int i = 1; i <= edgeFaces.Extent(); ++i)
  {
    if (edgeFaces(i).Extent() > 2)
    {
      return true;
    }
  }
  return false;
}

// Whether an edge of the shell runs along another of its edges (three points of the one within
// tolerance of the other): sewing leaves that where parts touch along a line (two blocks side by
// side, a pin's end in a hole's rim), pairing a face of one part with a face of the other at
// each such edge. A valid solid has no two edges on top of each other.
bool hasCoincidentEdges(const TopoDS_Shape& shell)
{
  struct EdgeSample
  {
    TopoDS_Edge edge;
    Bnd_Box box;
    std::array<gp_Pnt, 3> points;
    double tolerance;
  };
  std::vector<EdgeSample> samples;
  TopTools_IndexedMapOfShape edges;
  TopExp::MapShapes(shell, TopAbs_EDGE, edges);
  for (int i = 1; i <= edges.Extent(); ++i)
  {
    const TopoDS_Edge& edge = TopoDS::Edge(edges(i));
    if (BRep_Tool::Degenerated(edge) || !BRep_Tool::IsGeometric(edge))
    {
      continue;
    }
    EdgeSample sample{ edge, Bnd_Box(), {}, BRep_Tool::Tolerance(edge) };
    BRepAdaptor_Curve curve(edge);
    const double t0 = curve.FirstParameter(), t1 = curve.LastParameter();
    for (int k = 0; k < 3; ++k)
    {
      sample.points[static_cast<size_t>(k)] = curve.Value(t0 + (t1 - t0) * (k + 1) / 4.0);
    }
    BRepBndLib::Add(edge, sample.box, Standard_False);
    if (sample.box.IsVoid())
    {
      continue;
    }
    sample.box.Enlarge(sample.tolerance);
    samples.push_back(sample);
  }
  // Sorted by the boxes' lower x, so the candidates of an edge end at its box's upper x.
  auto xRange = [](const Bnd_Box& box)
  {
    double x0, y0, z0, x1, y1, z1;
    box.Get(x0, y0, z0, x1, y1, z1);
    return std::array<double, 2>{ { x0, x1 } };
  };
  std::sort(samples.begin(),
            samples.end(),
            [&](const EdgeSample& a, const EdgeSample& b)
            { return xRange(a.box)[0] < xRange(b.box)[0]; });
  for (size_t i = 0; i < samples.size(); ++i)
  {
    const double upperX = xRange(samples[i].box)[1];
    for (size_t j = 0; j < samples.size() && xRange(samples[j].box)[0] <= upperX; ++j)
    {
      if (i == j || samples[i].box.IsOut(samples[j].box))
      {
        continue;
      }
      double first = 0, last = 0;
      const Handle(Geom_Curve) curve = BRep_Tool::Curve(samples[j].edge, first, last);
      if (curve.IsNull())
      {
        continue;
      }
      const double tolerance = 2 * std::max(samples[i].tolerance, samples[j].tolerance);
      bool along = true;
      for (const gp_Pnt& p : samples[i].points)
      {
        if (samples[j].box.IsOut(p))
        {
          along = false;
          break;
        }
        GeomAPI_ProjectPointOnCurve projection(p, curve, first, last);
        if (projection.NbPoints() == 0 || projection.LowerDistance() > tolerance)
        {
          along = false;
          break;
        }
      }
      if (along)
      {
        return true;
      }
    }
  }
  return false;
}

// The faces of a sewn shell split into the groups that hang together through shared edges.
// Sewing puts parts that only touch at a vertex or along a line (two blocks side by side on a
// plate, a pin in a hole) into one shell, connected through vertices; orienting such a shell as
// one body turns some of its parts inside out, and the solid made of it is invalid.
std::vector<TopoDS_Shell> edgeConnectedShells(const TopoDS_Shell& shell)
{
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(shell, TopAbs_FACE, faces);
  std::vector<int> parent(static_cast<size_t>(faces.Extent()));
  for (size_t i = 0; i < parent.size(); ++i)
  {
    parent[i] = static_cast<int>(i);
  }
  std::function<int(int)> root = [&](int i)
  {
    while (parent[static_cast<size_t>(i)] != i)
    {
      i = parent[static_cast<size_t>(i)] =
        parent[static_cast<size_t>(parent[static_cast<size_t>(i)])];
    }
    return i;
  };
  TopTools_IndexedDataMapOfShapeListOfShape edgeFaces;
  TopExp::MapShapesAndUniqueAncestors(shell, TopAbs_EDGE, TopAbs_FACE, edgeFaces);
  for (int e = 1; e <= edgeFaces.Extent(); ++e)
  {
    const TopTools_ListOfShape& around = edgeFaces(e);
    const int first = root(faces.FindIndex(around.First()) - 1);
    for (TopTools_ListIteratorOfListOfShape it(around); it.More(); it.Next())
    {
      parent[static_cast<size_t>(root(faces.FindIndex(it.Value()) - 1))] = first;
    }
  }
  std::vector<TopoDS_Shell> shells;
  std::vector<int> shellOf(parent.size(), -1);
  BRep_Builder builder;
  // Faces in the shell's own order and orientation.
  for (TopExp_Explorer ex(shell, TopAbs_FACE); ex.More(); ex.Next())
  {
    const size_t r = static_cast<size_t>(root(faces.FindIndex(ex.Current()) - 1));
    if (shellOf[r] < 0)
    {
      shellOf[r] = static_cast<int>(shells.size());
      shells.emplace_back();
      builder.MakeShell(shells.back());
    }
    builder.Add(shells[static_cast<size_t>(shellOf[r])], ex.Current());
  }
  for (auto& s : shells)
  {
    s.Closed(countFreeEdges(s) == 0);
  }
  return shells;
}

double signedVolume(const TopoDS_Shape& solid)
{
  GProp_GProps props;
  BRepGProp::VolumeProperties(solid, props);
  return props.Mass();
}

// Turns an inside-out solid outwards: BRepLib::OrientClosedSolid orients each shell by
// classification, and a whole reversal follows if that is not enough. False if neither gives
// the solid a positive volume.
bool makeOutward(TopoDS_Solid& solid)
{
  if (signedVolume(solid) > 0)
  {
    return true;
  }
  TopoDS_Solid oriented = solid;
  BRepLib::OrientClosedSolid(oriented);
  if (signedVolume(oriented) <= 0)
  {
    oriented = TopoDS::Solid(solid.Reversed());
  }
  if (signedVolume(oriented) <= 0)
  {
    return false;
  }
  solid = oriented;
  return true;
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
  double volume = signedVolume(solid);
  // SolidFromShell can orient the shell inwards (seen on OCCT's BIGES.igs): then build the solid
  // from the shell as sewn, or reversed, whichever encloses a positive volume.
  for (const TopoDS_Shape& candidate : { TopoDS_Shape(shell), shell.Reversed() })
  {
    if (volume > 0)
    {
      break;
    }
    BRep_Builder builder;
    builder.MakeSolid(solid);
    builder.Add(solid, candidate);
    volume = signedVolume(solid);
  }
  return volume > 0;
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
  // A solid the file places twice at the same spot (under two products) is one solid.
  TopTools_IndexedMapOfShape fileSolids;
  TopExp::MapShapes(input, TopAbs_SOLID, fileSolids);
  for (int i = 1; i <= fileSolids.Extent(); ++i)
  {
    solids.push_back(fileSolids(i));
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
      // A sewn shell is split into the parts that hang together through edges; a part in
      // which an edge bounds more than two faces, or two edges coincide (touching parts that
      // sewing joined along their common edges), goes through Maker Volume, which makes one
      // solid per part, sharing the common faces.
      std::vector<TopoDS_Shape> joinedFaces;
      runOCCTStage("making solids from closed shells",
                   [&]
                   {
                     BRep_Builder builder;
                     auto addShellOrSolid = [&](const TopoDS_Shell& shell)
                     {
                       TopoDS_Solid solid;
                       if (countFreeEdges(shell) == 0 &&
                           (hasNonManifoldEdges(shell) || hasCoincidentEdges(shell)))
                       {
                         for (TopExp_Explorer ex(shell, TopAbs_FACE); ex.More(); ex.Next())
                           joinedFaces.push_back(ex.Current());
                       }
                       else if (solidFromClosedShell(shell, solid))
                         solids.push_back(solid);
                       else
                         openParts.push_back(shell);
                     };
                     for (TopExp_Explorer ex(sewn, TopAbs_SHELL); ex.More(); ex.Next())
                     {
                       for (const auto& part : edgeConnectedShells(TopoDS::Shell(ex.Current())))
                         addShellOrSolid(part);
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
      if (!joinedFaces.empty())
      {
        std::vector<TopoDS_Shape> parts;
        runOCCTStage("building solids from the faces of an assembly",
                     [&]
                     {
                       parts =
                         solidsFromFaces(joinedFaces,
                                         std::max(maxTolerance * 1e-3, Precision::Confusion()),
                                         deadline.range());
                       deadline.check("building solids from the faces of an assembly");
                     });
        if (parts.empty())
        {
          openParts.insert(openParts.end(), joinedFaces.begin(), joinedFaces.end());
          result.warnings.emplace_back(
            "parts joined along common edges could not be split into solids; their " +
            std::to_string(joinedFaces.size()) + " faces are output as open faces");
        }
        solids.insert(solids.end(), parts.begin(), parts.end());
      }
    }
  }

  runOCCTStage(
    "gluing touching solids",
    [&]
    {
      // The General Fuse takes an inside-out solid for the space around it (it "overlaps" its
      // neighbours, and its image is inside out too): turn the solids outwards first.
      for (auto& s : solids)
      {
        TopoDS_Solid solid = TopoDS::Solid(s);
        if (makeOutward(solid))
          s = solid;
      }
      // Exactly touching first (1e-6 of the diagonal), then fuzzy up to 1e-4 of it.
      const double tight = std::max(maxTolerance * 1e-3, Precision::Confusion());
      solids = glueTouchingSolids(
        solids, tight, std::max(maxTolerance * 1e-1, tight), result.warnings, deadline.range());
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
                   // Each solid counts with its size: an inside-out one (which the reader
                   // turns outwards or names in a warning) must not cancel another.
                   s.volume += std::abs(props.Mass());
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
void flattenInto(const TopoDS_Shape& shape, std::vector<TopoDS_Shape>& leaves)
{
  if (shape.ShapeType() != TopAbs_COMPOUND)
  {
    leaves.push_back(shape);
    return;
  }
  for (TopoDS_Iterator it(shape); it.More(); it.Next())
  {
    flattenInto(it.Value(), leaves);
  }
}

// What BRepCheck_Analyzer finds wrong in a shape: "BRepCheck_NotClosed on a shell, ...".
std::string validityProblems(const TopoDS_Shape& shape, const BRepCheck_Analyzer& analyzer)
{
  std::set<std::string> problems;
  TopTools_IndexedMapOfShape subShapes;
  TopExp::MapShapes(shape, subShapes);
  static const char* typeNames[] = { "compound", "compsolid", "solid", "shell",
                                     "face",     "wire",      "edge",  "vertex" };
  for (int i = 1; i <= subShapes.Extent() && problems.size() < 4; ++i)
  {
    const Handle(BRepCheck_Result)& check = analyzer.Result(subShapes(i));
    if (check.IsNull())
    {
      continue;
    }
    for (BRepCheck_ListIteratorOfListOfStatus it(check->Status()); it.More(); it.Next())
    {
      if (it.Value() != BRepCheck_NoError)
      {
        std::ostringstream name;
        BRepCheck::Print(it.Value(), name);
        problems.insert(trim(name.str()) + " on a " +
                        typeNames[static_cast<int>(subShapes(i).ShapeType())]);
      }
    }
  }
  std::string text;
  for (const auto& p : problems)
  {
    text += (text.empty() ? "" : ", ") + p;
  }
  return text.empty() ? "BRepCheck_Analyzer rejects it" : text;
}

// The last word on every output solid: one whose boundary encloses a negative volume is turned
// outwards (BRepLib::OrientClosedSolid orients each shell by classification; a whole reversal
// if that is not enough), and every solid is checked with BRepCheck_Analyzer. A solid that
// stays inside out or invalid is named in a warning by its index in the output (its SolidId).
TopoDS_Shape orientAndCheckSolids(const TopoDS_Shape& shape, std::vector<std::string>& warnings)
{
  std::vector<TopoDS_Shape> leaves;
  flattenInto(shape, leaves);
  TopTools_IndexedMapOfShape seen;
  BRep_Builder builder;
  TopoDS_Compound compound;
  builder.MakeCompound(compound);
  for (auto& leaf : leaves)
  {
    if (leaf.ShapeType() == TopAbs_SOLID)
    {
      if (seen.Contains(leaf))
      {
        continue; // the same solid twice
      }
      TopoDS_Solid solid = TopoDS::Solid(leaf);
      const int index = seen.Extent();
      if (!makeOutward(solid))
      {
        warnings.push_back("solid " + std::to_string(index) +
                           " encloses no positive volume whichever way it is oriented");
      }
      const BRepCheck_Analyzer analyzer(solid);
      if (!analyzer.IsValid())
      {
        warnings.push_back("solid " + std::to_string(index) +
                           " fails the B-Rep validity check even after healing (" +
                           validityProblems(solid, analyzer) + ")");
      }
      seen.Add(solid);
      leaf = solid;
    }
    builder.Add(compound, leaf);
  }
  return compound;
}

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
    // Sewing, Maker Volume, gluing and healing can each leave a solid inside out.
    runOCCTStage("checking the solids",
                 [&] { shape = orientAndCheckSolids(shape, result.warnings); });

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
