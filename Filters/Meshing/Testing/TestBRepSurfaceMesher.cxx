// The B-Rep surface mesher (Filters/Meshing/BRepSurfaceMesher) on shapes made with OCCT here:
// faces a file can hold that the mesher must handle without failing the model, and the same
// mesh for any number of threads.
#include "BRepSurfaceMesher.h"
#include "OCCT/CreaseSplit.h"

#include "OCCT/BRepModel.h"
#include "ParallelFor.h"

#include <BRepAlgoAPI_Common.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepBuilderAPI_MakeWire.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepLib.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <BRep_Builder.hxx>
#include <Geom2d_Line.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Geom_Line.hxx>
#include <Geom_Plane.hxx>
#include <Geom_SurfaceOfLinearExtrusion.hxx>
#include <Geom_ToroidalSurface.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Ax2.hxx>
#include <gp_Ax3.hxx>
#include <gp_Circ.hxx>
#include <gp_Pln.hxx>

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <vector>

namespace
{
// A torus face whose only wire is a quarter of a circle, open (as a corrupted STEP file holds
// it: its closed edge kept a pcurve over a quarter turn only): it encloses nothing.
TopoDS_Face torusFaceWithAnOpenWire(const gp_Ax3& placement = gp_Ax3())
{
  Handle(Geom_ToroidalSurface) torus = new Geom_ToroidalSurface(placement, 40, 8);
  Handle(Geom2d_Line) line = new Geom2d_Line(gp_Pnt2d(0, 0), gp_Dir2d(1, 0));
  TopoDS_Edge edge = BRepBuilderAPI_MakeEdge(line, torus, 0, M_PI / 2);
  BRepLib::BuildCurves3d(edge);
  BRep_Builder builder;
  TopoDS_Wire wire;
  builder.MakeWire(wire);
  builder.Add(wire, edge);
  TopoDS_Face face;
  builder.MakeFace(face, torus, 1e-7);
  builder.Add(face, wire);
  return face;
}

// A box and a face of no solid that encloses nothing: the face is not meshed, with a warning on
// face 6 that contains `why`; it does not fail the model (the box is meshed and closed).
void expectFreeFaceSkipped(const TopoDS_Face& free, const std::string& why)
{
  BRep_Builder builder;
  TopoDS_Compound model;
  builder.MakeCompound(model);
  builder.Add(model, BRepPrimAPI_MakeBox(gp_Pnt(100, 0, 0), 20, 20, 20).Solid());
  builder.Add(model, free);
  afm::BRepSurfaceMeshOptions options;
  options.elementSize = 5;
  const afm::BRepSurfaceMeshResult result = afm::meshBRepSurface(model, options);
  EXPECT_TRUE(result.errors.empty()) << result.errors.front();
  EXPECT_TRUE(result.failedFaces.empty());
  bool warned = false;
  for (const std::string& w : result.warnings)
    warned = warned || (w.find("face 6") != std::string::npos && w.find(why) != std::string::npos);
  EXPECT_TRUE(warned) << (result.warnings.empty() ? "" : result.warnings.front());
  int boxTriangles = 0, freeTriangles = 0;
  for (const afm::SurfaceMeshTriangle& t : result.triangles)
    (t.solidId == 0 ? boxTriangles : freeTriangles) += 1;
  EXPECT_GT(boxTriangles, 0);
  EXPECT_EQ(freeTriangles, 0);
}

// A face of no solid whose wire is open encloses nothing.
TEST(BRepSurfaceMesher, FreeFaceWithAnOpenWireIsSkipped)
{
  expectFreeFaceSkipped(torusFaceWithAnOpenWire(), "boundary wire is open");
}

// A plane face bounded by two edges of one line, A over x in [0, 0.14] and B over [-0.03, 0],
// joined at x = 0 and, through a vertex of tolerance 0.2, from A's end at 0.14 to B's start at
// -0.03 (as occt__bug25415_part_of_hdrv8w64p254_4x2_1016x502h838p.stp holds its faces 2 and
// 17: the file's vertices sit away from its curves, their tolerances raised to match).
TopoDS_Face planeFaceJoinedAcrossAWideGap()
{
  const Handle(Geom_Plane) plane = new Geom_Plane(gp_Pnt(50, 0, 0), gp_Dir(0, 0, 1));
  const Handle(Geom_Line) line = new Geom_Line(gp_Pnt(50, 0, 0), gp_Dir(1, 0, 0));
  const Handle(Geom2d_Line) trace = new Geom2d_Line(gp_Pnt2d(0, 0), gp_Dir2d(1, 0));
  BRep_Builder builder;
  TopoDS_Face face;
  builder.MakeFace(face, plane, 1e-7);
  TopoDS_Vertex joint, far;
  builder.MakeVertex(joint, gp_Pnt(50, 0, 0), 1e-7);
  builder.MakeVertex(far, gp_Pnt(50.055, 0, 0), 0.2);
  auto edge = [&](double from, double to, const TopoDS_Vertex& start, const TopoDS_Vertex& end)
  {
    TopoDS_Edge e;
    builder.MakeEdge(e, line, 1e-7);
    builder.Add(e, start.Oriented(TopAbs_FORWARD));
    builder.Add(e, end.Oriented(TopAbs_REVERSED));
    builder.Range(e, from, to);
    builder.UpdateEdge(e, trace, face, 1e-7);
    builder.UpdateVertex(start, from, e, BRep_Tool::Tolerance(start));
    builder.UpdateVertex(end, to, e, BRep_Tool::Tolerance(end));
    return e;
  };
  TopoDS_Wire wire;
  builder.MakeWire(wire);
  builder.Add(wire, edge(0, 0.14, joint, far));
  builder.Add(wire, edge(-0.03, 0, far, joint));
  builder.Add(face, wire);
  return face;
}

// A face of no solid that cannot be meshed because its wire holds together only through such a
// vertex is not meshed either; the warning names the gap.
TEST(BRepSurfaceMesher, FreeFaceJoinedAcrossAWideGapIsSkipped)
{
  expectFreeFaceSkipped(planeFaceJoinedAcrossAWideGap(), "across a gap of 0.17");
}

// A 10 x 10 square face whose bottom edge, a degree-1 B-spline, runs from its start (0, 0) up
// the left edge to (0, 1), back to (0, 0) and on to (10, 0): a spike of no area along its
// neighbour, as an edge of occt__OCC131-3.igs's face 0 has (its curve overshoots its start).
TopoDS_Face squareWithASpikedEdge()
{
  TColgp_Array1OfPnt poles(1, 4);
  poles(1) = gp_Pnt(0, 0, 0);
  poles(2) = gp_Pnt(0, 1, 0);
  poles(3) = gp_Pnt(0, 0, 0);
  poles(4) = gp_Pnt(10, 0, 0);
  TColStd_Array1OfReal knots(1, 4);
  TColStd_Array1OfInteger multiplicities(1, 4);
  for (int k = 1; k <= 4; ++k)
  {
    knots(k) = k - 1;
    multiplicities(k) = k == 1 || k == 4 ? 2 : 1;
  }
  const Handle(Geom_BSplineCurve) spiked = new Geom_BSplineCurve(poles, knots, multiplicities, 1);
  BRepBuilderAPI_MakeWire wire;
  wire.Add(BRepBuilderAPI_MakeEdge(spiked).Edge());
  wire.Add(BRepBuilderAPI_MakeEdge(gp_Pnt(10, 0, 0), gp_Pnt(10, 10, 0)).Edge());
  wire.Add(BRepBuilderAPI_MakeEdge(gp_Pnt(10, 10, 0), gp_Pnt(0, 10, 0)).Edge());
  wire.Add(BRepBuilderAPI_MakeEdge(gp_Pnt(0, 10, 0), gp_Pnt(0, 0, 0)).Edge());
  return BRepBuilderAPI_MakeFace(wire.Wire(), true).Face();
}

// The spike is left out of the edge's discretization, so the face meshes, and its triangles
// cover the square once.
TEST(BRepSurfaceMesher, EdgeOvershootingItsStartIsMeshedWithoutTheSpike)
{
  afm::BRepSurfaceMeshOptions options;
  options.elementSize = 1;
  options.order = 1;
  const afm::BRepSurfaceMeshResult result = afm::meshBRepSurface(squareWithASpikedEdge(), options);
  ASSERT_TRUE(result.errors.empty()) << result.errors.front();
  EXPECT_TRUE(result.failedFaces.empty());
  double area = 0;
  for (const afm::SurfaceMeshTriangle& t : result.triangles)
  {
    const Eigen::Vector3d& a = result.points[t.nodes[0]];
    const Eigen::Vector3d& b = result.points[t.nodes[1]];
    const Eigen::Vector3d& c = result.points[t.nodes[2]];
    const double twice = (b - a).cross(c - a).norm();
    EXPECT_GT(twice, 1e-3);
    area += 0.5 * twice;
  }
  EXPECT_NEAR(area, 100.0, 1e-9);
}

// A model of many faces of many kinds, as the corpus files are: a filleted plate with holes
// through it and a spherical pocket (planes, cylinders, a sphere, the fillets and their corner
// blends), a torus and a cylinder as further solids, and two free faces that enclose nothing
// (one warning each, in face order).
TopoDS_Shape multiFaceModel()
{
  TopoDS_Shape plate = BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 120, 60, 20).Shape();
  BRepFilletAPI_MakeFillet fillet(plate);
  TopTools_IndexedMapOfShape edges;
  TopExp::MapShapes(plate, TopAbs_EDGE, edges);
  for (int e = 1; e <= edges.Extent(); ++e)
    fillet.Add(4, TopoDS::Edge(edges(e)));
  plate = fillet.Shape();
  for (int k = 0; k < 5; ++k)
  {
    const gp_Ax2 axis(gp_Pnt(15 + 22.5 * k, 15 + 10 * (k % 3), -5), gp_Dir(0, 0, 1));
    plate = BRepAlgoAPI_Cut(plate, BRepPrimAPI_MakeCylinder(axis, 3 + k, 30).Shape()).Shape();
  }
  plate = BRepAlgoAPI_Cut(plate, BRepPrimAPI_MakeSphere(gp_Pnt(60, 45, 25), 12).Shape()).Shape();
  BRep_Builder builder;
  TopoDS_Compound model;
  builder.MakeCompound(model);
  for (TopExp_Explorer ex(plate, TopAbs_SOLID); ex.More(); ex.Next())
    builder.Add(model, ex.Current());
  builder.Add(model,
              BRepPrimAPI_MakeTorus(gp_Ax2(gp_Pnt(60, 0, 60), gp_Dir(0, 1, 0)), 25, 6).Solid());
  builder.Add(
    model, BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(-40, 30, 0), gp_Dir(0, 0, 1)), 10, 30).Solid());
  builder.Add(model, torusFaceWithAnOpenWire());
  builder.Add(model, torusFaceWithAnOpenWire(gp_Ax3(gp_Pnt(0, 0, 100), gp_Dir(0, 0, 1))));
  return model;
}

