// Wall thickness under the nodes of closed triangle surfaces (proximity sizing).
#include "WallThickness.h"

#include <gtest/gtest.h>

#include <map>

namespace
{
using Eigen::Vector3d;

struct Surface
{
  std::vector<Vector3d> points;
  std::vector<std::array<int, 3>> triangles;
};

// The outward-oriented surface of the box [0,a] x [0,b] x [0,c], each face an n x n grid.
Surface box(double a, double b, double c, int n)
{
  Surface s;
  std::map<std::array<long, 3>, int> index;
  auto node = [&](const Vector3d& p)
  {
    const std::array<long, 3> key{ std::lround(p.x() * 1e6), std::lround(p.y() * 1e6),
                                   std::lround(p.z() * 1e6) };
    const auto it = index.find(key);
    if (it != index.end())
      return it->second;
    s.points.push_back(p);
    return index[key] = int(s.points.size()) - 1;
  };
  const Vector3d size(a, b, c);
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
    {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      auto at = [&](int i, int j)
      {
        Vector3d p = Vector3d::Zero();
        p[axis] = side * size[axis];
        p[u] = size[u] * i / n;
        p[v] = size[v] * j / n;
        return node(p);
      };
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
        {
          const int p00 = at(i, j), p10 = at(i + 1, j), p11 = at(i + 1, j + 1), p01 = at(i, j + 1);
          // (u, v, axis) is right-handed: counter-clockwise in (u, v) points along +axis.
          if (side == 1)
            s.triangles.push_back({ p00, p10, p11 }), s.triangles.push_back({ p00, p11, p01 });
          else
            s.triangles.push_back({ p00, p11, p10 }), s.triangles.push_back({ p00, p01, p11 });
        }
    }
  return s;
}

bool strictlyInside(double x, double lo, double hi)
{
  return x > lo + 1e-9 && x < hi - 1e-9;
}
} // namespace

TEST(WallThickness, SlabIsAsThickAsItIs)
{
  const Surface s = box(10, 10, 1, 8);
  const std::vector<double> t =
    afm::wallThicknessAtNodes(s.points, s.triangles, [](int) { return 20.0; });
  int top = 0, side = 0;
  for (size_t n = 0; n < s.points.size(); ++n)
  {
    const Vector3d& p = s.points[n];
    const bool inX = strictlyInside(p.x(), 0, 10), inY = strictlyInside(p.y(), 0, 10);
    if (inX && inY) // inside the top or bottom face: straight across the slab
    {
      EXPECT_NEAR(t[n], 1.0, 1e-12) << p.transpose();
      ++top;
    }
    else if (inY && strictlyInside(p.z(), 0, 1) && (p.x() == 0 || p.x() == 10))
    {
      EXPECT_NEAR(t[n], 10.0, 1e-12) << p.transpose(); // a side: across the slab's width
      ++side;
    }
  }
  EXPECT_EQ(top, 2 * 7 * 7);
  EXPECT_GT(side, 0);
}

TEST(WallThickness, OnlyWithinTheSearchDistance)
{
  const Surface s = box(10, 10, 1, 8);
  const std::vector<double> t =
    afm::wallThicknessAtNodes(s.points, s.triangles, [](int) { return 2.0; });
  for (size_t n = 0; n < s.points.size(); ++n)
  {
    const Vector3d& p = s.points[n];
    if (strictlyInside(p.x(), 0, 10) && strictlyInside(p.y(), 0, 10))
    {
      EXPECT_NEAR(t[n], 1.0, 1e-12);
    }
    else if (strictlyInside(p.y(), 0, 10) && strictlyInside(p.z(), 0, 1))
    {
      EXPECT_EQ(t[n], afm::NoWall) << p.transpose();
    }
  }
}
