#include "Intersections.h"
#include "Predicates.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

using afm::segmentIntersectsTriangle;
using afm::Triangle;
using afm::trianglesConflict;
using afm::trianglesIntersect;
using Eigen::Vector3d;

namespace
{
const Triangle unitTriangle{ Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0) };
const double ulp = std::ldexp(1.0, -52);
} // namespace

TEST(SegmentTriangle, CrossingTouchingAndMissing)
{
  EXPECT_TRUE(
    segmentIntersectsTriangle(Vector3d(0.2, 0.2, -1), Vector3d(0.2, 0.2, 1), unitTriangle));
  EXPECT_FALSE(
    segmentIntersectsTriangle(Vector3d(0.2, 0.2, 0.1), Vector3d(0.2, 0.2, 1), unitTriangle));
  // Through an edge and through a vertex: closed triangle, so they meet.
  EXPECT_TRUE(segmentIntersectsTriangle(Vector3d(0.5, 0, -1), Vector3d(0.5, 0, 1), unitTriangle));
  EXPECT_TRUE(segmentIntersectsTriangle(Vector3d(1, 0, -1), Vector3d(1, 0, 1), unitTriangle));
  // One ulp outside the hypotenuse x + y = 1.
  EXPECT_FALSE(segmentIntersectsTriangle(
    Vector3d(0.5, 0.5 + ulp, -1), Vector3d(0.5, 0.5 + ulp, 1), unitTriangle));
  EXPECT_TRUE(segmentIntersectsTriangle(
    Vector3d(0.5, 0.5 - ulp, -1), Vector3d(0.5, 0.5 - ulp, 1), unitTriangle));
  // Endpoint exactly on the plane, inside; and one ulp above the plane.
  EXPECT_TRUE(
    segmentIntersectsTriangle(Vector3d(0.2, 0.2, 0), Vector3d(0.2, 0.2, 1), unitTriangle));
  EXPECT_FALSE(segmentIntersectsTriangle(
    Vector3d(0.2, 0.2, std::ldexp(1.0, -1074)), Vector3d(0.2, 0.2, 1), unitTriangle));
}

TEST(SegmentTriangle, CoplanarCases)
{
  EXPECT_TRUE(segmentIntersectsTriangle(Vector3d(-1, 0.25, 0), Vector3d(2, 0.25, 0), unitTriangle));
  EXPECT_TRUE(
    segmentIntersectsTriangle(Vector3d(0.1, 0.1, 0), Vector3d(0.2, 0.1, 0), unitTriangle));
  EXPECT_FALSE(
    segmentIntersectsTriangle(Vector3d(-1, -0.1, 0), Vector3d(2, -0.1, 0), unitTriangle));
  // Collinear with an edge, overlapping it.
  EXPECT_TRUE(segmentIntersectsTriangle(Vector3d(-1, 0, 0), Vector3d(0.5, 0, 0), unitTriangle));
  // Collinear with an edge's line but beyond it.
  EXPECT_FALSE(segmentIntersectsTriangle(Vector3d(1.5, 0, 0), Vector3d(2, 0, 0), unitTriangle));
  // Touching a vertex from outside, on the same line as no edge.
  EXPECT_TRUE(segmentIntersectsTriangle(Vector3d(1, 0, 0), Vector3d(2, 1, 0), unitTriangle));
  // Segment on an edge's line that ends where another segment's line would cross (regression).
  EXPECT_FALSE(segmentIntersectsTriangle(Vector3d(1.5, -0.5, 0), Vector3d(3, -2, 0), unitTriangle));
}