void expectSameMesh(const afm::BRepSurfaceMeshResult& a,
                    const afm::BRepSurfaceMeshResult& b,
                    const std::string& what)
{
  EXPECT_EQ(a.aborted, b.aborted) << what;
  ASSERT_EQ(a.points.size(), b.points.size()) << what;
  size_t differentPoints = 0;
  for (size_t i = 0; i < a.points.size(); ++i)
    differentPoints += a.points[i] == b.points[i] ? 0 : 1; // exact: the same computation
  EXPECT_EQ(differentPoints, 0u) << what;
  ASSERT_EQ(a.triangles.size(), b.triangles.size()) << what;
  size_t differentTriangles = 0;
  for (size_t t = 0; t < a.triangles.size(); ++t)
    differentTriangles += a.triangles[t].nodes == b.triangles[t].nodes &&
                              a.triangles[t].faceId == b.triangles[t].faceId &&
                              a.triangles[t].solidId == b.triangles[t].solidId
                            ? 0
                            : 1;
  EXPECT_EQ(differentTriangles, 0u) << what;
  EXPECT_EQ(a.failedFaces, b.failedFaces) << what;
  EXPECT_EQ(a.errors, b.errors) << what;
  EXPECT_EQ(a.warnings, b.warnings) << what;
  EXPECT_EQ(a.elementSize, b.elementSize) << what;
}

