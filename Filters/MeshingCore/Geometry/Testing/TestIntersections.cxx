#include "Intersections.h"

#include <gtest/gtest.h>

#include <cmath>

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

TEST(PointInTetrahedron, InsideOnBoundaryOutside)
{
  const Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0), d(0, 0, 1);
  EXPECT_TRUE(afm::pointInTetrahedron(Vector3d(0.1, 0.1, 0.1), a, b, c, d));
  EXPECT_TRUE(afm::pointInTetrahedron(Vector3d(0.1, 0.1, 0), a, b, c, d));
  EXPECT_FALSE(afm::pointInTetrahedron(Vector3d(0.1, 0.1, -ulp * 1e-3), a, b, c, d));
  EXPECT_FALSE(afm::pointInTetrahedron(Vector3d(1, 1, 1), a, b, c, d));
}
