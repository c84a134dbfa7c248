// Face meshes of the synthetic surfaces: validity, conformity, area, quality and size.
#include "FaceMesher.h"
#include "FaceMidsideNodes.h"
#include "FaceTestSupport.h"
#include "MidsideNode.h"
#include "TestSurfaces.h"
#include "TriangleQuality.h"

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>
#include <iostream>

namespace afm::test
{
namespace
{
using V2 = Eigen::Vector2d;

MeshStatistics meshAndCheck(const std::string& name,
                            const ParametricSurface& surface,
                            const SizeFunction& size,
                            const std::vector<BoundaryLoop>& loops,
                            FaceMesh* out = nullptr)
{
  const FaceMesh mesh = meshFace(surface, size, loops);
  expectValidMesh(mesh, surface, loops);
  const MeshStatistics stats = measure(mesh, size);
  std::cout << "[quality] " << name << ": " << stats.summary() << std::endl;
  if (out)
    *out = mesh;
  return stats;
}

// The default targets of the issue, on faces whose boundary does not force small angles.
void expectTargets(const MeshStatistics& stats)
{
  expectQuality(stats, 0.99, 15.0, 0.9);
}

TEST(FaceMesher, PlanarSquare)
{
  Plane plane;
  UniformSizeField size(0.05);
  NodeRegistry ids;
  const std::vector<BoundaryLoop> loops{ polygonLoop(
    plane, size, ids, { V2(0, 0), V2(1, 0), V2(1, 1), V2(0, 1) }) };
  const MeshStatistics stats = meshAndCheck("plane square", plane, size, loops);
  EXPECT_NEAR(stats.area, 1.0, 1e-9);
  expectTargets(stats);
  // Size: the median edge within 20% of the requested size on a planar face.
  EXPECT_NEAR(stats.medianSizeRatio, 1.0, 0.2) << stats.summary();
  EXPECT_GT(stats.sizeRatioP05, 0.6) << stats.summary();
  EXPECT_LT(stats.sizeRatioP95, 1.5) << stats.summary();
}

TEST(FaceMesher, PlaneWithHoles)
{
  Plane plane;
  UniformSizeField size(0.06);
  NodeRegistry ids;
  std::vector<BoundaryLoop> loops{ polygonLoop(
    plane, size, ids, { V2(0, 0), V2(2, 0), V2(2, 1.5), V2(0, 1.5) }) };
  loops.push_back(circleLoop(plane, size, ids, V2(0.5, 0.5), 0.25));
  loops.push_back(circleLoop(plane, size, ids, V2(1.4, 0.9), 0.15));
  // A square hole given clockwise; the circles come counter-clockwise and are fixed by the mesher.
  loops.push_back(
    polygonLoop(plane, size, ids, { V2(1.2, 0.2), V2(1.2, 0.5), V2(1.7, 0.5), V2(1.7, 0.2) }));
  FaceMesh mesh;
  const MeshStatistics stats = meshAndCheck("plane with holes", plane, size, loops, &mesh);
  // The polygonal circles lose a little area against the exact circles.
  const double exact = 3.0 - M_PI * (0.25 * 0.25 + 0.15 * 0.15) - 0.15;
  EXPECT_NEAR(stats.area, exact, 0.01 * exact);
  expectTargets(stats);
  EXPECT_GT(mesh.interiorNodeCount(), 100u);
}

TEST(FaceMesher, CylinderWithSeam)
{
  Cylinder cylinder(1.0);
  UniformSizeField size(0.15);
  NodeRegistry ids;
  BoundaryLoop loop;
  appendSegment(loop, cylinder, size, ids, V2(0, 0), V2(2 * M_PI, 0));
  appendSegment(loop, cylinder, size, ids, V2(2 * M_PI, 0), V2(2 * M_PI, 2));
  appendSegment(loop, cylinder, size, ids, V2(2 * M_PI, 2), V2(0, 2));
  appendSegment(loop, cylinder, size, ids, V2(0, 2), V2(0, 0));
  const std::vector<BoundaryLoop> loops{ loop };
  FaceMesh mesh;
  const MeshStatistics stats = meshAndCheck("cylinder", cylinder, size, loops, &mesh);
  // Seam nodes: each id on u = 0 also appears on u = 2 pi (conformity across the seam is
  // asserted by expectValidMesh, where seam segments are interior edges).
  std::size_t seamPairs = 0;
  for (const BoundaryNode& a : loop)
    for (const BoundaryNode& b : loop)
      seamPairs += (a.uv.x() == 0 && b.uv.x() == 2 * M_PI && a.id == b.id) ? 1 : 0;
  EXPECT_GE(seamPairs, 14u);
  EXPECT_NEAR(stats.area, 4 * M_PI, 0.01 * 4 * M_PI);
  expectTargets(stats);
}

TEST(FaceMesher, SphereWithPolesIsClosed)
{
  Sphere sphere(1.0);
  UniformSizeField size(0.15);
  NodeRegistry ids;
  BoundaryLoop loop;
  appendSegment(loop, sphere, size, ids, V2(0, -M_PI / 2), V2(2 * M_PI, -M_PI / 2)); // south pole
  appendSegment(loop, sphere, size, ids, V2(2 * M_PI, -M_PI / 2), V2(2 * M_PI, M_PI / 2));
  appendSegment(loop, sphere, size, ids, V2(2 * M_PI, M_PI / 2), V2(0, M_PI / 2)); // north pole
  appendSegment(loop, sphere, size, ids, V2(0, M_PI / 2), V2(0, -M_PI / 2));
  const std::vector<BoundaryLoop> loops{ loop };
  FaceMesh mesh;
  const MeshStatistics stats = meshAndCheck("sphere", sphere, size, loops, &mesh);
  EXPECT_NEAR(stats.area, 4 * M_PI, 0.01 * 4 * M_PI);
  expectTargets(stats);
  // Closed surface: Euler characteristic 2 over distinct 3D nodes.
  std::set<int> nodes;
  for (const auto& t : mesh.triangles)
    for (int n : t)
      nodes.insert(mesh.nodes[static_cast<std::size_t>(n)].boundaryId >= 0
                     ? mesh.nodes[static_cast<std::size_t>(n)].boundaryId
                     : 1000000000 + n);
  const long long v = static_cast<long long>(nodes.size());
  const long long f = static_cast<long long>(mesh.triangles.size());
  EXPECT_EQ(v - 3 * f / 2 + f, 2);
}

TEST(FaceMesher, ConeWithApex)
{
  const double halfAngle = M_PI / 6, slant = 2.0;
  Cone cone(halfAngle);
  UniformSizeField size(0.12);
  NodeRegistry ids;
  BoundaryLoop loop;
  appendSegment(loop, cone, size, ids, V2(0, 0), V2(2 * M_PI, 0)); // the apex
  appendSegment(loop, cone, size, ids, V2(2 * M_PI, 0), V2(2 * M_PI, slant));
  appendSegment(loop, cone, size, ids, V2(2 * M_PI, slant), V2(0, slant));
  appendSegment(loop, cone, size, ids, V2(0, slant), V2(0, 0));
  const std::vector<BoundaryLoop> loops{ loop };
  const MeshStatistics stats = meshAndCheck("cone", cone, size, loops);
  const double exact = M_PI * slant * std::sin(halfAngle) * slant;
  EXPECT_NEAR(stats.area, exact, 0.01 * exact);
  expectTargets(stats);
}

TEST(FaceMesher, TorusWithTwoSeams)
{
  Torus torus(2.0, 0.6);
  UniformSizeField size(0.2);
  NodeRegistry ids;
  const std::vector<BoundaryLoop> loops{ polygonLoop(
    torus, size, ids, { V2(0, 0), V2(2 * M_PI, 0), V2(2 * M_PI, 2 * M_PI), V2(0, 2 * M_PI) }) };
  const MeshStatistics stats = meshAndCheck("torus", torus, size, loops);
  const double exact = 4 * M_PI * M_PI * 2.0 * 0.6;
  EXPECT_NEAR(stats.area, exact, 0.01 * exact);
  expectTargets(stats);
}

TEST(FaceMesher, WarpedPatchUsesTheMetric)
{
  WarpedPatch patch;
  UniformSizeField size(0.04);
  NodeRegistry ids;
  const std::vector<BoundaryLoop> loops{ polygonLoop(
    patch, size, ids, { V2(0.25, 0), V2(1, 0), V2(1, 1), V2(0.25, 1) }) };
  const MeshStatistics stats = meshAndCheck("warped patch", patch, size, loops);
  // Reference area by Gauss-Legendre quadrature of |Su x Sv|.
  const double xg[5] = {
    -0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640
  };
  const double wg[5] = { 0.2369268850561891,
                         0.4786286704993665,
                         0.5688888888888889,
                         0.4786286704993665,
                         0.2369268850561891 };
  double exact = 0;
  const int cells = 40;
  for (int i = 0; i < cells; ++i)
    for (int j = 0; j < cells; ++j)
      for (int a = 0; a < 5; ++a)
        for (int b = 0; b < 5; ++b)
        {
          const double du = 0.75 / cells, dv = 1.0 / cells;
          const double u = 0.25 + (i + 0.5 + 0.5 * xg[a]) * du, v = (j + 0.5 + 0.5 * xg[b]) * dv;
          exact += wg[a] * wg[b] * 0.25 * du * dv * patch.normal(u, v).norm();
        }
  EXPECT_NEAR(stats.area, exact, 0.005 * exact);
  expectTargets(stats);
  EXPECT_NEAR(stats.medianSizeRatio, 1.0, 0.2) << stats.summary();
}

TEST(FaceMesher, VeryThinFace)
{
  // A strip thinner than the element size: one layer of triangles between the long sides.
  Plane plane;
  UniformSizeField size(0.05);
  NodeRegistry ids;
  const std::vector<BoundaryLoop> loops{ polygonLoop(
    plane, size, ids, { V2(0, 0), V2(1, 0), V2(1, 0.01), V2(0, 0.01) }) };
  FaceMesh mesh;
  const MeshStatistics stats = meshAndCheck("thin strip", plane, size, loops, &mesh);
  EXPECT_NEAR(stats.area, 0.01, 1e-12);
  EXPECT_EQ(mesh.interiorNodeCount(), 0u);
}

TEST(FaceMesher, VeryUnevenBoundarySpacing)
{
  // The bottom edge is ten times finer than the others and the size field: the mesh must
  // grade from the fine edge into the coarse interior.
  Plane plane;
  UniformSizeField coarse(0.1), fine(0.01);
  NodeRegistry ids;
  BoundaryLoop loop;
  appendSegment(loop, plane, fine, ids, V2(0, 0), V2(1, 0));
  appendSegment(loop, plane, coarse, ids, V2(1, 0), V2(1, 1));
  appendSegment(loop, plane, coarse, ids, V2(1, 1), V2(0, 1));
  appendSegment(loop, plane, coarse, ids, V2(0, 1), V2(0, 0));
  const std::vector<BoundaryLoop> loops{ loop };
  FaceMesh mesh;
  const MeshStatistics stats = meshAndCheck("uneven boundary", plane, coarse, loops, &mesh);
  EXPECT_NEAR(stats.area, 1.0, 1e-9);
  expectQuality(stats, 0.98, 5.0, 0.93);
  // Angles below 15 degrees only where a 0.1 segment meets the 0.01 ones, at (0,0) and (1,0).
  for (const auto& t : mesh.triangles)
  {
    const Eigen::Vector3d& a = mesh.nodes[static_cast<std::size_t>(t[0])].point;
    const Eigen::Vector3d& b = mesh.nodes[static_cast<std::size_t>(t[1])].point;
    const Eigen::Vector3d& c = mesh.nodes[static_cast<std::size_t>(t[2])].point;
    if (minimumAngleDegrees(a, b, c) >= 15)
      continue;
    const Eigen::Vector3d centroid = (a + b + c) / 3;
    const double corner = std::min(centroid.norm(), (centroid - Eigen::Vector3d(1, 0, 0)).norm());
    EXPECT_LT(corner, 0.15) << "small angle away from the spacing jump at " << centroid.transpose();
  }
}

TEST(FaceMesher, SelfCrossingLoopIsRejected)
{
  Plane plane;
  UniformSizeField size(0.1);
  NodeRegistry ids;
  // A bow tie: the two diagonals cross at (0.5, 0.5).
  const std::vector<BoundaryLoop> loops{ polygonLoop(
    plane, size, ids, { V2(0, 0), V2(1, 1), V2(1, 0), V2(0, 1) }) };
  const FaceMesh mesh = meshFace(plane, size, loops);
  EXPECT_EQ(mesh.status, FaceMeshStatus::InvalidInput);
  EXPECT_NE(mesh.message.find("cross"), std::string::npos) << mesh.message;
  EXPECT_TRUE(mesh.triangles.empty());
}

TEST(FaceMesher, OtherInvalidInputsAreRejected)
{
  Plane plane;
  UniformSizeField size(0.1);
  NodeRegistry ids;
  const BoundaryLoop square =
    polygonLoop(plane, size, ids, { V2(0, 0), V2(1, 0), V2(1, 1), V2(0, 1) });
  // A hole outside the outer loop.
  const BoundaryLoop outside = circleLoop(plane, size, ids, V2(3, 3), 0.2);
  EXPECT_EQ(meshFace(plane, size, { square, outside }).status, FaceMeshStatus::InvalidInput);
  // Too few nodes.
  EXPECT_EQ(meshFace(plane, size, { BoundaryLoop{ { V2(0, 0), 0 }, { V2(1, 0), 1 } } }).status,
            FaceMeshStatus::InvalidInput);
  // A node repeated inside the loop (the loop touches itself).
  BoundaryLoop touching = square;
  touching.insert(touching.begin() + 5, touching[2]);
  EXPECT_EQ(meshFace(plane, size, { touching }).status, FaceMeshStatus::InvalidInput);
  // No loops at all.
  EXPECT_EQ(meshFace(plane, size, {}).status, FaceMeshStatus::InvalidInput);
}

TEST(FaceMesher, ReversedOuterLoopIsFixed)
{
  Plane plane;
  UniformSizeField size(0.1);
  NodeRegistry ids;
  BoundaryLoop loop = polygonLoop(plane, size, ids, { V2(0, 0), V2(1, 0), V2(1, 1), V2(0, 1) });
  std::reverse(loop.begin(), loop.end());
  const std::vector<BoundaryLoop> loops{ loop };
  const MeshStatistics stats = meshAndCheck("reversed square", plane, size, loops);
  EXPECT_NEAR(stats.area, 1.0, 1e-9);
}

TEST(FaceMesher, MidsideNodesAreSharedAndOnTheSurface)
{
  // A whole sphere: seams and poles make uv copies of nodes, which must share mid-side nodes.
  Sphere sphere(2.0);
  UniformSizeField size(0.3);
  NodeRegistry ids;
  BoundaryLoop loop;
  appendSegment(loop, sphere, size, ids, V2(0, -M_PI / 2), V2(2 * M_PI, -M_PI / 2));
  appendSegment(loop, sphere, size, ids, V2(2 * M_PI, -M_PI / 2), V2(2 * M_PI, M_PI / 2));
  appendSegment(loop, sphere, size, ids, V2(2 * M_PI, M_PI / 2), V2(0, M_PI / 2));
  appendSegment(loop, sphere, size, ids, V2(0, M_PI / 2), V2(0, -M_PI / 2));
  const FaceMesh mesh = meshFace(sphere, size, { loop });
  ASSERT_EQ(mesh.status, FaceMeshStatus::Ok) << mesh.message;
  for (MidsideRule rule : { MidsideRule::UvSegment, MidsideRule::ClosestToChord })
  {
    const FaceMidsideNodes mid = computeMidsideNodes(sphere, mesh, rule);
    ASSERT_EQ(mid.triangleNodes.size(), mesh.triangles.size());
    double worstOffset = 0; // distance to the chord midpoint relative to the edge length
    // A closed triangulated surface has 3F/2 edges.
    EXPECT_EQ(mid.nodes.size(), 3 * mesh.triangles.size() / 2);
    std::vector<int> uses(mid.nodes.size(), 0);
    std::size_t interior = 0;
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
      for (int k = 0; k < 3; ++k)
      {
        const int e = mid.triangleNodes[t][static_cast<std::size_t>(k)];
        ++uses[static_cast<std::size_t>(e)];
        const MidsideNode& m = mid.nodes[static_cast<std::size_t>(e)];
        const Eigen::Vector3d& a =
          mesh.nodes[static_cast<std::size_t>(mesh.triangles[t][static_cast<std::size_t>(k)])]
            .point;
        const Eigen::Vector3d& b = mesh
                                     .nodes[static_cast<std::size_t>(
                                       mesh.triangles[t][static_cast<std::size_t>((k + 1) % 3)])]
                                     .point;
        EXPECT_NEAR(m.point.norm(), 2.0, 1e-12);
        if (mid.onBoundary[static_cast<std::size_t>(e)])
          continue;
        ++interior;
        const double length = (a - b).norm();
        EXPECT_NEAR((m.point - a).norm(), (m.point - b).norm(), 1e-7 * length);
        const double offset = (m.point - 0.5 * (a + b)).norm();
        worstOffset = std::max(worstOffset, offset / length);
        // The projection of the chord midpoint onto the sphere: exactly the sagitta.
        if (rule == MidsideRule::ClosestToChord)
        {
          EXPECT_NEAR(offset, 2.0 - std::sqrt(4.0 - 0.25 * length * length), 1e-7 * length);
        }
      }
    for (int u : uses)
      EXPECT_EQ(u, 2); // every edge of the closed sphere is shared by two triangles
    EXPECT_GT(interior, 100u);
    std::cout << "[midside] rule " << static_cast<int>(rule) << ": largest offset from the chord "
              << "midpoint / edge length " << worstOffset << std::endl;
    // The uv-segment rule bends edges that run along a latitude near a pole (the node stays on the
    // latitude circle); the projection keeps every edge at its sagitta, a few percent here.
    EXPECT_LT(worstOffset, rule == MidsideRule::ClosestToChord ? 0.04 : 0.3);
  }
}

} // namespace
} // namespace afm::test