// Meshes `model` on 1, 2 and 3 threads (through a backend that counts what parallelFor is asked
// for, so that the faces are known to have gone to threads) and expects the same result;
// returns the one-thread result.
afm::BRepSurfaceMeshResult expectSameOnThreads(const TopoDS_Shape& model,
                                               afm::BRepSurfaceMeshOptions options,
                                               const std::string& name)
{
  std::atomic<int> widest{ 0 };
  afm::setParallelBackend(
    [&widest](std::size_t n, int threads, const afm::RangeBody& body)
    {
      widest = std::max(widest.load(), threads);
      std::vector<std::thread> pool;
      for (int k = 1; k < threads; ++k)
        pool.emplace_back(body, n * k / threads, n * (k + 1) / threads);
      body(0, n / threads);
      for (std::thread& t : pool)
        t.join();
    });
  options.threads = 1;
  const afm::BRepSurfaceMeshResult one = afm::meshBRepSurface(model, options);
  EXPECT_EQ(widest.load(), 0) << name << ": one thread started others";
  for (const int threads : { 2, 3 })
  {
    widest = 0;
    options.threads = threads;
    const afm::BRepSurfaceMeshResult many = afm::meshBRepSurface(model, options);
    EXPECT_EQ(widest.load(), threads) << name << ": the faces did not go to threads";
    expectSameMesh(one, many, name + " on " + std::to_string(threads) + " threads");
  }
  afm::setParallelBackend({});
  return one;
}