TEST(TriangleTriangle, GeneralPosition)
{
  const Triangle piercing{ Vector3d(0.2, 0.2, -1), Vector3d(0.3, 0.2, 1), Vector3d(-1, -1, 0.5) };
  EXPECT_TRUE(trianglesIntersect(unitTriangle, piercing));
  const Triangle above{ Vector3d(0, 0, 1), Vector3d(1, 0, 1), Vector3d(0, 1, 1) };
  EXPECT_FALSE(trianglesIntersect(unitTriangle, above));
  const Triangle inside{ Vector3d(0.1, 0.1, 0), Vector3d(0.2, 0.1, 0), Vector3d(0.1, 0.2, 0) };
  EXPECT_TRUE(trianglesIntersect(unitTriangle, inside)); // coplanar containment
}

TEST(TriangleConflict, SharedEdge)
{
  const std::array<int, 3> ids1{ 0, 1, 2 };
  const Triangle folded{ Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0.5, 0.5, 0) };
  const Triangle unfolded{ Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0.5, -0.5, 0) };
  const Triangle raised{ Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0.5, 0.5, 1e-300) };
  EXPECT_TRUE(trianglesConflict(unitTriangle, ids1, folded, { 0, 1, 3 }));
  EXPECT_FALSE(trianglesConflict(unitTriangle, ids1, unfolded, { 0, 1, 3 }));
  EXPECT_FALSE(trianglesConflict(unitTriangle, ids1, raised, { 0, 1, 3 }));
  EXPECT_TRUE(trianglesConflict(unitTriangle, ids1, unitTriangle, { 2, 1, 0 }));
}

TEST(TriangleConflict, SharedVertex)
{
  const std::array<int, 3> ids1{ 0, 1, 2 };
  // Shares vertex 0 and cuts through the triangle along a line from it.
  const Triangle cutting{ Vector3d(0, 0, 0), Vector3d(0.5, 0.5, -1), Vector3d(0.5, 0.5, 1) };
  EXPECT_TRUE(trianglesConflict(unitTriangle, ids1, cutting, { 0, 3, 4 }));
  // Shares vertex 0 and leaves immediately.
  const Triangle away{ Vector3d(0, 0, 0), Vector3d(-1, 0, 1), Vector3d(0, -1, 1) };
  EXPECT_FALSE(trianglesConflict(unitTriangle, ids1, away, { 0, 3, 4 }));
  // Coplanar, sharing vertex 1, sectors overlapping.
  const Triangle overlapping{ Vector3d(1, 0, 0), Vector3d(-1, 0.1, 0), Vector3d(-1, 0.2, 0) };
  EXPECT_TRUE(trianglesConflict(unitTriangle, ids1, overlapping, { 1, 3, 4 }));
  // Coplanar, sharing vertex 1, sectors disjoint.
  const Triangle beside{ Vector3d(1, 0, 0), Vector3d(2, 0, 0), Vector3d(2, -1, 0) };
  EXPECT_FALSE(trianglesConflict(unitTriangle, ids1, beside, { 1, 3, 4 }));
  // Coplanar, sharing vertex 0, collinear along an edge (overlap on a segment).
  const Triangle alongEdge{ Vector3d(0, 0, 0), Vector3d(0.5, 0, 0), Vector3d(0.5, -1, 0) };
  EXPECT_TRUE(trianglesConflict(unitTriangle, ids1, alongEdge, { 0, 3, 4 }));
}

