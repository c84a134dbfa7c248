#include "PaperModels.h"

#include "ModelingSupport.h"

#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepFilletAPI_MakeChamfer.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepOffsetAPI_DraftAngle.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRep_Tool.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <gp_Ax2.hxx>
#include <gp_Pln.hxx>
#include <gp_Trsf.hxx>

#include <stdexcept>
#include <string>

#include <cmath>
#include <functional>
#include <vector>

namespace afm::data
{
namespace
{
constexpr double kPi = 3.14159265358979323846;

// A cylinder of the given radius whose axis runs from `from` along `direction` for `length`.
TopoDS_Shape Rod(const gp_Pnt& from, const gp_Dir& direction, double radius, double length)
{
  return BRepPrimAPI_MakeCylinder(gp_Ax2(from, direction), radius, length).Shape();
}

// Removes every tool from the body in one Boolean, so the holes are cut consistently.
TopoDS_Shape CutAll(const TopoDS_Shape& body,
                    const std::vector<TopoDS_Shape>& tools,
                    const char* step)
{
  TopTools_ListOfShape arguments;
  arguments.Append(body);
  TopTools_ListOfShape toolList;
  for (const TopoDS_Shape& tool : tools)
  {
    toolList.Append(tool);
  }
  BRepAlgoAPI_Cut cut;
  cut.SetArguments(arguments);
  cut.SetTools(toolList);
  cut.Build();
  return CheckedBoolean(cut, step);
}

TopoDS_Shape FuseAll(const std::vector<TopoDS_Shape>& parts, const char* step)
{
  TopTools_ListOfShape arguments;
  arguments.Append(parts.front());
  TopTools_ListOfShape tools;
  for (size_t i = 1; i < parts.size(); ++i)
  {
    tools.Append(parts[i]);
  }
  BRepAlgoAPI_Fuse fuse;
  fuse.SetArguments(arguments);
  fuse.SetTools(tools);
  fuse.Build();
  return CheckedBoolean(fuse, step);
}

// The edges of `shape` that satisfy `select`, each once.
std::vector<TopoDS_Edge> SelectEdges(const TopoDS_Shape& shape,
                                     const std::function<bool(const TopoDS_Edge&)>& select)
{
  TopTools_IndexedMapOfShape edges;
  TopExp::MapShapes(shape, TopAbs_EDGE, edges);
  std::vector<TopoDS_Edge> selected;
  for (int i = 1; i <= edges.Extent(); ++i)
  {
    const TopoDS_Edge& edge = TopoDS::Edge(edges(i));
    if (!BRep_Tool::Degenerated(edge) && select(edge))
    {
      selected.push_back(edge);
    }
  }
  return selected;
}

// The end points of an edge, for selecting edges by position.
void EdgeEnds(const TopoDS_Edge& edge, gp_Pnt& first, gp_Pnt& last)
{
  BRepAdaptor_Curve curve(edge);
  first = curve.Value(curve.FirstParameter());
  last = curve.Value(curve.LastParameter());
}

bool IsVerticalLine(const TopoDS_Edge& edge)
{
  BRepAdaptor_Curve curve(edge);
  return curve.GetType() == GeomAbs_Line && std::abs(curve.Line().Direction().Z()) > 1.0 - 1e-9;
}

bool IsCircle(const TopoDS_Edge& edge, double radius, double z)
{
  BRepAdaptor_Curve curve(edge);
  return curve.GetType() == GeomAbs_Circle && std::abs(curve.Circle().Radius() - radius) < 1e-6 &&
         std::abs(curve.Circle().Location().Z() - z) < 1e-6;
}

TopoDS_Shape Fillet(const TopoDS_Shape& shape,
                    const std::vector<TopoDS_Edge>& edges,
                    double radius,
                    size_t expectedEdges,
                    const char* step)
{
  if (edges.size() != expectedEdges)
  {
    throw std::runtime_error(std::string(step) + ": expected " + std::to_string(expectedEdges) +
                             " edges, selected " + std::to_string(edges.size()));
  }
  BRepFilletAPI_MakeFillet fillet(shape);
  for (const TopoDS_Edge& edge : edges)
  {
    fillet.Add(radius, edge);
  }
  return CheckedResult(fillet, step);
}

// A prism of height `height` (from z0 upwards) over the closed polygon through `corners`.
TopoDS_Shape PolygonPrism(const std::vector<gp_Pnt>& corners, double height)
{
  BRepBuilderAPI_MakePolygon polygon;
  for (const gp_Pnt& corner : corners)
  {
    polygon.Add(corner);
  }
  polygon.Close();
  const TopoDS_Face base = BRepBuilderAPI_MakeFace(polygon.Wire(), /*OnlyPlane=*/true).Face();
  return BRepPrimAPI_MakePrism(base, gp_Vec(0.0, 0.0, height)).Shape();
}
} // namespace

TopoDS_Shape MakeCylinderWithHoles()
{
  const double flangeRadius = 30.0, flangeHeight = 8.0;
  const double hubRadius = 15.0, hubHeight = 28.0;
  const double boreRadius = 7.0, counterboreRadius = 10.0, counterboreDepth = 3.0;
  const double boltPitchRadius = 23.0, boltRadius = 3.0, crossRadius = 2.0;

  const TopoDS_Shape body = FuseAll({ Rod(gp::Origin(), gp::DZ(), flangeRadius, flangeHeight),
                                      Rod(gp::Origin(), gp::DZ(), hubRadius, hubHeight) },
                                    "cylinder_with_holes body");

  std::vector<TopoDS_Shape> holes;
  holes.push_back(Rod(gp_Pnt(0, 0, -1), gp::DZ(), boreRadius, hubHeight + 2));
  holes.push_back(Rod(
    gp_Pnt(0, 0, hubHeight - counterboreDepth), gp::DZ(), counterboreRadius, counterboreDepth + 1));
  // Bolt holes and cross holes sit at odd multiples of 22.5 degrees, away from the seam edges
  // OCCT puts at angle 0 of every cylinder, so no hole is split by a seam.
  for (int k = 0; k < 8; ++k)
  {
    const double angle = (22.5 + 45.0 * k) * kPi / 180.0;
    holes.push_back(
      Rod(gp_Pnt(boltPitchRadius * std::cos(angle), boltPitchRadius * std::sin(angle), -1),
          gp::DZ(),
          boltRadius,
          flangeHeight + 2));
  }
  const double crossHeights[2] = { 14.0, 20.0 };
  for (int k = 0; k < 4; ++k)
  {
    const double angle = (22.5 + 45.0 * k) * kPi / 180.0;
    const gp_Dir direction(std::cos(angle), std::sin(angle), 0.0);
    const double reach = hubRadius + 1.0;
    const double z = crossHeights[k % 2];
    holes.push_back(Rod(gp_Pnt(-reach * direction.X(), -reach * direction.Y(), z),
                        direction,
                        crossRadius,
                        2.0 * reach));
  }
  return UnifyFaces(CutAll(body, holes, "cylinder_with_holes holes"), "cylinder_with_holes unify");
}

TopoDS_Shape MakeConnectingRod()
{
  const double thickness = 16.0, halfThickness = thickness / 2.0;
  const double bigRadius = 22.0, bigBore = 13.0;
  const gp_Pnt smallCentre(90.0, 0.0, -halfThickness);
  const double smallRadius = 12.0, smallBore = 6.5;
  const double pocketDepth = 5.0;

  // The big boss's seam (at +x) and the small boss's seam (turned to -x) both fall inside the
  // shank, so the fuse removes them and each outer boss surface stays one face.
  const TopoDS_Shape bigBoss = Rod(gp_Pnt(0, 0, -halfThickness), gp::DZ(), bigRadius, thickness);
  const TopoDS_Shape smallBoss =
    BRepPrimAPI_MakeCylinder(gp_Ax2(smallCentre, gp::DZ(), -gp::DX()), smallRadius, thickness)
      .Shape();
  const TopoDS_Shape shank = PolygonPrism({ gp_Pnt(0, -11, -halfThickness),
                                            gp_Pnt(90, -7, -halfThickness),
                                            gp_Pnt(90, 7, -halfThickness),
                                            gp_Pnt(0, 11, -halfThickness) },
                                          thickness);
  TopoDS_Shape rod = UnifyFaces(FuseAll({ bigBoss, shank, smallBoss }, "connecting_rod fuse"),
                                "connecting_rod unify");

  // Before the bores are cut, the only vertical straight edges are the four shank/boss junctions.
  rod = Fillet(rod, SelectEdges(rod, IsVerticalLine), 6.0, 4, "connecting_rod junction fillets");

  // I-section: a pocket with rounded corners on each side of the shank, following its taper.
  TopoDS_Shape pocket = PolygonPrism(
    { gp_Pnt(30, -6.5, 0), gp_Pnt(68, -4.5, 0), gp_Pnt(68, 4.5, 0), gp_Pnt(30, 6.5, 0) },
    pocketDepth + 1.0);
  pocket = Fillet(pocket, SelectEdges(pocket, IsVerticalLine), 2.0, 4, "connecting_rod pocket");
  gp_Trsf toTop, toBottom;
  toTop.SetTranslation(gp_Vec(0, 0, halfThickness - pocketDepth));
  toBottom.SetTranslation(gp_Vec(0, 0, -halfThickness - 1.0));
  std::vector<TopoDS_Shape> cuts = { pocket.Moved(TopLoc_Location(toTop)),
                                     pocket.Moved(TopLoc_Location(toBottom)) };

  cuts.push_back(Rod(gp_Pnt(0, 0, -halfThickness - 1), gp::DZ(), bigBore, thickness + 2));
  cuts.push_back(
    Rod(gp_Pnt(smallCentre.X(), 0, -halfThickness - 1), gp::DZ(), smallBore, thickness + 2));
  // Oil holes through the outer wall of each boss into its bore, on the rod's axis.
  cuts.push_back(Rod(
    gp_Pnt(smallCentre.X() + smallBore - 1.0, 0, 0), gp::DX(), 1.5, smallRadius - smallBore + 2.0));
  cuts.push_back(Rod(gp_Pnt(-bigBore + 1.0, 0, 0), -gp::DX(), 2.0, bigRadius - bigBore + 2.0));
  // Two lightening holes through the web, between the pockets.
  for (const double x : { 42.0, 56.0 })
  {
    cuts.push_back(Rod(gp_Pnt(x, 0, -halfThickness - 1), gp::DZ(), 2.5, thickness + 2));
  }
  rod = CutAll(rod, cuts, "connecting_rod cuts");

  // Chamfer both ends of both bores.
  std::vector<TopoDS_Edge> boreEdges = SelectEdges(
    rod,
    [&](const TopoDS_Edge& edge)
    {
      return IsCircle(edge, bigBore, halfThickness) || IsCircle(edge, bigBore, -halfThickness) ||
             IsCircle(edge, smallBore, halfThickness) || IsCircle(edge, smallBore, -halfThickness);
    });
  TopTools_IndexedDataMapOfShapeListOfShape edgeFaces;
  TopExp::MapShapesAndAncestors(rod, TopAbs_EDGE, TopAbs_FACE, edgeFaces);
  BRepFilletAPI_MakeChamfer chamfer(rod);
  for (const TopoDS_Edge& edge : boreEdges)
  {
    chamfer.Add(0.8, 0.8, edge, TopoDS::Face(edgeFaces.FindFromKey(edge).First()));
  }
  rod = CheckedResult(chamfer, "connecting_rod bore chamfers");
  return rod;
}

TopoDS_Shape MakeObjectWithHoles()
{
  const TopoDS_Shape block = BRepPrimAPI_MakeBox(60.0, 40.0, 20.0).Shape();
  // Each tool overshoots the block by 1 mm on both sides; no two holes meet.
  const std::vector<TopoDS_Shape> holes = {
    Rod(gp_Pnt(15, 20, -1), gp::DZ(), 6.0, 22.0), // largest vertical hole
    Rod(gp_Pnt(35, 12, -1), gp::DZ(), 4.0, 22.0), Rod(gp_Pnt(50, 24, -1), gp::DZ(), 3.0, 22.0),
    Rod(gp_Pnt(25, -1, 6), gp::DY(), 3.0, 42.0),  // across the block, below the x hole
    Rod(gp_Pnt(-1, 34, 14), gp::DX(), 2.5, 62.0), // along the block, above the y hole
  };
  return CutAll(block, holes, "object_with_holes holes");
}

TopoDS_Shape MakeForgingDie()
{
  const double depth = 6.0, draftDegrees = 7.0;
  const TopoDS_Shape block = BRepPrimAPI_MakeBox(gp_Pnt(-50, -35, -30), 100.0, 70.0, 30.0).Shape();

  // The cavity tool: a rounded-rectangle prism reaching 2 mm above the die face, its walls drafted
  // outwards from the cavity floor and its floor edges rounded (concave fillets in the cavity).
  TopoDS_Shape tool =
    BRepPrimAPI_MakeBox(gp_Pnt(-30, -18, -depth), 60.0, 36.0, depth + 2.0).Shape();
  tool = Fillet(tool, SelectEdges(tool, IsVerticalLine), 8.0, 4, "forging_die cavity corners");
  BRepOffsetAPI_DraftAngle draft(tool);
  const gp_Pln neutralPlane(gp_Pnt(0, 0, -depth), gp::DZ());
  for (TopExp_Explorer it(tool, TopAbs_FACE); it.More(); it.Next())
  {
    const TopoDS_Face& face = TopoDS::Face(it.Current());
    BRepAdaptor_Surface surface(face);
    const bool horizontal = surface.GetType() == GeomAbs_Plane &&
                            std::abs(surface.Plane().Axis().Direction().Z()) > 1.0 - 1e-9;
    if (!horizontal)
    {
      // With the pull direction +z, a negative angle leans the walls outwards going up.
      draft.Add(face, gp::DZ(), -draftDegrees * kPi / 180.0, neutralPlane);
      if (!draft.AddDone())
      {
        throw std::runtime_error("forging_die: draft rejected a cavity wall");
      }
    }
  }
  tool = CheckedResult(draft, "forging_die draft");
  tool =
    Fillet(tool,
           SelectEdges(tool,
                       [&](const TopoDS_Edge& edge)
                       {
                         gp_Pnt a, b;
                         EdgeEnds(edge, a, b);
                         return std::abs(a.Z() + depth) < 1e-6 && std::abs(b.Z() + depth) < 1e-6;
                       }),
           2.0,
           8,
           "forging_die floor fillets");

  TopoDS_Shape die = CutAll(block,
                            { tool,
                              Rod(gp_Pnt(-42, -27, -31), gp::DZ(), 4.0, 32.0),
                              Rod(gp_Pnt(42, 27, -31), gp::DZ(), 4.0, 32.0) },
                            "forging_die cavity");
  // Round the cavity rim: the edges in the die face that are not on the block's outline.
  die = Fillet(die,
               SelectEdges(die,
                           [](const TopoDS_Edge& edge)
                           {
                             gp_Pnt a, b;
                             EdgeEnds(edge, a, b);
                             const bool inFace = std::abs(a.Z()) < 1e-6 && std::abs(b.Z()) < 1e-6;
                             const bool inside = std::abs(a.X()) < 45 && std::abs(a.Y()) < 30;
                             return inFace && inside && !IsCircle(edge, 4.0, 0.0);
                           }),
               1.5,
               8,
               "forging_die rim fillets");
  return die;
}
} // namespace afm::data