// Triangles of solid `solid`, and whether a warning names a thin wall of it.
struct SolidMesh
{
  int triangles = 0;
  bool thinWallWarning = false;
};

SolidMesh solidMesh(const afm::BRepSurfaceMeshResult& result, int solid)
{
  SolidMesh m;
  for (const afm::SurfaceMeshTriangle& t : result.triangles)
    m.triangles += t.solidId == solid ? 1 : 0;
  const std::string name = "solid " + std::to_string(solid) + " has a wall";
  for (const std::string& w : result.warnings)
    m.thinWallWarning = m.thinWallWarning || w.find(name) != std::string::npos;
  return m;
}

// A part smaller than one element of a large model (a 20 x 20 plate 1 thick beside a block of
// 1000, ElementSize 86.6, so the automatic MinElementSize 0.866 spans its wall) is sized as its
// own diagonal asks: two elements across its wall, no warning. The block is meshed exactly as
// it is alone, and a MinElementSize the user sets still holds in the plate.
TEST(BRepSurfaceMesher, SmallPartOfALargeModelGetsItsOwnMinimumSize)
{
  const TopoDS_Shape block = BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 1000, 1000, 1000).Solid();
  BRep_Builder builder;
  TopoDS_Compound model;
  builder.MakeCompound(model);
  builder.Add(model, block);
  builder.Add(model, BRepPrimAPI_MakeBox(gp_Pnt(3000, 0, 0), 20, 20, 1).Solid());
  afm::BRepSurfaceMeshOptions options;
  options.order = 1;
  options.elementSize = 1000 * std::sqrt(3.0) / 20;

  const afm::BRepSurfaceMeshResult alone = afm::meshBRepSurface(block, options);
  const afm::BRepSurfaceMeshResult both = afm::meshBRepSurface(model, options);
  ASSERT_TRUE(both.errors.empty()) << both.errors.front();
  EXPECT_EQ(solidMesh(both, 0).triangles, solidMesh(alone, 0).triangles);
  const SolidMesh plate = solidMesh(both, 1);
  EXPECT_FALSE(plate.thinWallWarning);
  // Elements of about 0.5 on 2 x 400 of faces (and finer along the rims): thousands.
  EXPECT_GT(plate.triangles, 2000);

  options.minElementSize = options.elementSize / 100;
  const afm::BRepSurfaceMeshResult floored = afm::meshBRepSurface(model, options);
  const SolidMesh spanned = solidMesh(floored, 1);
  EXPECT_TRUE(spanned.thinWallWarning);
  EXPECT_LT(spanned.triangles, plate.triangles / 2) << plate.triangles;
}

// The smallest corner angle, in degrees, of the triangles with a corner within `radius` of x.
double smallestAngleNear(const afm::BRepSurfaceMeshResult& result,
                         const Eigen::Vector3d& x,
                         double radius)
{
  double smallest = 180;
  for (const afm::SurfaceMeshTriangle& t : result.triangles)
  {
    const Eigen::Vector3d p[3] = { result.points[static_cast<size_t>(t.nodes[0])],
                                   result.points[static_cast<size_t>(t.nodes[1])],
                                   result.points[static_cast<size_t>(t.nodes[2])] };
    if ((p[0] - x).norm() > radius && (p[1] - x).norm() > radius && (p[2] - x).norm() > radius)
      continue;
    for (int k = 0; k < 3; ++k)
    {
      const Eigen::Vector3d u = p[(k + 1) % 3] - p[k], v = p[(k + 2) % 3] - p[k];
      smallest = std::min(smallest, std::atan2(u.cross(v).norm(), u.dot(v)) * 180 / M_PI);
    }
  }
  return smallest;
}

