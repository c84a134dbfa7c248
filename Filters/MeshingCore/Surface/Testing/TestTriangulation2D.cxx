// Bowyer-Watson insertion on the parameter-plane triangulation, whatever the cavity test says.
#include "Triangulation2D.h"

#include <gtest/gtest.h>

namespace afm
{
namespace
{

// The unit square as a fan of four triangles around its centre (vertex 4).
Triangulation2D squareFan()
{
  Triangulation2D tri;
  for (const Eigen::Vector2d& p : { Eigen::Vector2d(0, 0),
                                    Eigen::Vector2d(1, 0),
                                    Eigen::Vector2d(1, 1),
                                    Eigen::Vector2d(0, 1),
                                    Eigen::Vector2d(0.5, 0.5) })
    tri.addPoint(p);
  for (int k = 0; k < 4; ++k)
    tri.addTriangle(k, (k + 1) % 4, 4);
  // Triangle k = (k, k+1, 4): edge 0 (k+1, 4) borders triangle k+1, edge 1 (4, k) triangle k-1.
  for (int k = 0; k < 4; ++k)
    tri.link(k, 0, (k + 1) % 4, false);
  return tri;
}

int trianglesOn(const Triangulation2D& tri, int vertex)
{
  int count = 0;
  for (int t = 0; t < tri.triangleCount(); ++t)
    count += tri.triangle(t).alive && tri.vertexIndex(t, vertex) >= 0 ? 1 : 0;
  return count;
}

} // namespace

// A metric circle test far from Delaunay can accept every triangle around a vertex. The cavity
// is then star-shaped from the new point, but filling it would drop the vertex from the mesh:
// the surface mesher's splits on a folded face boundary (rodpersky-pyIGES__nentity.igs) kept
// dropping their own previous point that way and never finished.
TEST(Triangulation2D, InsertionNeverDropsAVertex)
{
  Triangulation2D tri = squareFan();
  Triangulation2D::Insertion insertion;
  const bool inserted = tri.insert(
    { 0.5, 0.2 }, 0, [](int) { return true; }, insertion);
  for (int v = 0; v < tri.pointCount(); ++v)
    EXPECT_GT(trianglesOn(tri, v), 0) << "vertex " << v << " is in no triangle";
  double area = 0;
  for (int t = 0; t < tri.triangleCount(); ++t)
    if (tri.triangle(t).alive)
    {
      EXPECT_GT(tri.orientation(t), 0);
      area += 0.5 * tri.orientation(t);
      for (int i = 0; i < 3; ++i)
      {
        if (tri.triangle(t).nb[static_cast<std::size_t>(i)] >= 0)
        {
          EXPECT_GE(tri.mirrorEdge(t, i), 0) << "triangle " << t << " edge " << i;
        }
      }
    }
  EXPECT_NEAR(area, 1.0, 1e-12);
  // Refused, the triangulation is as it was.
  EXPECT_FALSE(inserted);
  EXPECT_EQ(tri.pointCount(), 5);
}

// The same insertion with a cavity that leaves the centre on its boundary goes through.
TEST(Triangulation2D, InsertionWithinTheFan)
{
  Triangulation2D tri = squareFan();
  Triangulation2D::Insertion insertion;
  ASSERT_TRUE(tri.insert(
    { 0.5, 0.2 }, 0, [](int t) { return t == 0; }, insertion));
  EXPECT_EQ(insertion.vertex, 5);
  EXPECT_EQ(insertion.created.size(), 3u);
  EXPECT_EQ(trianglesOn(tri, 4), 5);
}

} // namespace afm
