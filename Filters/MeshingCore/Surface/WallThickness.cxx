#include "WallThickness.h"

#include "StaticBoxTree.h"

#include <Eigen/Geometry>

#include <cmath>

namespace afm
{
namespace
{
using Eigen::Vector3d;

// Möller–Trumbore: the ray parameter where origin + t * direction meets the triangle, or -1.
double rayHit(const Vector3d& origin, const Vector3d& direction, const Vector3d& a,
              const Vector3d& b, const Vector3d& c)
{
  const Vector3d e1 = b - a, e2 = c - a;
  const Vector3d p = direction.cross(e2);
  const double det = e1.dot(p);
  const double scale = e1.norm() * e2.norm();
  if (std::abs(det) <= 1e-12 * scale)
    return -1; // the ray runs along the triangle's plane
  const Vector3d s = origin - a;
  const double u = s.dot(p) / det;
  if (u < 0 || u > 1)
    return -1;
  const Vector3d q = s.cross(e1);
  const double v = direction.dot(q) / det;
  if (v < 0 || u + v > 1)
    return -1;
  return e2.dot(q) / det;
}

Box boxOf(const Vector3d& a, const Vector3d& b)
{
  return { a.cwiseMin(b), a.cwiseMax(b) };
}
} // namespace

std::vector<double> wallThicknessAtNodes(const std::vector<Vector3d>& points,
                                         const std::vector<std::array<int, 3>>& triangles,
                                         const std::function<double(int)>& searchDistance)
{
  std::vector<Vector3d> normal(points.size(), Vector3d::Zero());
  std::vector<Vector3d> triangleNormal(triangles.size());
  std::vector<Box> boxes(triangles.size());
  for (size_t t = 0; t < triangles.size(); ++t)
  {
    const auto& tri = triangles[t];
    const Vector3d &a = points[tri[0]], &b = points[tri[1]], &c = points[tri[2]];
    triangleNormal[t] = (b - a).cross(c - a); // twice the area, outward
    for (const int n : tri)
      normal[n] += triangleNormal[t];
    boxes[t] = boxOf(a, b).merged(boxOf(c, c));
  }
  const StaticBoxTree tree(boxes);
  std::vector<double> thickness(points.size(), NoWall);
  std::vector<int> candidates, stack;
  for (size_t n = 0; n < points.size(); ++n)
  {
    const double length = normal[n].norm();
    if (length == 0)
      continue;
    const double reach = searchDistance(static_cast<int>(n));
    if (!(reach > 0))
      continue;
    const Vector3d inward = -normal[n] / length;
    const Vector3d& origin = points[n];
    candidates.clear();
    tree.query(boxOf(origin, origin + reach * inward), candidates, stack);
    for (const int t : candidates)
    {
      const auto& tri = triangles[t];
      if (tri[0] == static_cast<int>(n) || tri[1] == static_cast<int>(n) ||
          tri[2] == static_cast<int>(n))
        continue;
      // Leaving the solid: the ray meets the triangle from its inner side.
      if (triangleNormal[t].dot(inward) <= 0)
        continue;
      const double hit = rayHit(origin, inward, points[tri[0]], points[tri[1]], points[tri[2]]);
      if (hit > 0 && hit <= reach && hit < thickness[n])
        thickness[n] = hit;
    }
  }
  return thickness;
}

} // namespace afm