// A hexagon nut (flats 16 from the axis) with a chamfer (a 60 degree cone from radius 17.5 down
// to 16 on top of a cylinder of 17.5), as in occt__bug33398.step: each flat touches the
// chamfer's top circle at its middle, e.g. (16, 0, 10), where two chamfer faces taper to
// nothing between the circle and the flat's hyperbola, zero-angle corners whose strips widen as
// the square of the distance. The faces' narrowness asked for segments of 0.8 there, and the tip
// triangles had corners of 1.7 degrees; pinned first nodes gave them 6.6. Zipped (the flat and
// the cylinder meet along the first part of each strip, whose width stays below a quarter of
// an element there) they get 21.6, and the 6-node surface still conforms: both triangles of
// every edge share its mid-node.
TEST(BRepSurfaceMesher, ZeroAngleCornerIsZippedWhereNoPinMakesItWide)
{
  const double drop = 1.5 / std::tan(M_PI / 3);
  const TopoDS_Shape cylinder = BRepPrimAPI_MakeCylinder(17.5, 10 - drop).Shape();
  const TopoDS_Shape chamfer =
    BRepPrimAPI_MakeCone(gp_Ax2(gp_Pnt(0, 0, 10 - drop), gp::DZ()), 17.5, 16, drop).Shape();
  const TopoDS_Shape nut = BRepAlgoAPI_Fuse(cylinder, chamfer).Shape();
  BRepBuilderAPI_MakePolygon hexagon;
  for (int k = 0; k < 6; ++k)
  {
    const double a = M_PI / 6 + k * M_PI / 3, r = 16 / std::cos(M_PI / 6);
    hexagon.Add(gp_Pnt(r * std::cos(a), r * std::sin(a), -1));
  }
  hexagon.Close();
  const TopoDS_Shape prism =
    BRepPrimAPI_MakePrism(BRepBuilderAPI_MakeFace(hexagon.Wire()).Face(), gp_Vec(0, 0, 12)).Shape();
  const TopoDS_Shape part = BRepAlgoAPI_Common(nut, prism).Shape();
  for (const int order : { 1, 2 })
  {
    afm::BRepSurfaceMeshOptions options;
    options.order = order;
    options.elementSize = 9;
    const afm::BRepSurfaceMeshResult result = afm::meshBRepSurface(part, options);
    ASSERT_TRUE(result.errors.empty()) << result.errors.front();
    EXPECT_GT(smallestAngleNear(result, Eigen::Vector3d(16, 0, 10), 4), 15.0) << order;
    std::set<int> faces;
    std::map<std::pair<int, int>, std::vector<int>> mids;
    for (const afm::SurfaceMeshTriangle& t : result.triangles)
    {
      faces.insert(t.faceId);
      for (int k = 0; k < 3 && order == 2; ++k)
        mids[std::minmax(t.nodes[k], t.nodes[(k + 1) % 3])].push_back(t.nodes[3 + k]);
    }
    TopTools_IndexedMapOfShape modelFaces;
    TopExp::MapShapes(part, TopAbs_FACE, modelFaces);
    EXPECT_EQ(static_cast<int>(faces.size()), modelFaces.Extent()) << "a face has no triangle";
    for (const auto& [edge, shared] : mids)
    {
      ASSERT_EQ(shared.size(), 2u);
      EXPECT_EQ(shared[0], shared[1]) << "edge " << edge.first << "-" << edge.second;
    }
  }
}

// A 20 x 20 plate face with a hole of radius 4 whose rim passes 0.1 from the plate's edge (a
// bore beside a flange's edge), meshed at size 2: the triangles between the rim and the edge
// were needles (the face is free, so no wall sizing sees it). Sized by the gap, the elements
// there are about 0.1 and the triangles well shaped (smallest corner 29.9 degrees); with
// proximity sizing off they are not (4.9).
// The smallest corner angle near x of a plate face meshed linear at size 2.
double smallestAngleOfPlateNear(const TopoDS_Face& plate,
                                const Eigen::Vector3d& x,
                                double radius,
                                double elementsAcrossThickness = 2)
{
  afm::BRepSurfaceMeshOptions options;
  options.order = 1;
  options.elementSize = 2;
  options.elementsAcrossThickness = elementsAcrossThickness;
  const afm::BRepSurfaceMeshResult result = afm::meshBRepSurface(plate, options);
  EXPECT_TRUE(result.errors.empty()) << result.errors.front();
  return smallestAngleNear(result, x, radius);
}

