#include "SolidBuilder.h"

#include "AssemblyGlue.h"
#include "ShapeSummary.h"
#include "TextUtilities.h"

#include <BRepAdaptor_Curve.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBndLib.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepCheck.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepCheck_ListOfStatus.hxx>
#include <BRepCheck_Result.hxx>
#include <BRepClass3d.hxx>
#include <BRepGProp.hxx>
#include <BRepLib.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <GeomAPI_ProjectPointOnCurve.hxx>
#include <Geom_Curve.hxx>
#include <Precision.hxx>
#include <ShapeFix_Solid.hxx>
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
#include <cmath>
#include <set>
#include <sstream>

namespace afm
{
namespace
{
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

// Why a solid made of one face closed on itself is no solid, or empty: it encloses almost no
// volume for its area. A surface that comes back over itself, once each way (a "torus" of major
// radius 0 written for a sphere, its two sheets 1e-3 of its size apart), closes with no free edge
// but bounds two cancelling volumes. Its mean thickness V/A is then a tiny fraction of its size
// sqrt(A): 6e-5 there, where a sphere has 0.09 and even a torus of radii 100:1 has 8e-3.
std::string whyLoneFaceIsNoSolid(const TopoDS_Solid& solid)
{
  GProp_GProps surfaceProps;
  BRepGProp::SurfaceProperties(solid, surfaceProps);
  const double area = surfaceProps.Mass(), volume = signedVolume(solid);
  if (!(area > 0) || std::abs(volume) >= 1e-3 * area * std::sqrt(area))
    return {};
  const gp_Pnt at = surfaceProps.CentreOfMass();
  std::ostringstream message;
  message.precision(3);
  message << "a face closed on itself around (" << at.X() << ", " << at.Y() << ", " << at.Z()
          << ") mm encloses almost no volume for its area (mean thickness "
          << volume / area / std::sqrt(area)
          << " of its size; a sphere's is 0.094): its surface comes back over itself; it is "
             "output as an open face";
  return message.str();
}

// A solid whose cavity touches its outer shell along an edge (a cover over a pocket, written as
// the pocket's void inside one shell of block and cover) has two sets of edges on top of each
// other there, with no material between the shells, and their surface meshes cross. Cut from the
// outer shell's solid, the cavity becomes the pocket: the solid falls into the parts that touch
// there, sharing those edges. Empty when the solid has one shell or no such edges, or when the
// cut does not give its volume in valid solids.
std::vector<TopoDS_Shape> splitAtTouchingCavities(const TopoDS_Solid& solid,
                                                  const Message_ProgressRange& progress)
{
  TopTools_IndexedMapOfShape shells;
  TopExp::MapShapes(solid, TopAbs_SHELL, shells);
  if (shells.Extent() < 2 || !hasCoincidentEdges(solid))
  {
    return {};
  }
  const TopoDS_Shell outer = BRepClass3d::OuterShell(solid);
  BRep_Builder builder;
  auto solidOf = [&builder](const TopoDS_Shape& shell)
  {
    TopoDS_Solid made;
    builder.MakeSolid(made);
    builder.Add(made, shell);
    return made;
  };
  if (outer.IsNull())
  {
    return {};
  }
  TopoDS_Solid outerSolid = solidOf(outer);
  if (!makeOutward(outerSolid))
  {
    return {};
  }
  double expectedVolume = signedVolume(outerSolid);
  TopTools_ListOfShape arguments, cavities;
  arguments.Append(outerSolid);
  for (int i = 1; i <= shells.Extent(); ++i)
  {
    if (shells(i).IsSame(outer))
    {
      continue;
    }
    TopoDS_Solid cavity = solidOf(shells(i));
    if (!makeOutward(cavity))
    {
      return {};
    }
    expectedVolume -= signedVolume(cavity);
    cavities.Append(cavity);
  }
  BRepAlgoAPI_Cut cut;
  cut.SetArguments(arguments);
  cut.SetTools(cavities);
  cut.Build(progress);
  if (!cut.IsDone() || cut.HasErrors())
  {
    return {};
  }
  std::vector<TopoDS_Shape> parts;
  double volume = 0;
  for (TopExp_Explorer ex(cut.Shape(), TopAbs_SOLID); ex.More(); ex.Next())
  {
    if (!BRepCheck_Analyzer(ex.Current()).IsValid())
    {
      return {};
    }
    volume += signedVolume(ex.Current());
    parts.push_back(ex.Current());
  }
  if (std::abs(volume - expectedVolume) > 1e-4 * std::abs(expectedVolume))
  {
    return {};
  }
  return parts;
}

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
        problems.insert(trimSpaces(name.str()) + " on a " +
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
}

// Keeps the solids of the file; sews the faces outside any solid and makes a solid of every
// shell that closes (loose faces of an assembly, with coincident faces, go through Maker
// Volume instead). Touching solids are glued so they share their common faces. Open shells and
// lone faces are kept too.
TopoDS_Shape buildSolids(const TopoDS_Shape& input,
                         double relativeSewingTolerance,
                         double& sewingToleranceUsed,
                         std::vector<std::string>& warnings,
                         OCCTDeadline& deadline)
{
  std::vector<TopoDS_Shape> solids, openParts;
  // A solid the file places twice at the same spot (under two products) is one solid.
  TopTools_IndexedMapOfShape fileSolids;
  TopExp::MapShapes(input, TopAbs_SOLID, fileSolids);
  runOCCTStage("separating cavities that touch the outer boundary",
               [&]
               {
                 for (int i = 1; i <= fileSolids.Extent(); ++i)
                 {
                   const std::vector<TopoDS_Shape> parts =
                     splitAtTouchingCavities(TopoDS::Solid(fileSolids(i)), deadline.range());
                   deadline.check("separating cavities that touch the outer boundary");
                   if (parts.empty())
                   {
                     solids.push_back(fileSolids(i));
                     continue;
                   }
                   warnings.push_back(
                     "solid " + std::to_string(i - 1) +
                     " of the file: a cavity touches its outer boundary along an edge, with no "
                     "material between them there; cut out of the outer shell, it leaves " +
                     std::to_string(parts.size()) + " solid(s) that touch there");
                   solids.insert(solids.end(), parts.begin(), parts.end());
                 }
               });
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
                   sewingToleranceUsed = maxTolerance * 1e-3;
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
    sewingToleranceUsed = toleranceUsed;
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
                     auto addShellOrSolid = [&](const TopoDS_Shell& shell, bool loneFace)
                     {
                       TopoDS_Solid solid;
                       std::string noSolid;
                       if (countFreeEdges(shell) == 0 &&
                           (hasNonManifoldEdges(shell) || hasCoincidentEdges(shell)))
                       {
                         for (TopExp_Explorer ex(shell, TopAbs_FACE); ex.More(); ex.Next())
                           joinedFaces.push_back(ex.Current());
                       }
                       else if (!solidFromClosedShell(shell, solid))
                         openParts.push_back(shell);
                       else if (loneFace && !(noSolid = whyLoneFaceIsNoSolid(solid)).empty())
                       {
                         warnings.push_back(noSolid);
                         openParts.push_back(shell);
                       }
                       else
                         solids.push_back(solid);
                     };
                     for (TopExp_Explorer ex(sewn, TopAbs_SHELL); ex.More(); ex.Next())
                     {
                       for (const auto& part : edgeConnectedShells(TopoDS::Shell(ex.Current())))
                         addShellOrSolid(part, false);
                     }
                     // A single face closed on itself (a periodic NURBS sphere) is a shell of its
                     // own.
                     for (TopExp_Explorer ex(sewn, TopAbs_FACE, TopAbs_SHELL); ex.More(); ex.Next())
                     {
                       TopoDS_Shell shell;
                       builder.MakeShell(shell);
                       builder.Add(shell, ex.Current());
                       addShellOrSolid(shell, true);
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
          warnings.emplace_back(
            "parts joined along common edges could not be split into solids; their " +
            std::to_string(joinedFaces.size()) + " faces are output as open faces");
        }
        solids.insert(solids.end(), parts.begin(), parts.end());
      }
    }
  }

  runOCCTStage("gluing touching solids",
               [&]
               {
                 // The General Fuse takes an inside-out solid for the space around it (it
                 // "overlaps" its neighbours, and its image is inside out too): turn the solids
                 // outwards first.
                 for (auto& s : solids)
                 {
                   TopoDS_Solid solid = TopoDS::Solid(s);
                   if (makeOutward(solid))
                     s = solid;
                 }
                 // Exactly touching first (1e-6 of the diagonal), then fuzzy up to 1e-4 of it.
                 const double tight = std::max(maxTolerance * 1e-3, Precision::Confusion());
                 solids = glueTouchingSolids(
                   solids, tight, std::max(maxTolerance * 1e-1, tight), warnings, deadline.range());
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

// Orientation by makeOutward (classification, then a whole reversal), validity by
// BRepCheck_Analyzer; see the header.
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
}
