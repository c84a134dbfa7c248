#include "CurvedMeshFixtures.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <utility>

namespace afm::testing
{
namespace
{

using Eigen::Vector3d;

struct SurfaceMesh
{
  std::vector<Vector3d> points;
  std::vector<std::array<int, 3>> triangles; // outward
};

SurfaceMesh icosphere(int subdivisions)
{
  const double p = (1.0 + std::sqrt(5.0)) / 2.0;
  SurfaceMesh s;
  for (const auto& v : { Vector3d(-1, p, 0),
                         Vector3d(1, p, 0),
                         Vector3d(-1, -p, 0),
                         Vector3d(1, -p, 0),
                         Vector3d(0, -1, p),
                         Vector3d(0, 1, p),
                         Vector3d(0, -1, -p),
                         Vector3d(0, 1, -p),
                         Vector3d(p, 0, -1),
                         Vector3d(p, 0, 1),
                         Vector3d(-p, 0, -1),
                         Vector3d(-p, 0, 1) })
    s.points.push_back(v.normalized());
  s.triangles = { { 0, 11, 5 }, { 0, 5, 1 },  { 0, 1, 7 },   { 0, 7, 10 }, { 0, 10, 11 },
                  { 1, 5, 9 },  { 5, 11, 4 }, { 11, 10, 2 }, { 10, 7, 6 }, { 7, 1, 8 },
                  { 3, 9, 4 },  { 3, 4, 2 },  { 3, 2, 6 },   { 3, 6, 8 },  { 3, 8, 9 },
                  { 4, 9, 5 },  { 2, 4, 11 }, { 6, 2, 10 },  { 8, 6, 7 },  { 9, 8, 1 } };
  for (int level = 0; level < subdivisions; ++level)
  {
    std::map<std::pair<int, int>, int> midpoints;
    auto mid = [&](int a, int b)
    {
      const auto key = std::minmax(a, b);
      auto it = midpoints.find(key);
      if (it != midpoints.end())
        return it->second;
      s.points.push_back((s.points[a] + s.points[b]).normalized());
      return midpoints[key] = int(s.points.size()) - 1;
    };
    std::vector<std::array<int, 3>> finer;
    for (const auto& t : s.triangles)
    {
      const int ab = mid(t[0], t[1]), bc = mid(t[1], t[2]), ca = mid(t[2], t[0]);
      finer.push_back({ t[0], ab, ca });
      finer.push_back({ ab, t[1], bc });
      finer.push_back({ ca, bc, t[2] });
      finer.push_back({ ab, bc, ca });
    }
    s.triangles = finer;
  }
  return s;
}

// Orients the linear tets positively and adds the mid-nodes: on the sphere through their ends
// (fixed) for the edges of the boundary triangles, straight midpoints otherwise.
CurvedMesh addMidNodes(std::vector<Vector3d> points,
                       const std::vector<std::array<int, 4>>& linear,
                       const std::vector<std::array<int, 3>>& boundary,
                       const std::vector<bool>& fixedCorners)
{
  std::set<std::pair<int, int>> boundaryEdges;
  for (const auto& t : boundary)
    for (int e = 0; e < 3; ++e)
      boundaryEdges.insert(std::minmax(t[e], t[(e + 1) % 3]));
  CurvedMesh mesh;
  mesh.fixed = fixedCorners;
  std::map<std::pair<int, int>, int> midNodes;
  auto mid = [&](int a, int b)
  {
    const auto key = std::minmax(a, b);
    auto it = midNodes.find(key);
    if (it != midNodes.end())
      return it->second;
    const bool onBoundary = boundaryEdges.count(key) > 0;
    // Boundary mid-nodes on the sphere through the edge's ends (centred at the origin).
    const Vector3d m = 0.5 * (points[a] + points[b]);
    points.push_back(onBoundary ? Vector3d(points[a].norm() * m.normalized()) : m);
    mesh.fixed.push_back(onBoundary);
    return midNodes[key] = int(points.size()) - 1;
  };
  for (auto c : linear)
  {
    if ((points[c[1]] - points[c[0]])
          .dot((points[c[2]] - points[c[0]]).cross(points[c[3]] - points[c[0]])) < 0)
      std::swap(c[1], c[2]);
    mesh.tets.push_back({ c[0],
                          c[1],
                          c[2],
                          c[3],
                          mid(c[0], c[1]),
                          mid(c[1], c[2]),
                          mid(c[2], c[0]),
                          mid(c[0], c[3]),
                          mid(c[1], c[3]),
                          mid(c[2], c[3]) });
  }
  mesh.points = points;
  return mesh;
}

} // namespace

CurvedMesh sphereBall(int subdivisions)
{
  const SurfaceMesh s = icosphere(subdivisions);
  std::vector<Vector3d> points = s.points;
  const int centre = int(points.size());
  points.push_back(Vector3d::Zero());
  std::vector<std::array<int, 4>> linear;
  for (const auto& t : s.triangles)
    linear.push_back({ centre, t[0], t[1], t[2] });
  std::vector<bool> fixed(points.size(), true);
  fixed[centre] = false;
  return addMidNodes(points, linear, s.triangles, fixed);
}

CurvedMesh sphereCavity(int subdivisions, double layerThickness, double outerRadius)
{
  const SurfaceMesh s = icosphere(subdivisions);
  const int n = int(s.points.size());
  std::vector<Vector3d> points;
  for (double radius : { 1.0, 1.0 + layerThickness, outerRadius })
    for (const Vector3d& p : s.points)
      points.push_back(radius * p); // copy k of node i is k n + i
  std::vector<std::array<int, 4>> linear;
  std::vector<std::array<int, 3>> boundary;
  for (const auto& t : s.triangles)
  {
    // Sorting the triangle's nodes makes neighbouring prisms cut their shared quads alike.
    std::array<int, 3> v = t;
    std::sort(v.begin(), v.end());
    for (int layer = 0; layer < 2; ++layer)
    {
      const int lo = layer * n, hi = (layer + 1) * n;
      linear.push_back({ lo + v[0], lo + v[1], lo + v[2], hi + v[0] });
      linear.push_back({ lo + v[1], lo + v[2], hi + v[0], hi + v[1] });
      linear.push_back({ lo + v[2], hi + v[0], hi + v[1], hi + v[2] });
    }
    boundary.push_back(t);
    boundary.push_back({ 2 * n + t[0], 2 * n + t[1], 2 * n + t[2] });
  }
  std::vector<bool> fixed(points.size(), true);
  std::fill(fixed.begin() + n, fixed.begin() + 2 * n, false);
  return addMidNodes(points, linear, boundary, fixed);
}

} // namespace afm::testing