TEST(BRepSurfaceMesher, HoleBesideTheFaceEdgeIsSizedByTheGap)
{
  BRepBuilderAPI_MakeFace plate(gp_Pln(gp::XOY()), 0, 20, 0, 20);
  const gp_Circ rim(gp_Ax2(gp_Pnt(10, 4.1, 0), gp::DZ()), 4);
  TopoDS_Wire hole = BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(rim).Edge()).Wire();
  hole.Reverse();
  plate.Add(hole);
  ASSERT_TRUE(plate.IsDone());
  const Eigen::Vector3d ligament(10, 0.05, 0);
  EXPECT_GT(smallestAngleOfPlateNear(plate.Face(), ligament, 1.0), 20.0);
  EXPECT_LT(smallestAngleOfPlateNear(plate.Face(), ligament, 1.0, 0), 10.0);
}

// A 20 x 20 plate face with a hole of radius 4 tangent to its bottom edge at (10, 0), the hole's
// wire sharing that vertex with the outer one (as in pythonocc's as1_pe_203.stp): the face tapers
// to nothing on both sides of the vertex, between an edge of each wire. Pinned like the corners
// of one wire, its tip triangles are no needles (smallest corner 30.7 degrees, 13.8 unpinned).
TEST(BRepSurfaceMesher, HoleTangentToTheFaceEdgeIsPinnedAtTheirVertex)
{
  const gp_Pnt corners[5] = {
    { 0, 0, 0 }, { 10, 0, 0 }, { 20, 0, 0 }, { 20, 20, 0 }, { 0, 20, 0 }
  };
  TopoDS_Vertex v[5];
  for (int k = 0; k < 5; ++k)
    v[k] = BRepBuilderAPI_MakeVertex(corners[k]).Vertex();
  BRepBuilderAPI_MakeWire outer;
  for (int k = 0; k < 5; ++k)
    outer.Add(BRepBuilderAPI_MakeEdge(v[k], v[(k + 1) % 5]).Edge());
  const gp_Circ rim(gp_Ax2(gp_Pnt(10, 4, 0), gp::DZ()), 4);
  TopoDS_Wire hole =
    BRepBuilderAPI_MakeWire(BRepBuilderAPI_MakeEdge(rim, v[1], v[1]).Edge()).Wire();
  hole.Reverse();
  BRepBuilderAPI_MakeFace plate(gp_Pln(gp::XOY()), outer.Wire());
  plate.Add(hole);
  ASSERT_TRUE(plate.IsDone());
  EXPECT_GT(smallestAngleOfPlateNear(plate.Face(), Eigen::Vector3d(10, 0, 0), 0.5), 15.0);
}

// The side of a tube extruded along z from a closed B-spline curve through `corners` (in the
// plane z = 0) of degree `degree`, each inner knot of multiplicity `degree` (C0 in its
// parameter there).
TopoDS_Face extrudedTube(const std::vector<gp_Pnt>& corners, int degree)
{
  const int n = static_cast<int>(corners.size()); // the last equals the first
  TColgp_Array1OfPnt poles(1, n);
  for (int i = 0; i < n; ++i)
    poles(i + 1) = corners[static_cast<size_t>(i)];
  const int spans = (n - 1) / degree;
  TColStd_Array1OfReal knots(1, spans + 1);
  TColStd_Array1OfInteger multiplicities(1, spans + 1);
  for (int k = 0; k <= spans; ++k)
  {
    knots(k + 1) = k;
    multiplicities(k + 1) = k == 0 || k == spans ? degree + 1 : degree;
  }
  Handle(Geom_BSplineCurve) section = new Geom_BSplineCurve(poles, knots, multiplicities, degree);
  Handle(Geom_SurfaceOfLinearExtrusion) tube =
    new Geom_SurfaceOfLinearExtrusion(section, gp_Dir(0, 0, 1));
  return BRepBuilderAPI_MakeFace(tube, 0, spans, 0, 10, 1e-7);
}

