// Randomized faces: every valid input meshes validly, every overlapping input is rejected, and
// nothing hangs or crashes.
#include "FaceMesher.h"
#include "FaceTestSupport.h"
#include "TestSurfaces.h"
#include "TriangleQuality.h"

#include <gtest/gtest.h>
#include <iostream>
#include <random>

namespace afm::test
{
namespace
{
using V2 = Eigen::Vector2d;

struct RandomFace
{
  std::vector<V2> outer;                    // star-shaped polygon around the origin
  std::vector<std::pair<V2, double>> holes; // circles strictly inside, apart from each other
  double exactArea = 0;
};

// Distance from p to the polygon's boundary.
double boundaryDistance(const std::vector<V2>& polygon, const V2& p)
{
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < polygon.size(); ++i)
  {
    const V2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
    const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
    d = std::min(d, (a + t * (b - a) - p).norm());
  }
  return d;
}

RandomFace randomFace(std::mt19937& random, double margin)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  RandomFace face;
  const int corners = 4 + static_cast<int>(unit(random) * 9);
  for (int i = 0; i < corners; ++i)
  {
    const double angle = 2 * M_PI * (i + 0.8 * unit(random)) / corners;
    const double radius = 0.5 + 0.5 * unit(random);
    face.outer.push_back(radius * V2(std::cos(angle), std::sin(angle)));
  }
  double area = 0;
  for (std::size_t i = 0; i < face.outer.size(); ++i)
  {
    const V2 a = face.outer[i], b = face.outer[(i + 1) % face.outer.size()];
    area += 0.5 * (a.x() * b.y() - a.y() * b.x());
  }
  const int holes = static_cast<int>(unit(random) * 4);
  for (int attempt = 0; attempt < 200 && static_cast<int>(face.holes.size()) < holes; ++attempt)
  {
    const V2 c(unit(random) - 0.5, unit(random) - 0.5);
    const double r = 0.05 + 0.15 * unit(random);
    bool fits = boundaryDistance(face.outer, c) > r + margin && face.outer.size() > 0;
    // Inside the star polygon: the ray from the origin crosses no edge before c (checked via
    // the winding of the polygon around c).
    double winding = 0;
    for (std::size_t i = 0; i < face.outer.size(); ++i)
    {
      const V2 a = face.outer[i] - c, b = face.outer[(i + 1) % face.outer.size()] - c;
      winding += std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
    }
    fits = fits && std::abs(winding) > M_PI;
    for (const auto& [other, otherRadius] : face.holes)
      fits = fits && (other - c).norm() > r + otherRadius + margin;
    if (fits)
    {
      face.holes.push_back({ c, r });
      area -= M_PI * r * r;
    }
  }
  face.exactArea = area;
  return face;
}

TEST(FaceMesherRandom, ValidFacesMeshValidly)
{
  std::mt19937 random(2024u);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Plane plane;
  double worstMean = 1;
  for (int trial = 0; trial < 150; ++trial)
  {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const double h = 0.03 + 0.1 * unit(random);
    // Boundary spacing from its own size, up to 3x finer or coarser than the interior size.
    const double hBoundary = h * std::exp(std::log(3.0) * (2 * unit(random) - 1));
    // Gaps between holes and the outer boundary down to half an element.
    const RandomFace face = randomFace(random, 0.5 * std::max(h, hBoundary));
    UniformSizeField size(h), boundarySize(hBoundary);
    NodeRegistry ids;
    std::vector<BoundaryLoop> loops{ polygonLoop(plane, boundarySize, ids, face.outer) };
    for (const auto& [c, r] : face.holes)
      loops.push_back(circleLoop(plane, boundarySize, ids, c, r));
    const FaceMesh mesh = meshFace(plane, size, loops);
    expectValidMesh(mesh, plane, loops);
    if (mesh.status != FaceMeshStatus::Ok)
      continue;
    const MeshStatistics stats = measure(mesh, size);
    // The exact area of the polygonal domain (holes are polygons, given counter-clockwise).
    double polygonArea = 0;
    for (std::size_t l = 0; l < loops.size(); ++l)
    {
      double a = 0;
      for (std::size_t i = 0; i < loops[l].size(); ++i)
      {
        const V2& p = loops[l][i].uv;
        const V2& q = loops[l][(i + 1) % loops[l].size()].uv;
        a += 0.5 * (p.x() * q.y() - p.y() * q.x());
      }
      polygonArea += l == 0 ? a : -a;
    }
    EXPECT_NEAR(stats.area, polygonArea, 1e-9) << stats.summary();
    // ...close to the area of the curved domain.
    EXPECT_NEAR(stats.area, face.exactArea, 0.1 * face.exactArea) << stats.summary();
    worstMean = std::min(worstMean, stats.meanRadiusRatio);
  }
  // Sharp random corners and boundaries up to 3x coarser than the size field cost some quality,
  // but not much on average.
  EXPECT_GT(worstMean, 0.82);
}