namespace
{
// trianglesConflict from the 3D tests alone (what it does when the projections cannot prove
// the pair apart): the reference for its 2D shortcut.
bool conflictIn3d(const Triangle& t1,
                  const std::array<int, 3>& ids1,
                  const Triangle& t2,
                  const std::array<int, 3>& ids2)
{
  int shared = 0, s1[3], s2[3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      if (ids1[i] == ids2[j])
      {
        s1[shared] = i;
        s2[shared++] = j;
      }
  if (shared == 0)
    return trianglesIntersect(t1, t2);
  if (shared == 3)
    return true;
  if (shared == 1)
    return segmentIntersectsTriangle(t1[(s1[0] + 1) % 3], t1[(s1[0] + 2) % 3], t2) ||
           segmentIntersectsTriangle(t2[(s2[0] + 1) % 3], t2[(s2[0] + 2) % 3], t1);
  const int apex1 = 3 - s1[0] - s1[1], apex2 = 3 - s2[0] - s2[1];
  const Vector3d &u = t1[s1[0]], &v = t1[s1[1]];
  if (afm::orient3d(u, v, t1[apex1], t2[apex2]) != 0)
    return false;
  const int axis = afm::dominantAxis(t1);
  return afm::orient2dProjected(u, v, t1[apex1], axis) *
           afm::orient2dProjected(u, v, t2[apex2], axis) >=
         0;
}
} // namespace

TEST(TriangleConflict, ProjectionShortcutAgreesWith3dTests)
{
  // Pairs from a small grid of points (many coplanar, collinear and touching configurations, in
  // an axis plane and in a tilted plane, exactly and up to rounding) and in general position,
  // sharing 0, 1 or 2 vertices.
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> coordinate(0, 4), share(0, 2), kind(0, 2);
  std::uniform_real_distribution<double> noise(-1, 1);
  int conflicts = 0, checked = 0;
  for (int trial = 0; trial < 300000; ++trial)
  {
    const int k = kind(rng);
    auto point = [&]()
    {
      const double x = coordinate(rng), y = coordinate(rng);
      if (k == 0)
        return Vector3d(x, y, 0);
      if (k == 1)
        return Vector3d(x, y, 0.3 * x + 0.7 * y); // tilted plane, rounded
      return Vector3d(x, y, coordinate(rng) + 0.1 * noise(rng));
    };
    std::array<Vector3d, 6> p;
    for (Vector3d& q : p)
      q = point();
    std::array<int, 3> ids1{ 0, 1, 2 }, ids2{ 3, 4, 5 };
    const int shared = share(rng);
    for (int i = 0; i < shared; ++i)
    {
      ids2[static_cast<std::size_t>(i)] = ids1[static_cast<std::size_t>(i)];
      p[static_cast<std::size_t>(3 + i)] = p[static_cast<std::size_t>(i)];
    }
    std::shuffle(ids2.begin(), ids2.end(), rng);
    const Triangle t1{ p[0], p[1], p[2] };
    const Triangle t2{ p[static_cast<std::size_t>(ids2[0])],
                       p[static_cast<std::size_t>(ids2[1])],
                       p[static_cast<std::size_t>(ids2[2])] };
    // Degenerate triangles are outside the contract.
    if (afm::orient3d(t1[0], t1[1], t1[2], t1[0] + (t1[1] - t1[0]).cross(t1[2] - t1[0])) == 0 ||
        afm::orient3d(t2[0], t2[1], t2[2], t2[0] + (t2[1] - t2[0]).cross(t2[2] - t2[0])) == 0)
      continue;
    const bool expected = conflictIn3d(t1, ids1, t2, ids2);
    ASSERT_EQ(trianglesConflict(t1, ids1, t2, ids2), expected) << "trial " << trial;
    conflicts += expected ? 1 : 0;
    ++checked;
  }
  EXPECT_GT(checked, 100000);
  EXPECT_GT(conflicts, 10000);
  EXPECT_GT(checked - conflicts, 10000);
}

TEST(PointInTetrahedron, InsideOnBoundaryOutside)
{
  const Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0), d(0, 0, 1);
  EXPECT_TRUE(afm::pointInTetrahedron(Vector3d(0.1, 0.1, 0.1), a, b, c, d));
  EXPECT_TRUE(afm::pointInTetrahedron(Vector3d(0.1, 0.1, 0), a, b, c, d));
  EXPECT_FALSE(afm::pointInTetrahedron(Vector3d(0.1, 0.1, -ulp * 1e-3), a, b, c, d));
  EXPECT_FALSE(afm::pointInTetrahedron(Vector3d(1, 1, 1), a, b, c, d));
}