// A tube of section 40 x 1 written as one face whose parameter runs around the rectangle (C0 at
// its corners, where the surface turns by 90 degrees and its speed jumps 40 times): the face
// is meshed as its four sides, so that no triangle cuts a corner, and every triangle keeps the
// face's FaceId 0. A knot of the same multiplicity on a straight section is no crease.
TEST(BRepSurfaceMesher, CreasedFaceIsMeshedSideBySide)
{
  const TopoDS_Face rectangle = extrudedTube(
    { gp_Pnt(0, 0, 0), gp_Pnt(40, 0, 0), gp_Pnt(40, 1, 0), gp_Pnt(0, 1, 0), gp_Pnt(0, 0, 0) }, 1);
  const afm::CreaseSplit split = afm::splitFacesAtCreases(rectangle);
  EXPECT_EQ(split.creasedFaces, 1);
  EXPECT_EQ(split.inputFaces, 1);
  EXPECT_EQ(split.originalFace, std::vector<int>(4, 0));

  afm::BRepSurfaceMeshOptions options;
  options.order = 1;
  options.elementSize = 4;
  const afm::BRepSurfaceMeshResult result = afm::meshBRepSurface(rectangle, options);
  ASSERT_TRUE(result.errors.empty()) << result.errors.front();
  ASSERT_FALSE(result.triangles.empty());
  for (const afm::SurfaceMeshTriangle& t : result.triangles)
  {
    EXPECT_EQ(t.faceId, 0);
    // On one side: all three corners on x = 0, x = 40, y = 0 or y = 1.
    bool oneSide = false;
    for (const auto& [axis, value] : { std::pair{ 0, 0.0 }, { 0, 40.0 }, { 1, 0.0 }, { 1, 1.0 } })
    {
      bool all = true;
      for (int k = 0; k < 3; ++k)
        all = all && std::abs(result.points[t.nodes[k]][axis] - value) < 1e-6;
      oneSide = oneSide || all;
    }
    EXPECT_TRUE(oneSide) << "a triangle cuts a corner of the section";
  }

  // Degree 2 with double knots: at (20, 0) between collinear poles (C0 in the parameter, smooth
  // in space), at (40, 0) a corner. Divided at the corner only: two pieces.
  const TopoDS_Face smooth = extrudedTube({ gp_Pnt(0, 0, 0),
                                            gp_Pnt(10, 0, 0),
                                            gp_Pnt(20, 0, 0),
                                            gp_Pnt(30, 0, 0),
                                            gp_Pnt(40, 0, 0),
                                            gp_Pnt(20, 20, 0),
                                            gp_Pnt(0, 0, 0) },
                                          2);
  const afm::CreaseSplit smoothSplit = afm::splitFacesAtCreases(smooth);
  EXPECT_EQ(smoothSplit.creasedFaces, 1);
  EXPECT_EQ(smoothSplit.originalFace, std::vector<int>(2, 0));
}

// A knot line that is a crease across a wall but runs on through a flat part of the same face
// (as each corner's knot line of a B-spline tube with flat end caps runs on to the cap's centre)
// is divided in the wall only. Degree 1 both ways, C0 at u = 1 and v = 1: for u <= 1 the plane
// z = 0, whose speed along v jumps 9 times at v = 1 (flat: a kink of the parameters alone); for
// u >= 1 a wall that turns there. Three pieces: the flat part whole, the wall in two. Dividing at
// every line that is a crease somewhere made four, cutting the flat part too.
TEST(BRepSurfaceMesher, CreaseRunningIntoAFlatPartDividesTheWallOnly)
{
  const double y[3] = { 0, 1, 10 }, tilt[3] = { 0, 0, 1 };
  TColgp_Array2OfPnt poles(0, 2, 0, 2); // from 0: GCC 12 warns about OCCT's row table from 1
  for (int j = 0; j < 3; ++j)
  {
    poles(0, j) = gp_Pnt(0, y[j], 0);
    poles(1, j) = gp_Pnt(1, y[j], 0);
    poles(2, j) = gp_Pnt(1 + tilt[j], y[j], 1);
  }
  TColStd_Array1OfReal knots(1, 3);
  TColStd_Array1OfInteger multiplicities(1, 3);
  for (int k = 0; k < 3; ++k)
  {
    knots(k + 1) = k;
    multiplicities(k + 1) = k == 1 ? 1 : 2;
  }
  Handle(Geom_BSplineSurface) surface =
    new Geom_BSplineSurface(poles, knots, knots, multiplicities, multiplicities, 1, 1);
  const TopoDS_Face face = BRepBuilderAPI_MakeFace(surface, 1e-7);
  const afm::CreaseSplit split = afm::splitFacesAtCreases(face);
  EXPECT_EQ(split.creasedFaces, 1);
  EXPECT_EQ(split.originalFace, std::vector<int>(3, 0));
}