TEST(FaceMesherRandom, OverlappingHolesAreRejected)
{
  std::mt19937 random(7u);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Plane plane;
  UniformSizeField size(0.05);
  for (int trial = 0; trial < 20; ++trial)
  {
    SCOPED_TRACE("trial " + std::to_string(trial));
    NodeRegistry ids;
    std::vector<BoundaryLoop> loops{ polygonLoop(
      plane, size, ids, { V2(-1, -1), V2(1, -1), V2(1, 1), V2(-1, 1) }) };
    // Two holes whose circles overlap (centre distance below the sum of radii).
    const V2 c(unit(random) - 0.5, unit(random) - 0.5);
    const double r = 0.1 + 0.2 * unit(random);
    const double angle = 2 * M_PI * unit(random);
    const V2 c2 = c + (0.4 + 1.2 * unit(random)) * r * V2(std::cos(angle), std::sin(angle));
    loops.push_back(circleLoop(plane, size, ids, c, r));
    loops.push_back(circleLoop(plane, size, ids, c2, r));
    const FaceMesh mesh = meshFace(plane, size, loops);
    EXPECT_EQ(mesh.status, FaceMeshStatus::InvalidInput) << mesh.message;
    EXPECT_FALSE(mesh.message.empty());
  }
}

TEST(FaceMesherRandom, CurvedPatchesWithHoles)
{
  // Random holes on the sphere and the warped patch, where the metric is anisotropic.
  std::mt19937 random(99u);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Sphere sphere(1.0);
  WarpedPatch patch;
  for (int trial = 0; trial < 16; ++trial)
  {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const bool onSphere = trial % 2 == 0;
    const ParametricSurface& surface =
      onSphere ? static_cast<const ParametricSurface&>(sphere) : patch;
    const V2 lo = onSphere ? V2(0.3, -1.3) : V2(0.3, 0.05);
    const V2 hi = onSphere ? V2(5.5, 1.3) : V2(0.98, 0.95);
    UniformSizeField size(onSphere ? 0.12 : 0.05);
    NodeRegistry ids;
    std::vector<BoundaryLoop> loops{ polygonLoop(
      surface, size, ids, { lo, V2(hi.x(), lo.y()), hi, V2(lo.x(), hi.y()) }) };
    const V2 span = hi - lo;
    const V2 c =
      lo + V2((0.3 + 0.4 * unit(random)) * span.x(), (0.3 + 0.4 * unit(random)) * span.y());
    loops.push_back(circleLoop(
      surface, size, ids, c, (0.05 + 0.1 * unit(random)) * std::min(span.x(), span.y())));
    const FaceMesh mesh = meshFace(surface, size, loops);
    expectValidMesh(mesh, surface, loops);
    const MeshStatistics stats = measure(mesh, size);
    EXPECT_GE(stats.meanRadiusRatio, 0.9) << stats.summary();
    EXPECT_GE(stats.fractionAbove30, 0.97) << stats.summary();
  }
}

TEST(FaceMesherHard, NeedleCornersCombsAndTinyEdges)
{
  Plane plane;
  UniformSizeField size(0.1);
  struct Case
  {
    const char* name;
    std::vector<std::vector<V2>> polygons; // outer, then holes
  };
  std::vector<V2> comb{ V2(0, 0), V2(2, 0), V2(2, 1) };
  for (int k = 9; k >= 0; --k) // slots 0.1 wide and 0.8 deep, 0.1 apart
  {
    comb.push_back(V2(0.2 * k + 0.15, 1));
    comb.push_back(V2(0.2 * k + 0.15, 0.2));
    comb.push_back(V2(0.2 * k + 0.05, 0.2));
    comb.push_back(V2(0.2 * k + 0.05, 1));
  }
  comb.push_back(V2(0, 1));
  const std::vector<Case> cases{
    { "needle (5 degree corner)",
      { { V2(0, 0), V2(2, 0), V2(2 * std::cos(0.087), 2 * std::sin(0.087)) } } },
    { "comb", { comb } },
    { "tiny edge", { { V2(0, 0), V2(1, 0), V2(1, 1), V2(1e-6, 1), V2(0, 1) } } },
    { "hole nearly touching",
      { { V2(0, 0), V2(1, 0), V2(1, 1), V2(0, 1) },
        { V2(0.2, 0.2), V2(0.2, 0.8), V2(0.999, 0.8), V2(0.999, 0.2) } } },
    { "nearly collinear zigzag", { { V2(0, 0), V2(0.5, 1e-9), V2(1, 0), V2(1, 1), V2(0, 1) } } },
  };
  for (const Case& c : cases)
  {
    SCOPED_TRACE(c.name);
    NodeRegistry ids;
    std::vector<BoundaryLoop> loops;
    for (const auto& polygon : c.polygons)
      loops.push_back(polygonLoop(plane, size, ids, polygon));
    const FaceMesh mesh = meshFace(plane, size, loops);
    expectValidMesh(mesh, plane, loops);
    const MeshStatistics stats = measure(mesh, size);
    std::cout << "[quality] " << c.name << ": " << stats.summary() << std::endl;
    // Small angles only at the boundary: every triangle below 15 degrees has a boundary node.
    for (const auto& t : mesh.triangles)
    {
      const FaceMeshNode& a = mesh.nodes[static_cast<std::size_t>(t[0])];
      const FaceMeshNode& b = mesh.nodes[static_cast<std::size_t>(t[1])];
      const FaceMeshNode& d = mesh.nodes[static_cast<std::size_t>(t[2])];
      if (minimumAngleDegrees(a.point, b.point, d.point) < 15)
      {
        EXPECT_TRUE(a.boundaryId >= 0 || b.boundaryId >= 0 || d.boundaryId >= 0);
      }
    }
  }
}

} // namespace
} // namespace afm::test
