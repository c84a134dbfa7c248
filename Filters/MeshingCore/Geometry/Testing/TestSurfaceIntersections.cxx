#include "Intersections.h"
#include "SurfaceIntersections.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{
// A closed latitude-longitude sphere (poles as single nodes), outward triangles.
void sphere(int rings,
            int sectors,
            std::vector<Eigen::Vector3d>& p,
            std::vector<std::array<int, 3>>& t)
{
  p.clear();
  t.clear();
  p.emplace_back(0, 0, 1);
  for (int i = 1; i < rings; ++i)
    for (int j = 0; j < sectors; ++j)
    {
      const double theta = M_PI * i / rings, phi = 2 * M_PI * j / sectors;
      p.emplace_back(
        std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
    }
  p.emplace_back(0, 0, -1);
  auto node = [&](int i, int j) { return 1 + (i - 1) * sectors + (j % sectors); };
  const int south = static_cast<int>(p.size()) - 1;
  for (int j = 0; j < sectors; ++j)
  {
    t.push_back({ 0, node(1, j), node(1, j + 1) });
    for (int i = 1; i + 1 < rings; ++i)
    {
      t.push_back({ node(i, j), node(i + 1, j), node(i + 1, j + 1) });
      t.push_back({ node(i, j), node(i + 1, j + 1), node(i, j + 1) });
    }
    t.push_back({ south, node(rings - 1, j + 1), node(rings - 1, j) });
  }
}

std::vector<std::pair<int, int>> bruteForce(const std::vector<Eigen::Vector3d>& p,
                                            const std::vector<std::array<int, 3>>& t)
{
  std::vector<std::pair<int, int>> pairs;
  for (int a = 0; a < static_cast<int>(t.size()); ++a)
    for (int b = a + 1; b < static_cast<int>(t.size()); ++b)
    {
      const afm::Triangle ta{ p[t[a][0]], p[t[a][1]], p[t[a][2]] };
      const afm::Triangle tb{ p[t[b][0]], p[t[b][1]], p[t[b][2]] };
      if (afm::trianglesConflict(ta, t[a], tb, t[b]))
        pairs.emplace_back(a, b);
    }
  return pairs;
}
} // namespace

TEST(SurfaceIntersections, SameCrossingsAsBruteForceForAnyThreadCount)
{
  std::vector<Eigen::Vector3d> p;
  std::vector<std::array<int, 3>> t;
  sphere(30, 60, p, t); // 3480 triangles: two blocks
  EXPECT_TRUE(afm::intersectingTriangles(p, t, 1000, 2).empty());
  // Push some nodes inwards far enough to poke through the other side's triangles' neighbours,
  // and pull some along the surface over their neighbours.
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> pick(1, static_cast<int>(p.size()) - 2);
  for (int k = 0; k < 40; ++k)
  {
    Eigen::Vector3d& q = p[static_cast<std::size_t>(pick(rng))];
    q = k % 2 ? Eigen::Vector3d(-0.97 * q) : Eigen::Vector3d(q + Eigen::Vector3d(0.1, 0.05, 0));
  }
  const auto expected = bruteForce(p, t);
  ASSERT_GT(expected.size(), 50u);
  for (const int threads : { 1, 2, 3 })
  {
    EXPECT_EQ(afm::intersectingTriangles(p, t, 100000, threads), expected) << threads;
    // Truncated: the first pairs in order.
    const auto first = afm::intersectingTriangles(p, t, 25, threads);
    ASSERT_EQ(first.size(), 25u);
    EXPECT_TRUE(std::equal(first.begin(), first.end(), expected.begin())) << threads;
  }
}