TEST(BRepSurfaceMesher, SameMeshOnAnyNumberOfThreadsMultiFaceModel)
{
  const TopoDS_Shape model = multiFaceModel();
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(model, TopAbs_FACE, faces);
  ASSERT_GE(faces.Extent(), 30);
  afm::BRepSurfaceMeshOptions options;
  options.elementSize = 6;
  const afm::BRepSurfaceMeshResult one = expectSameOnThreads(model, options, "multi-face model");
  EXPECT_TRUE(one.errors.empty()) << one.errors.front();
  EXPECT_GT(one.triangles.size(), 2000u);
  int skipped = 0;
  for (const std::string& w : one.warnings)
    skipped += w.find("encloses nothing") != std::string::npos ? 1 : 0;
  EXPECT_EQ(skipped, 2);
  // Linear too (no mid-nodes: other node numbering).
  options.order = 1;
  expectSameOnThreads(model, options, "multi-face model, order 1");
}

TEST(BRepSurfaceMesher, SameMeshOnAnyNumberOfThreadsDataModel)
{
  afm::BRepLoadOptions load;
  load.isolate = false;
  const afm::BRepLoadResult loaded = afm::loadBRepFile(AFM_DATA_DIR "/connecting_rod.igs", load);
  ASSERT_TRUE(loaded.ok) << loaded.error;
  const afm::BRepSurfaceMeshResult one =
    expectSameOnThreads(loaded.shape, afm::BRepSurfaceMeshOptions(), "connecting_rod");
  EXPECT_TRUE(one.errors.empty()) << one.errors.front();
  EXPECT_GT(one.triangles.size(), 1000u);
}

// Progress and abort go through the calling thread only; an abort stops the faces not started
// and marks the result aborted.
TEST(BRepSurfaceMesher, ProgressAndAbortOnTheCallingThread)
{
  const TopoDS_Shape model = multiFaceModel();
  const std::thread::id caller = std::this_thread::get_id();
  afm::BRepSurfaceMeshOptions options;
  options.elementSize = 6;
  options.threads = 3;
  int progressCalls = 0, otherThreadCalls = 0;
  double last = 0;
  bool monotonic = true;
  options.progress = [&](double f)
  {
    ++progressCalls;
    otherThreadCalls += std::this_thread::get_id() == caller ? 0 : 1;
    monotonic = monotonic && f >= last;
    last = f;
  };
  int abortCalls = 0;
  options.abortRequested = [&]()
  {
    otherThreadCalls += std::this_thread::get_id() == caller ? 0 : 1;
    return ++abortCalls > 1000000; // never
  };
  const afm::BRepSurfaceMeshResult done = afm::meshBRepSurface(model, options);
  EXPECT_FALSE(done.aborted);
  EXPECT_GT(progressCalls, 0);
  EXPECT_GT(abortCalls, 0);
  EXPECT_EQ(otherThreadCalls, 0);
  EXPECT_TRUE(monotonic);
  EXPECT_GT(last, 0.0);
  EXPECT_LE(last, 1.0);

  // Aborted from the second question on: the calling thread asks before its first face and once
  // more after the faces, so at least twice whatever the other threads take (after the third
  // question, the run was done before it came in about 1 run in 4 once faces got faster).
  abortCalls = 0;
  options.abortRequested = [&]() { return ++abortCalls > 1; };
  progressCalls = 0;
  const afm::BRepSurfaceMeshResult aborted = afm::meshBRepSurface(model, options);
  EXPECT_TRUE(aborted.aborted);
  EXPECT_TRUE(aborted.triangles.empty());
  EXPECT_LT(progressCalls, 10);
  EXPECT_EQ(otherThreadCalls, 0);
}
} // namespace
