// Families of faces real CAD files write that the parameter plane alone could not mesh (issue
// 11): each test reproduces one family on a synthetic face, checks that the plain parameter
// plane fails on it (the failure the fix is for) and that meshFace now gives a valid mesh.
#include "BoundaryLoops.h"
#include "FaceMesher.h"
#include "FaceMidsideNodes.h"
#include "FaceTestSupport.h"
#include "MidsideNode.h"
#include "ProjectedSurface.h"
#include "TestSurfaces.h"

#include <functional>
#include <gtest/gtest.h>
#include <iostream>
#include <map>

namespace afm::test
{
namespace
{
using V2 = Eigen::Vector2d;

FaceMesherOptions parameterPlaneOnly()
{
  FaceMesherOptions options;
  options.fallbacks = false;
  return options;
}

// Counts the directed edges of `mesh`'s triangles in `edges`, by the nodes' boundary ids, and
// interior nodes numbered from `nextInteriorId` on (so the faces of one surface can be joined).
void countDirectedEdges(const FaceMesh& mesh,
                        int& nextInteriorId,
                        std::map<std::pair<int, int>, int>& edges)
{
  std::vector<int> id(mesh.nodes.size());
  for (std::size_t n = 0; n < mesh.nodes.size(); ++n)
    id[n] = mesh.nodes[n].boundaryId >= 0 ? mesh.nodes[n].boundaryId : nextInteriorId++;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      ++edges[{ id[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])],
                id[static_cast<std::size_t>(t[static_cast<std::size_t>((k + 1) % 3)])] }];
}