namespace afm::test
{
namespace
{
TEST(FaceMesher, CurvatureSizedTorus)
{
  // Element size 1 everywhere, refined by curvature: 16 elements per 2 pi radians, so edges of
  // about 2 pi 0.5 / 16 = 0.196 where the minor radius 0.5 dominates.
  Torus torus(2.0, 0.5);
  SizeParameters parameters;
  parameters.elementSize = 1.0;
  parameters.curvatureElements = 16;
  parameters.growthRate = 1.3;
  GradedSizeField size(parameters);
  size.addSurfaceCurvature(torus, 0, 2 * M_PI, 0, 2 * M_PI, 32);
  NodeRegistry ids;
  const std::vector<BoundaryLoop> loops{ polygonLoop(torus,
                                                     size,
                                                     ids,
                                                     { Eigen::Vector2d(0, 0),
                                                       Eigen::Vector2d(2 * M_PI, 0),
                                                       Eigen::Vector2d(2 * M_PI, 2 * M_PI),
                                                       Eigen::Vector2d(0, 2 * M_PI) }) };
  FaceMesh mesh;
  const MeshStatistics stats = meshAndCheck("curvature torus", torus, size, loops, &mesh);
  expectTargets(stats);
  EXPECT_NEAR(stats.medianSizeRatio, 1.0, 0.2) << stats.summary();
  EXPECT_GT(stats.sizeRatioP05, 0.6) << stats.summary();
  EXPECT_LT(stats.sizeRatioP95, 1.4) << stats.summary();
  const double exact = 4 * M_PI * M_PI * 2.0 * 0.5;
  EXPECT_NEAR(stats.area, exact, 0.01 * exact);
  // The curvature limit holds at the 32 x 32 samples and grows by at most (growth - 1) times
  // the distance to the nearest sample, at most half a sample cell's diagonal.
  const double cellDiagonal = std::hypot(2 * M_PI * 2.5 / 32, 2 * M_PI * 0.5 / 32);
  const double bound = 2 * M_PI * 0.5 / 16 + 0.3 * 0.5 * cellDiagonal;
  for (const FaceMeshNode& n : mesh.nodes)
    EXPECT_LE(size.size(n.point), bound + 1e-9);
  EXPECT_LT(stats.triangles, 3000u);
  EXPECT_GT(stats.triangles, 1000u); // elementSize 1 alone would give about 130
}

TEST(FaceMesher, PatchAcrossThePeriodBoundary)
{
  // A cylinder patch whose uv range runs past u = 2 pi (as pcurves of such faces do).
  Cylinder cylinder(1.5);
  UniformSizeField size(0.1);
  NodeRegistry ids;
  const double u0 = 5.0, u1 = 2 * M_PI + 1.0;
  const std::vector<BoundaryLoop> loops{ polygonLoop(cylinder,
                                                     size,
                                                     ids,
                                                     { Eigen::Vector2d(u0, 0),
                                                       Eigen::Vector2d(u1, 0),
                                                       Eigen::Vector2d(u1, 1),
                                                       Eigen::Vector2d(u0, 1) }) };
  const MeshStatistics stats = meshAndCheck("cylinder across period", cylinder, size, loops);
  const double exact = 1.5 * (u1 - u0) * 1.0;
  EXPECT_NEAR(stats.area, exact, 0.005 * exact);
  expectTargets(stats);
}

TEST(FaceMesher, TubeThinnerThanTheElementSize)
{
  // Circumference 2.5 h: the mesher refines across the seam (about 3.5 elements around) rather
  // than leave a tube without interior nodes.
  Cylinder cylinder(0.02);
  UniformSizeField size(0.05);
  NodeRegistry ids;
  BoundaryLoop loop;
  appendEdge(
    loop, cylinder, size, ids, [](double t) { return Eigen::Vector2d(2 * M_PI * t, 0); }, 3);
  appendSegment(
    loop, cylinder, size, ids, Eigen::Vector2d(2 * M_PI, 0), Eigen::Vector2d(2 * M_PI, 1));
  appendEdge(
    loop, cylinder, size, ids, [](double t) { return Eigen::Vector2d(2 * M_PI * (1 - t), 1); }, 3);
  appendSegment(loop, cylinder, size, ids, Eigen::Vector2d(0, 1), Eigen::Vector2d(0, 0));
  FaceMesh mesh;
  const MeshStatistics stats = meshAndCheck("thin tube", cylinder, size, { loop }, &mesh);
  // Below the usual targets: at 3.5 elements around, the best-shaped triangles in 3D wrap round
  // the tube (a corner and an edge midpoint over 90 degrees off their normal), cutting through
  // it; those are refused.
  expectQuality(stats, 0.95, 20.0, 0.85);
  for (const auto& t : mesh.triangles)
  {
    const FaceMeshNode* corners[3] = { &mesh.nodes[static_cast<std::size_t>(t[0])],
                                       &mesh.nodes[static_cast<std::size_t>(t[1])],
                                       &mesh.nodes[static_cast<std::size_t>(t[2])] };
    const Eigen::Vector3d normal = (corners[1]->point - corners[0]->point)
                                     .cross(corners[2]->point - corners[0]->point)
                                     .normalized();
    auto cosine = [&](const Eigen::Vector2d& uv)
    {
      const SurfaceDerivatives d = cylinder.derivatives(uv.x(), uv.y());
      return normal.dot(d.su.cross(d.sv).normalized());
    };
    double corner = 1, midpoint = 1;
    for (int k = 0; k < 3; ++k)
    {
      corner = std::min(corner, cosine(corners[k]->uv));
      midpoint = std::min(midpoint, cosine(0.5 * (corners[k]->uv + corners[(k + 1) % 3]->uv)));
    }
    EXPECT_TRUE(corner > 0.35 || midpoint > 0.35)
      << "a triangle wraps round the tube at uv " << corners[0]->uv.transpose() << " (corner "
      << corner << ", edge midpoint " << midpoint << ")";
  }
  EXPECT_GT(mesh.interiorNodeCount(), 20u);
  // The triangulated tube has a triangular cross-section at the ends: area below the cylinder's.
  EXPECT_GT(stats.area, 0.8 * 2 * M_PI * 0.02);
  EXPECT_LT(stats.area, 2 * M_PI * 0.02);
}

TEST(FaceMesher, NeverEvaluatesOutsideTheParameterRange)
{
  // The face fills the whole parameter rectangle, so any step outside would be caught.
  WarpedPatch patch;
  const DomainCheckingSurface checked(patch, 0.25, 1.0, 0.0, 1.0);
  UniformSizeField size(0.05);
  NodeRegistry ids;
  const std::vector<BoundaryLoop> loops{ polygonLoop(
    checked, size, ids, { V2(0.25, 0), V2(1, 0), V2(1, 1), V2(0.25, 1) }) };
  const FaceMesh mesh = meshFace(checked, size, loops);
  expectValidMesh(mesh, checked, loops);
  computeMidsideNodes(checked, mesh, MidsideRule::ClosestToChord);
  EXPECT_EQ(checked.outside(), 0);
}

TEST(FaceMeshChecker, DetectsDefects)
{
  // The checker every face test relies on must catch a flipped, a missing and an overlapping
  // triangle.
  Plane plane;
  UniformSizeField size(0.2);
  NodeRegistry ids;
  const std::vector<BoundaryLoop> loops{ polygonLoop(
    plane, size, ids, { V2(0, 0), V2(1, 0), V2(1, 1), V2(0, 1) }) };
  const FaceMesh good = meshFace(plane, size, loops);
  expectValidMesh(good, plane, loops);
  FaceMesh flipped = good;
  std::swap(flipped.triangles[3][0], flipped.triangles[3][1]);
  // Runs the checker with its failures intercepted; counts those mentioning `what`.
  auto failures = [&](const FaceMesh& mesh, const std::string& what)
  {
    ::testing::TestPartResultArray results;
    {
      ::testing::ScopedFakeTestPartResultReporter reporter(
        ::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &results);
      expectValidMesh(mesh, plane, loops);
    }
    int count = 0;
    for (int i = 0; i < results.size(); ++i)
      count += std::string(results.GetTestPartResult(i).message()).find(what) != std::string::npos;
    return count;
  };
  EXPECT_GT(failures(flipped, "counter-clockwise"), 0);
  FaceMesh missing = good;
  missing.triangles.pop_back();
  missing.onBoundary.pop_back();
  EXPECT_GT(failures(missing, "non-conforming"), 0);
  FaceMesh doubled = good;
  doubled.triangles.push_back(good.triangles[5]);
  doubled.onBoundary.push_back(good.onBoundary[5]);
  EXPECT_GT(failures(doubled, "overlapping"), 0);
  EXPECT_EQ(failures(good, ""), 0);
}

TEST(FaceMesher, CoarseSeamStillConforms)
{
  // A cylinder whose circles have only two segments each: still a conforming tube.
  Cylinder cylinder(1.0);
  UniformSizeField size(0.2);
  const BoundaryLoop loop{ { Eigen::Vector2d(0, 0), 0 },        { Eigen::Vector2d(M_PI, 0), 1 },
                           { Eigen::Vector2d(2 * M_PI, 0), 0 }, { Eigen::Vector2d(2 * M_PI, 1), 2 },
                           { Eigen::Vector2d(M_PI, 1), 3 },     { Eigen::Vector2d(0, 1), 2 } };
  const FaceMesh mesh = meshFace(cylinder, size, { loop });
  expectValidMesh(mesh, cylinder, { loop });
}

TEST(FaceMesher, SingleSegmentClosedEdgeIsRejected)
{
  // A closed circle given as one segment (both ends one node) is not a degenerate edge: the
  // surface between its ends is a whole circle. The caller must use minSegments = 3.
  Cylinder cylinder(1.0);
  UniformSizeField size(0.2);
  const BoundaryLoop loop{ { Eigen::Vector2d(0, 0), 0 },
                           { Eigen::Vector2d(2 * M_PI, 0), 0 },
                           { Eigen::Vector2d(2 * M_PI, 1), 1 },
                           { Eigen::Vector2d(0, 1), 1 } };
  const FaceMesh mesh = meshFace(cylinder, size, { loop });
  EXPECT_EQ(mesh.status, FaceMeshStatus::InvalidInput);
  EXPECT_NE(mesh.message.find("three segments"), std::string::npos) << mesh.message;
}

// A circle smaller than its vertex's tolerance (sewing merged its ends: occt__bug22566's sphere
// faces cut 0.011 from the pole, sewn at 0.108) is one node with that tolerance: the face meshes
// like one with a pole there. Without the tolerance it is a closed edge of one segment.
TEST(FaceMesher, EdgeWithinItsVertexToleranceIsOneNode)
{
  Sphere sphere(1.0);
  UniformSizeField size(0.15);
  const double top = M_PI / 2 - 0.001; // a circle of radius 0.001 around the north pole
  for (const double tolerance : { 0.003, 0.0 })
  {
    NodeRegistry ids;
    BoundaryLoop loop;
    appendSegment(loop, sphere, size, ids, V2(0, 0), V2(2 * M_PI, 0)); // the equator
    appendSegment(loop, sphere, size, ids, V2(2 * M_PI, 0), V2(2 * M_PI, top));
    const std::size_t small = loop.size();
    appendSegment(loop, sphere, size, ids, V2(2 * M_PI, top), V2(0, top));
    ASSERT_EQ(loop.size(), small + 1); // one node for the whole small circle
    loop[small].tolerance = tolerance;
    appendSegment(loop, sphere, size, ids, V2(0, top), V2(0, 0));
    const std::vector<BoundaryLoop> loops{ loop };
    if (tolerance > 0)
    {
      const MeshStatistics stats = meshAndCheck("sphere cap within tolerance", sphere, size, loops);
      EXPECT_NEAR(stats.area, 2 * M_PI, 0.01 * 2 * M_PI);
    }
    else
    {
      const FaceMesh mesh = meshFace(sphere, size, loops);
      EXPECT_EQ(mesh.status, FaceMeshStatus::InvalidInput);
      EXPECT_NE(mesh.message.find("three segments"), std::string::npos) << mesh.message;
    }
  }
}

} // namespace
} // namespace afm::test