double meshArea(const FaceMesh& mesh)
{
  double area = 0;
  for (const auto& t : mesh.triangles)
  {
    const Eigen::Vector3d& a = mesh.nodes[static_cast<std::size_t>(t[0])].point;
    const Eigen::Vector3d& b = mesh.nodes[static_cast<std::size_t>(t[1])].point;
    const Eigen::Vector3d& c = mesh.nodes[static_cast<std::size_t>(t[2])].point;
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  return area;
}

// A spherical cap around the north pole bounded by its circle alone: no seam edge and no pole
// edge (CAD systems write such faces; nothing in the B-Rep needs the seam). In uv the circle is
// the segment v = v0 from u = 0 to 2 pi run there and back, so the loop encloses no uv area.
// The cap projects one-to-one onto the plane normal to the pole axis, where it is a disc: the
// face is meshed there.
TEST(FaceMesherFamilies, CapWithoutSeamOrPoleGoesToAProjectionPlane)
{
  Sphere sphere(1.0);
  const double v0 = M_PI / 2 - 0.6;
  UniformSizeField size(0.1);
  NodeRegistry ids;
  BoundaryLoop loop;
  appendEdge(
    loop, sphere, size, ids, [&](double t) { return V2(2 * M_PI * t, v0); }, 3);
  const FaceMesh plain = meshFace(sphere, size, { loop }, parameterPlaneOnly());
  EXPECT_NE(plain.status, FaceMeshStatus::Ok);
  EXPECT_NE(plain.message.find("no uv area"), std::string::npos) << plain.message;

  const FaceMesh mesh = meshFace(sphere, size, { loop });
  ASSERT_EQ(mesh.status, FaceMeshStatus::Ok) << mesh.message;
  EXPECT_TRUE(mesh.planeSurface) << "meshed on a projection plane";
  EXPECT_FALSE(mesh.parameterPlaneMessage.empty());
  expectValidMesh(mesh, sphere, { loop });
  const double exact = 2 * M_PI * (1 - std::sin(v0));
  EXPECT_NEAR(meshArea(mesh), exact, 0.01 * exact);
  // Every boundary node once, every node and mid-side node (on the plane's surface) on the
  // sphere, and the triangles along the outward normal.
  std::set<int> boundary;
  for (const FaceMeshNode& n : mesh.nodes)
  {
    EXPECT_NEAR(n.point.norm(), 1.0, 1e-9);
    if (n.boundaryId >= 0)
    {
      EXPECT_TRUE(boundary.insert(n.boundaryId).second) << "node " << n.boundaryId << " twice";
    }
  }
  EXPECT_EQ(boundary.size(), loop.size());
  const FaceMidsideNodes mid = computeMidsideNodes(mesh.nodeSurface(sphere), mesh);
  for (const MidsideNode& m : mid.nodes)
    EXPECT_NEAR(m.point.norm(), 1.0, 1e-9);
  for (const auto& t : mesh.triangles)
  {
    const Eigen::Vector3d& a = mesh.nodes[static_cast<std::size_t>(t[0])].point;
    const Eigen::Vector3d& b = mesh.nodes[static_cast<std::size_t>(t[1])].point;
    const Eigen::Vector3d& c = mesh.nodes[static_cast<std::size_t>(t[2])].point;
    EXPECT_GT((b - a).cross(c - a).dot(a + b + c), 0);
  }
  const MeshStatistics stats = measure(mesh, size);
  std::cout << "[quality] cap on a projection plane: " << stats.summary() << std::endl;
  EXPECT_GE(stats.meanRadiusRatio, 0.9);
}

// A face that does not project one-to-one onto any plane (a whole cylinder bounded by its two
// circles, no seam) is not forced onto one: the fallback refuses and the message says why.
TEST(FaceMesherFamilies, TubeWithoutSeamIsRefusedByTheProjectionPlane)
{
  Cylinder cylinder(1.0);
  UniformSizeField size(0.2);
  NodeRegistry ids;
  BoundaryLoop bottom, top;
  appendEdge(
    bottom, cylinder, size, ids, [](double t) { return V2(2 * M_PI * t, 0); }, 3);
  appendEdge(
    top, cylinder, size, ids, [](double t) { return V2(2 * M_PI * t, 1); }, 3);
  const FaceMesh mesh = meshFace(cylinder, size, { bottom, top });
  EXPECT_NE(mesh.status, FaceMeshStatus::Ok);
  EXPECT_NE(mesh.message.find("one-to-one"), std::string::npos) << mesh.message;
  EXPECT_TRUE(mesh.triangles.empty());
}

// The same cap, finely bounded, with a pole edge whose pcurve overshoots: the loop runs along
// the pole line past the seam and back (copies of one node folding back on a line, seen as
// "boundary loops cross or touch" on consecutive segments). Every point of that line is the
// pole, so the run of copies is one degenerate segment from its first copy to its last.
TEST(FaceMesherFamilies, PoleEdgeFoldingBackInUv)
{
  Sphere sphere(1.0);
  UniformSizeField size(0.1);
  NodeRegistry ids;
  const double v0 = 0.3;
  BoundaryLoop loop;
  appendSegment(loop, sphere, size, ids, V2(0, v0), V2(2 * M_PI, v0));
  appendSegment(loop, sphere, size, ids, V2(2 * M_PI, v0), V2(2 * M_PI, M_PI / 2));
  // The pole edge overshoots to u = -0.4, and the seam edge starts at u = 0 on the pole line.
  const int pole = ids.idFor(sphere.point(2 * M_PI, M_PI / 2));
  loop.push_back({ V2(2 * M_PI, M_PI / 2), pole });
  loop.push_back({ V2(-0.4, M_PI / 2), pole });
  const std::size_t overshoot = loop.size() - 1;
  appendSegment(loop, sphere, size, ids, V2(0, M_PI / 2), V2(0, v0));
  ASSERT_EQ(loop[overshoot + 1].id, pole);

  // The loop checks alone see consecutive segments folding back (what meshFace reported).
  std::vector<BoundaryLoop> raw{ loop };
  std::string message;
  ASSERT_TRUE(normalizeLoops(raw, message)) << message;
  EXPECT_FALSE(validateLoops(raw, message));
  EXPECT_NE(message.find("cross or touch"), std::string::npos) << message;

  FaceMesh mesh = meshFace(sphere, size, { loop });
  expectValidMesh(mesh, sphere, { loop });
  const double exact = 2 * M_PI * (1 - std::sin(v0));
  EXPECT_NEAR(meshArea(mesh), exact, 0.01 * exact);
}

// A hole touching the outer loop at a shared vertex (a circle tangent to a straight edge, written
// with one vertex for both). In uv the two copies of that vertex lie a vertex tolerance apart
// inside the face (every triangulation has a sliver joining them: "a triangle joins two copies
// of one boundary node"), on one spot (a duplicate node), or a tolerance apart with the hole
// dipping across the edge ("boundary loops cross or touch"). The copies are separated by a hair
// on their own loops' sides and the edge between them, one 3D point, is constrained like a
// degenerate segment: its triangles are dropped, the triangles on either side meet at the node.
TEST(FaceMesherFamilies, HoleTouchingTheOuterLoopAtAVertex)
{
  Plane plane;
  UniformSizeField size(0.2);
  for (const double gap : { 1e-7, 0.0, -1e-7 })
  {
    SCOPED_TRACE("gap " + std::to_string(gap));
    BoundaryLoop outer;
    int next = 0;
    const int touch = next++;
    // Bottom edge from (0, 0) to (4, 0) through the shared vertex (2, 0), then the other sides.
    for (int k = 0; k < 10; ++k)
      outer.push_back({ V2(0.2 * k, 0), next++ });
    outer.push_back({ V2(2, 0), touch });
    for (int k = 1; k < 10; ++k)
      outer.push_back({ V2(2 + 0.2 * k, 0), next++ });
    for (int k = 0; k < 10; ++k)
      outer.push_back({ V2(4, 0.2 * k), next++ });
    for (int k = 0; k < 20; ++k)
      outer.push_back({ V2(4 - 0.2 * k, 2), next++ });
    for (int k = 0; k < 10; ++k)
      outer.push_back({ V2(0, 2 - 0.2 * k), next++ });
    BoundaryLoop hole;
    const double r = 0.5;
    for (int k = 0; k < 16; ++k)
    {
      const double a = -M_PI / 2 + 2 * M_PI * k / 16;
      hole.push_back(
        { V2(2 + r * std::cos(a), r + gap + r * std::sin(a)), k == 0 ? touch : next++ });
    }
    const std::vector<BoundaryLoop> loops{ outer, hole };

    FaceMesh mesh = meshFace(plane, size, loops);
    expectValidMesh(mesh, plane, loops);
    EXPECT_FALSE(mesh.planeSurface) << "the parameter plane does it";
    const double polygon = 0.5 * 16 * r * r * std::sin(2 * M_PI / 16);
    EXPECT_NEAR(meshArea(mesh), 8 - polygon, 1e-5);
    // The touching vertex is one node of the output triangles, used on both sides of the pinch.
    int touchingTriangles = 0;
    for (const auto& t : mesh.triangles)
      for (int n : t)
        touchingTriangles += mesh.nodes[static_cast<std::size_t>(n)].boundaryId == touch ? 1 : 0;
    EXPECT_GE(touchingTriangles, 2);
  }
}

// Meshes the two halves of a cone, u in [0, pi] and [pi, 2 pi], on the loops `loopOf(u0, u1)`
// gives; returns how many edges of the two meshes together are not used once each way (the
// base circle at z = height once).
int halfConeEdgesNotUsedOnceEachWay(const Cone& cone,
                                    const SizeFunction& size,
                                    const NodeRegistry& ids,
                                    double height,
                                    const std::function<BoundaryLoop(double, double)>& loopOf)
{
  std::map<std::pair<int, int>, int> directedEdges;
  int nextInteriorId = 1000000;
  for (const double u0 : { 0.0, M_PI })
  {
    const BoundaryLoop loop = loopOf(u0, u0 + M_PI);
    const FaceMesh mesh = meshFace(cone, size, { loop });
    expectValidMesh(mesh, cone, { loop });
    countDirectedEdges(mesh, nextInteriorId, directedEdges);
  }
  int bad = 0;
  for (const auto& [edge, uses] : directedEdges)
  {
    const auto back = directedEdges.find({ edge.second, edge.first });
    const bool onBase = edge.first < 1000000 && edge.second < 1000000 &&
                        std::abs(ids.point(edge.first).z() - height) < 1e-9 &&
                        std::abs(ids.point(edge.second).z() - height) < 1e-9;
    if (uses != 1 || (!onBase && (back == directedEdges.end() || back->second != 1)))
      ++bad;
  }
  return bad;
}

// A cone split into two half faces along two generating lines (CAD systems write cones so),
// each face with its own degenerate apex edge over half a turn, at the default curvature
// sizing, whose minimum size rules near the apex. The last nodes of the two lines before the
// apex lie half a turn apart: a fan triangle joining them through the apex is the flat
// triangle through the axis, the same for both halves, so the two faces would claim one 3D
// triangle from opposite sides and the closed surface would be broken there.
TEST(FaceMesherFamilies, HalfConesMeetOnlyAlongTheirLines)
{
  const double halfAngle = std::atan(0.5), slant = 100 / std::cos(halfAngle);
  Cone cone(halfAngle);
  SizeParameters parameters;
  parameters.elementSize = 18;
  parameters.minElementSize = 0.4; // the size near the apex: the curvature asks for less
  parameters.curvatureElements = 12;
  GradedSizeField size(parameters);
  size.addSurfaceCurvature(cone, 0, 2 * M_PI, 0, slant);
  NodeRegistry ids;
  auto loopOf = [&](double u0, double u1)
  {
    BoundaryLoop loop;
    appendSegment(loop, cone, size, ids, V2(u0, slant), V2(u0, 0));
    const int apex = ids.idFor(cone.point(u0, 0));
    loop.push_back({ V2(u0, 0), apex }); // the degenerate apex edge, (u0, 0) to (u1, 0)
    appendSegment(loop, cone, size, ids, V2(u1, 0), V2(u1, slant));
    appendSegment(loop, cone, size, ids, V2(u1, slant), V2(u0, slant));
    return loop;
  };
  EXPECT_EQ(halfConeEdgesNotUsedOnceEachWay(cone, size, ids, 100, loopOf), 0);
}

// A size that depends on the distance from one point: piecewise linear through sizes[0] at the
// point and sizes[k + 1] at distances[k], constant beyond.
class DistanceSizeTable : public SizeFunction
{
public:
  DistanceSizeTable(const Eigen::Vector3d& center,
                    std::vector<double> distances,
                    std::vector<double> sizes)
    : center_(center)
    , distances_(std::move(distances))
    , sizes_(std::move(sizes))
  {
    distances_.insert(distances_.begin(), 0.0);
  }
  double size(const Eigen::Vector3d& x) const override
  {
    const double d = (x - center_).norm();
    for (std::size_t k = 1; k < distances_.size(); ++k)
      if (d < distances_[k])
      {
        const double t = (d - distances_[k - 1]) / (distances_[k] - distances_[k - 1]);
        return sizes_[k - 1] + t * (sizes_[k] - sizes_[k - 1]);
      }
    return sizes_.back();
  }

private:
  Eigen::Vector3d center_;
  std::vector<double> distances_, sizes_;
};

// A drill point (half angle 60 degrees, at the bottom of a hole in gmsh's benchmark Block.stp)
// written as two half cones: the nodes of its lines and arc, its sizes and its apex edges' uv
// ends as that file has them. The size gives each apex edge two pieces, and the frontal mesher
// joined them by one fan triangle over the half turn (its edges' midpoints see the surface turn
// by just under 70 degrees, so nothing split it): both halves made the flat triangle through
// the axis, and the solid's surface used one edge twice each way.
TEST(FaceMesherFamilies, HalfDrillPointsMeetOnlyAlongTheirLines)
{
  const double halfAngle = M_PI / 3, slant = 1.3856406460563289;
  const double height = slant * std::cos(halfAngle);
  Cone cone(halfAngle);
  const std::vector<double> lineNodes{ 0.042631, 0.093244, 0.160488, 0.249853, 0.368624,
                                       0.526494, 0.736264, 1.015099, slant };
  // The file's sizes at the apex and the line nodes, by distance from the apex.
  const std::vector<double> sizes{ 0.0497, 0.0462, 0.0613, 0.0815, 0.1083,
                                   0.1439, 0.1913, 0.2542, 0.3379, 0.449 };
  DistanceSizeTable size(cone.point(0, 0), lineNodes, sizes);
  NodeRegistry ids;
  auto loopOf = [&](double u0, double u1)
  {
    BoundaryLoop loop;
    const int apex = ids.idFor(cone.point(u0, 0));
    // The degenerate apex edge, (u0, 0) to (u1, 0), its far end 1.6e-12 below the apex's v
    // as the file's pcurve has it (with v = 0 exactly the frontal mesher finds the fan).
    loop.push_back({ V2(u0, -6.4e-16), apex });
    loop.push_back({ V2(u1, -1.62e-12), apex });
    for (const double v : lineNodes)
      loop.push_back({ V2(u1, v), ids.idFor(cone.point(u1, v)) });
    for (int k = 7; k >= 1; --k) // the arc, 8 segments
    {
      const double u = u0 + M_PI * k / 8;
      loop.push_back({ V2(u, slant), ids.idFor(cone.point(u, slant)) });
    }
    for (auto v = lineNodes.rbegin(); v != lineNodes.rend(); ++v)
      loop.push_back({ V2(u0, *v), ids.idFor(cone.point(u0, *v)) });
    return loop;
  };
  EXPECT_EQ(halfConeEdgesNotUsedOnceEachWay(cone, size, ids, height, loopOf), 0);
}

// A half cylinder (a hole of radius 5 through a plate, written as two half faces) meshed far
// below the minimum size: its arcs have two segments each and its lines one. The arc's pcurve is
// a uv line, its nodes collinear but for rounding (1e-15), so a uv sliver through three
// consecutive arc nodes is a valid uv triangle; in 3D it is the flat half disc across the hole,
// which the other half's sliver covers too. No triangle may turn away from the surface so.
TEST(FaceMesherFamilies, CoarseArcIsNotBridgedByAFlatTriangle)
{
  Cylinder cylinder(5.0);
  SizeParameters parameters;
  parameters.elementSize = 14850;
  parameters.minElementSize = 148.5;
  parameters.curvatureElements = 12;
  GradedSizeField size(parameters);
  size.addSurfaceCurvature(cylinder, 0, M_PI, 0, 20);
  for (const double noise : { 3.5527136788005009e-15, -3.5527136788005009e-15 })
  {
    SCOPED_TRACE("noise " + std::to_string(noise));
    const BoundaryLoop loop{ { V2(0, 20), 5 },
                             { V2(0, noise), 0 },
                             { V2(1.5707963267707223, 0), 1 },
                             { V2(3.1415926535857914, -noise / 32), 2 },
                             { V2(3.1415926535817902, 20), 3 },
                             { V2(1.5707963267908935, 20), 4 } };
    const FaceMesh mesh = meshFace(cylinder, size, { loop });
    expectValidMesh(mesh, cylinder, { loop });
    for (const auto& t : mesh.triangles)
    {
      const FaceMeshNode& a = mesh.nodes[static_cast<std::size_t>(t[0])];
      const FaceMeshNode& b = mesh.nodes[static_cast<std::size_t>(t[1])];
      const FaceMeshNode& c = mesh.nodes[static_cast<std::size_t>(t[2])];
      const Eigen::Vector3d normal = (b.point - a.point).cross(c.point - a.point).normalized();
      const Eigen::Vector2d centroid = (a.uv + b.uv + c.uv) / 3;
      const SurfaceDerivatives d = cylinder.derivatives(centroid.x(), centroid.y());
      EXPECT_GT(normal.dot(d.su.cross(d.sv).normalized()), 0.5)
        << "triangle " << a.boundaryId << " " << b.boundaryId << " " << c.boundaryId
        << " turns away from the surface";
    }
  }
}

// A rod of radius 5 written as two half cylinders (as1_motor's rods), meshed at about half its
// circumference: each arc is one segment, so the metric is content with triangles from one
// straight edge to the other. Those are flat through the axis and the same for both halves
// (the rod's surface is then not closed); the face mesher must split them.
TEST(FaceMesherFamilies, HalvesOfAThinRodAreNotBridgedAcrossTheAxis)
{
  Cylinder cylinder(5.0);
  UniformSizeField size(14.9);
  NodeRegistry ids;
  std::map<std::pair<int, int>, int> directedEdges;
  int nextInteriorId = 1000000;
  for (const double u0 : { 0.0, M_PI })
  {
    const double u1 = u0 + M_PI;
    BoundaryLoop loop;
    appendSegment(loop, cylinder, size, ids, V2(u0, 0), V2(u1, 0));
    appendSegment(loop, cylinder, size, ids, V2(u1, 0), V2(u1, 90));
    appendSegment(loop, cylinder, size, ids, V2(u1, 90), V2(u0, 90));
    appendSegment(loop, cylinder, size, ids, V2(u0, 90), V2(u0, 0));
    const FaceMesh mesh = meshFace(cylinder, size, { loop });
    expectValidMesh(mesh, cylinder, { loop });
    countDirectedEdges(mesh, nextInteriorId, directedEdges);
  }
  // The two halves together: every edge once each way, except on the end circles.
  int bad = 0;
  for (const auto& [edge, uses] : directedEdges)
  {
    const auto back = directedEdges.find({ edge.second, edge.first });
    const bool onEnd = edge.first < 1000000 && edge.second < 1000000 &&
                       std::abs(ids.point(edge.first).z() - ids.point(edge.second).z()) < 1e-9 &&
                       (std::abs(ids.point(edge.first).z()) < 1e-9 ||
                        std::abs(ids.point(edge.first).z() - 90) < 1e-9);
    if (uses != 1 || (!onEnd && (back == directedEdges.end() || back->second != 1)))
      ++bad;
  }
  EXPECT_EQ(bad, 0) << "edges of the two half cylinders not used once each way";
}

// A cylinder of radius 4000 with two notches cut from its top edge (as1_motor face 120), the
// loop as the filter gives it: its uv rectangle is 2 pi by 4000 wide. The plain parameter plane
// cannot recover a seam segment there; the scaled plane can, but the two copies of a seam node,
// 2 pi apart in uv, were taken for one spot against the 947-long seam segments and moved onto
// each other (then the loops touched). The surface between them goes round the cylinder.
TEST(FaceMesherFamilies, SeamCopiesOfAWideCylinderAreNotOneSpot)
{
  Cylinder cylinder(4000.0);
  UniformSizeField size(1200);
  const BoundaryLoop loop{
    { V2(0, 1000), 179 },
    { V2(0.31984566388922464, 1000), 14758 },
    { V2(0.64001036999489769, 1000), 14759 },
    { V2(1.0411222074535988, 1000), 14760 },
    { V2(1.4454684956268355, 1000), 180 },
    { V2(1.4454684956268355, 2066.6942386068608), 14765 },
    { V2(1.4454684956268333, 2900), 181 },
    { V2(1.6961241579629593, 2900), 182 },
    { V2(1.6961241579629593, 2066.6942386068608), 14769 },
    { V2(1.69612415796296, 1000), 183 },
    { V2(2.0973518927601793, 1000), 14772 },
    { V2(2.5584941254786044, 1000), 14773 },
    { V2(2.9600627322540265, 1000), 14774 },
    { V2(3.3098751671629194, 1000), 14775 },
    { V2(3.7217473494333801, 1000), 14776 },
    { V2(4.185833414422194, 1000), 14777 },
    { V2(4.5870611492166269, 1000), 184 },
    { V2(4.5870611492166269, 2066.6942386068608), 14785 },
    { V2(4.5870611492166233, 2900), 185 },
    { V2(4.8377168115527525, 2900), 186 },
    { V2(4.8377168115527525, 2066.6942386068608), 14789 },
    { V2(4.8377168115502398, 1000), 187 },
    { V2(5.1863504711175121, 1000), 14792 },
    { V2(5.5827036894411197, 1000), 14793 },
    { V2(5.9637250872870959, 1000), 14794 },
    { V2(6.2831853071795862, 1000), 179 },
    { V2(6.2831853071795862, 2193.0763734989587), 14799 },
    { V2(6.2831853071795862, 3140.4974311720066), 14800 },
    { V2(6.2831853071795862, 3999.6170658856763), 14801 },
    { V2(6.2831853071795898, 5000), 188 },
    { V2(6.0308702996526629, 5000), 14822 },
    { V2(5.7126457097586236, 5000), 14821 },
    { V2(5.3157682713989516, 5000), 14820 },
    { V2(4.9242146647693001, 5000), 14819 },
    { V2(4.5513960037614565, 5000), 14818 },
    { V2(4.1639625215813458, 5000), 14817 },
    { V2(3.7603439686867066, 5000), 14816 },
    { V2(3.3567178960106934, 5000), 14815 },
    { V2(2.9532521981382556, 5000), 14814 },
    { V2(2.5500460439579573, 5000), 14813 },
    { V2(2.1468309249281323, 5000), 14812 },
    { V2(1.7573692366632703, 5000), 14811 },
    { V2(1.3846087930274833, 5000), 14810 },
    { V2(1.0028090114213752, 5000), 14809 },
    { V2(0.68801619478583509, 5000), 14808 },
    { V2(0.45254970507159231, 5000), 14807 },
    { V2(0.23879002035942626, 5000), 14806 },
    { V2(0, 5000), 188 },
    { V2(0, 3999.6170658856763), 14801 },
    { V2(0, 3140.4974311720066), 14800 },
    { V2(0, 2193.0763734989587), 14799 },
  };
  const FaceMesh plain = meshFace(cylinder, size, { loop }, parameterPlaneOnly());
  EXPECT_NE(plain.status, FaceMeshStatus::Ok);
  const FaceMesh mesh = meshFace(cylinder, size, { loop });
  ASSERT_EQ(mesh.status, FaceMeshStatus::Ok) << mesh.message;
  expectValidMesh(mesh, cylinder, { loop });
  const double notch = 1900 * 4000 * (1.6961241579629593 - 1.4454684956268355);
  const double exact = 2 * M_PI * 4000 * 4000 - 2 * notch;
  EXPECT_NEAR(meshArea(mesh), exact, 0.01 * exact);
}

// A flat rectangle written as a B-spline end cap is: spanned from its centre, u from the centre
// (a pole) to the rim, v once around the rim, degree 1 in v with a C0 knot at each corner. Its
// parameter plane squeezes the long sides' quarters into the same v range as the short sides'
// and kinks at the diagonals (occt__OCC17026-1.igs's caps, 900 x 36000); its plane shows the
// rectangle as it is, so the face is meshed there.
class CentreSpannedRectangle : public ParametricSurface
{
public:
  CentreSpannedRectangle(double halfWidth, double halfHeight)
    : a_(halfWidth)
    , b_(halfHeight)
  {
  }
  Eigen::Vector3d point(double u, double v) const override { return u * rim(v); }
  SurfaceDerivatives derivatives(double u, double v) const override
  {
    return { rim(v), u * rimTangent(v) };
  }
  double uMin() const override { return 0; }
  double uMax() const override { return 1; }
  double vMin() const override { return 0; }
  double vMax() const override { return 4; }
  double vPeriod() const override { return 4; }

private:
  // Counter-clockwise from the corner (a, -b): one side per unit of v.
  Eigen::Vector3d corner(int k) const
  {
    const double x[4] = { a_, a_, -a_, -a_ }, y[4] = { -b_, b_, b_, -b_ };
    return { x[((k % 4) + 4) % 4], y[((k % 4) + 4) % 4], 0 };
  }
  int side(double v) const { return std::min(3, std::max(0, int(std::floor(v)))); }
  Eigen::Vector3d rim(double v) const
  {
    const int k = side(v);
    return corner(k) + (v - k) * (corner(k + 1) - corner(k));
  }
  Eigen::Vector3d rimTangent(double v) const { return corner(side(v) + 1) - corner(side(v)); }
  double a_, b_;
};

TEST(FaceMesherFamilies, FlatCapSpannedFromItsCentreIsMeshedOnItsPlane)
{
  const double halfWidth = 0.5, halfHeight = 10;
  CentreSpannedRectangle cap(halfWidth, halfHeight);
  UniformSizeField size(0.3);
  NodeRegistry ids;
  BoundaryLoop loop;
  appendSegment(loop, cap, size, ids, V2(0, 0), V2(1, 0)); // seam, centre to corner
  for (int k = 0; k < 4; ++k)
    appendSegment(loop, cap, size, ids, V2(1, k), V2(1, k + 1)); // the rim
  appendSegment(loop, cap, size, ids, V2(1, 4), V2(0, 4));       // seam back
  appendSegment(loop, cap, size, ids, V2(0, 4), V2(0, 0));       // the pole
  const std::vector<BoundaryLoop> loops{ loop };

  const FaceMesh mesh = meshFace(cap, size, loops);
  ASSERT_EQ(mesh.status, FaceMeshStatus::Ok) << mesh.message;
  EXPECT_TRUE(mesh.planeSurface) << "meshed on its plane";
  expectValidMesh(mesh, cap, loops);
  const double exact = 4 * halfWidth * halfHeight;
  EXPECT_NEAR(meshArea(mesh), exact, 1e-9 * exact);
  const MeshStatistics stats = measure(mesh, size);
  std::cout << "[quality] centre-spanned flat cap: " << stats.summary() << std::endl;
  EXPECT_GE(stats.minAngle, 20.0);
  EXPECT_GE(stats.meanRadiusRatio, 0.9);

  // Its parameter plane alone makes worse triangles (measured: min angle 2.9, mean 2r/R 0.64).
  const FaceMesh plain = meshFace(cap, size, loops, parameterPlaneOnly());
  if (plain.status == FaceMeshStatus::Ok)
  {
    const MeshStatistics plainStats = measure(plain, size);
    std::cout << "[quality] the same on its parameter plane: " << plainStats.summary() << std::endl;
    EXPECT_LT(plainStats.minAngle, stats.minAngle);
  }
}

// A sheet whose parametrization folds back on itself at v = 1/6 (y = v - 3 v^2: the surface
// normal Su x Sv turns over there), as some B-spline faces do along an edge (gmsh's benchmark
// Solid_56.step: a face's triangles along its edge with a flat face faced away from its surface,
// and the volume filled the fold with flat tetrahedra, 0 and 180 degrees). A triangle across the
// fold faces away from the surface at its centroid: no plane gives the face a valid mesh, and it
// fails with a message that says so, never handing on the fold.
class FoldedSheet : public ParametricSurface
{
public:
  Eigen::Vector3d point(double u, double v) const override { return { u, v - 3 * v * v, 0 }; }
  SurfaceDerivatives derivatives(double, double v) const override
  {
    return { Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1 - 6 * v, 0) };
  }
  double uMin() const override { return 0; }
  double uMax() const override { return 1; }
  double vMin() const override { return 0; }
  double vMax() const override { return 0.3; }
};

TEST(FaceMesherFamilies, FoldedParametrizationFailsTheFace)
{
  FoldedSheet sheet;
  UniformSizeField size(0.05);
  NodeRegistry ids;
  const BoundaryLoop loop =
    polygonLoop(sheet, size, ids, { V2(0, 0), V2(1, 0), V2(1, 0.3), V2(0, 0.3) });
  const FaceMesh mesh = meshFace(sheet, size, { loop });
  EXPECT_NE(mesh.status, FaceMeshStatus::Ok) << mesh.triangles.size() << " triangles";
  EXPECT_NE(mesh.message.find("faces away from the surface"), std::string::npos) << mesh.message;
}

} // namespace
} // namespace afm::test
