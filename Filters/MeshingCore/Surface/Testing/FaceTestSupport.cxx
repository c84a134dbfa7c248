#include "FaceTestSupport.h"

#include "TriangleQuality.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <map>
#include <set>
#include <sstream>

namespace afm::test
{

int NodeRegistry::idFor(const Eigen::Vector3d& x)
{
  for (std::size_t i = 0; i < points_.size(); ++i)
    if ((points_[i] - x).norm() < 1e-9)
      return static_cast<int>(i);
  points_.push_back(x);
  return static_cast<int>(points_.size()) - 1;
}

void appendEdge(BoundaryLoop& loop,
                const ParametricSurface& surface,
                const SizeFunction& size,
                NodeRegistry& registry,
                const std::function<Eigen::Vector2d(double)>& uvCurve,
                int minSegments)
{
  auto curve = [&](double t)
  {
    const Eigen::Vector2d uv = uvCurve(t);
    return surface.point(uv.x(), uv.y());
  };
  CurveDiscretizationOptions options;
  options.minSegments = minSegments;
  const CurveDiscretization d = discretizeCurve(curve, 0.0, 1.0, size, options);
  for (std::size_t i = 0; i + 1 < d.parameters.size(); ++i)
    loop.push_back({ uvCurve(d.parameters[i]), registry.idFor(d.points[i]) });
}

void appendSegment(BoundaryLoop& loop,
                   const ParametricSurface& surface,
                   const SizeFunction& size,
                   NodeRegistry& registry,
                   const Eigen::Vector2d& a,
                   const Eigen::Vector2d& b)
{
  appendEdge(
    loop, surface, size, registry, [a, b](double t) { return Eigen::Vector2d(a + t * (b - a)); });
}

BoundaryLoop polygonLoop(const ParametricSurface& surface,
                         const SizeFunction& size,
                         NodeRegistry& registry,
                         const std::vector<Eigen::Vector2d>& corners)
{
  BoundaryLoop loop;
  for (std::size_t i = 0; i < corners.size(); ++i)
    appendSegment(loop, surface, size, registry, corners[i], corners[(i + 1) % corners.size()]);
  return loop;
}

BoundaryLoop circleLoop(const ParametricSurface& surface,
                        const SizeFunction& size,
                        NodeRegistry& registry,
                        const Eigen::Vector2d& center,
                        double radius)
{
  BoundaryLoop loop;
  appendEdge(
    loop,
    surface,
    size,
    registry,
    [center, radius](double t)
    {
      return Eigen::Vector2d(
        center + radius * Eigen::Vector2d(std::cos(2 * M_PI * t), std::sin(2 * M_PI * t)));
    },
    3);
  return loop;
}

std::string MeshStatistics::summary() const
{
  std::ostringstream out;
  out << triangles << " triangles, min angle " << minAngle << " deg, " << 100 * fractionAbove30
      << "% >= 30 deg, " << below15 << " < 15 deg, mean 2r/R " << meanRadiusRatio << " (min "
      << minRadiusRatio << "), edge/h median " << medianSizeRatio << " [p5 " << sizeRatioP05
      << ", p95 " << sizeRatioP95 << "], area " << area;
  return out.str();
}

MeshStatistics measure(const FaceMesh& mesh, const SizeFunction& size)
{
  MeshStatistics s;
  s.triangles = mesh.triangles.size();
  std::size_t above30 = 0;
  std::vector<double> ratios;
  for (const auto& t : mesh.triangles)
  {
    const Eigen::Vector3d& a = mesh.nodes[static_cast<std::size_t>(t[0])].point;
    const Eigen::Vector3d& b = mesh.nodes[static_cast<std::size_t>(t[1])].point;
    const Eigen::Vector3d& c = mesh.nodes[static_cast<std::size_t>(t[2])].point;
    const double angle = minimumAngleDegrees(a, b, c);
    const double rr = triangleRadiusRatio(a, b, c);
    s.minAngle = std::min(s.minAngle, angle);
    above30 += angle >= 30 ? 1 : 0;
    s.below15 += angle < 15 ? 1 : 0;
    s.meanRadiusRatio += rr;
    s.minRadiusRatio = std::min(s.minRadiusRatio, rr);
    s.area += 0.5 * (b - a).cross(c - a).norm();
    const Eigen::Vector3d* p[3] = { &a, &b, &c };
    for (int k = 0; k < 3; ++k)
    {
      const Eigen::Vector3d mid = 0.5 * (*p[k] + *p[(k + 1) % 3]);
      ratios.push_back((*p[k] - *p[(k + 1) % 3]).norm() / size.size(mid));
    }
  }
  if (s.triangles > 0)
  {
    s.fractionAbove30 = double(above30) / double(s.triangles);
    s.meanRadiusRatio /= double(s.triangles);
    std::sort(ratios.begin(), ratios.end());
    auto at = [&](double f)
    { return ratios[static_cast<std::size_t>(f * double(ratios.size() - 1))]; };
    s.medianSizeRatio = at(0.5);
    s.sizeRatioP05 = at(0.05);
    s.sizeRatioP95 = at(0.95);
  }
  return s;
}

namespace
{
double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c)
{
  return (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
}

// Interiors of two counter-clockwise triangles intersect (shared edges and vertices allowed).
bool interiorsOverlap(const std::array<Eigen::Vector2d, 3>& p,
                      const std::array<Eigen::Vector2d, 3>& q)
{
  // Separating axis: an edge of either triangle with the other entirely on its outer side.
  auto separated =
    [](const std::array<Eigen::Vector2d, 3>& a, const std::array<Eigen::Vector2d, 3>& b)
  {
    const double scale = (a[1] - a[0]).norm() + (a[2] - a[1]).norm() + (a[0] - a[2]).norm();
    const double eps = 1e-12 * scale * scale;
    for (int i = 0; i < 3; ++i)
    {
      bool allOutside = true;
      for (int j = 0; j < 3 && allOutside; ++j)
        allOutside = cross2(a[static_cast<std::size_t>(i)],
                            a[static_cast<std::size_t>((i + 1) % 3)],
                            b[static_cast<std::size_t>(j)]) <= eps;
      if (allOutside)
        return true;
    }
    return false;
  };
  return !separated(p, q) && !separated(q, p);
}
} // namespace

void expectValidMesh(const FaceMesh& mesh,
                     const ParametricSurface& faceSurface,
                     const std::vector<BoundaryLoop>& faceLoops)
{
  // A face meshed on a projection plane has its nodes' uv on that plane's surface, and its loops
  // are checked as they lie there: each node at its plane position, seam and pole nodes (which
  // the plane does not have) left out.
  const ParametricSurface& surface = mesh.nodeSurface(faceSurface);
  std::vector<BoundaryLoop> loops = faceLoops;
  if (mesh.planeSurface)
  {
    std::map<int, Eigen::Vector2d> onPlane;
    for (const FaceMeshNode& n : mesh.nodes)
      if (n.boundaryId >= 0)
        onPlane[n.boundaryId] = n.uv;
    loops.clear();
    for (const BoundaryLoop& loop : faceLoops)
    {
      BoundaryLoop projected;
      for (const BoundaryNode& node : loop)
        if (onPlane.count(node.id) && (projected.empty() || projected.back().id != node.id))
          projected.push_back({ onPlane[node.id], node.id });
      if (projected.size() >= 3)
        loops.push_back(projected);
    }
  }
  ASSERT_EQ(mesh.status, FaceMeshStatus::Ok) << mesh.message;
  ASSERT_FALSE(mesh.triangles.empty());
  ASSERT_EQ(mesh.triangles.size(), mesh.onBoundary.size());
  auto keyOf = [&](int node)
  {
    const int id = mesh.nodes[static_cast<std::size_t>(node)].boundaryId;
    return id >= 0 ? id : 1000000000 + node;
  };
  for (const FaceMeshNode& n : mesh.nodes)
    EXPECT_LT((surface.point(n.uv.x(), n.uv.y()) - n.point).norm(), 1e-9);

  // Orientation in uv and along the surface normal.
  std::vector<std::array<Eigen::Vector2d, 3>> uvTriangles;
  for (const auto& t : mesh.triangles)
  {
    std::array<Eigen::Vector2d, 3> uv;
    std::array<Eigen::Vector3d, 3> x;
    for (int k = 0; k < 3; ++k)
    {
      uv[static_cast<std::size_t>(k)] =
        mesh.nodes[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])].uv;
      x[static_cast<std::size_t>(k)] =
        mesh.nodes[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])].point;
    }
    EXPECT_GT(cross2(uv[0], uv[1], uv[2]), 0) << "uv triangle not counter-clockwise";
    const Eigen::Vector2d c = (uv[0] + uv[1] + uv[2]) / 3;
    const Eigen::Vector3d normal = surface.normal(c.x(), c.y());
    EXPECT_GT((x[1] - x[0]).cross(x[2] - x[0]).dot(normal), 0) << "3D triangle against Su x Sv";
    uvTriangles.push_back(uv);
  }

  // No overlap: bucket the uv bounding boxes in a grid and test candidate pairs.
  Eigen::Vector2d lo = uvTriangles[0][0], hi = lo;
  for (const auto& t : uvTriangles)
    for (const auto& p : t)
    {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  const int cells = std::max(1, static_cast<int>(std::sqrt(double(uvTriangles.size()))));
  const Eigen::Vector2d cell = (hi - lo) / cells + Eigen::Vector2d::Constant(1e-300);
  std::map<std::pair<int, int>, std::vector<std::size_t>> grid;
  auto cellRange = [&](const std::array<Eigen::Vector2d, 3>& t, int axis, int& c0, int& c1)
  {
    double mn = std::min({ t[0][axis], t[1][axis], t[2][axis] });
    double mx = std::max({ t[0][axis], t[1][axis], t[2][axis] });
    c0 = std::clamp(static_cast<int>((mn - lo[axis]) / cell[axis]), 0, cells - 1);
    c1 = std::clamp(static_cast<int>((mx - lo[axis]) / cell[axis]), 0, cells - 1);
  };
  std::size_t overlaps = 0;
  for (std::size_t i = 0; i < uvTriangles.size(); ++i)
  {
    int x0, x1, y0, y1;
    cellRange(uvTriangles[i], 0, x0, x1);
    cellRange(uvTriangles[i], 1, y0, y1);
    std::vector<std::size_t> candidates;
    for (int gx = x0; gx <= x1; ++gx)
      for (int gy = y0; gy <= y1; ++gy)
      {
        auto& bucket = grid[{ gx, gy }];
        candidates.insert(candidates.end(), bucket.begin(), bucket.end());
        bucket.push_back(i);
      }
    std::sort(candidates.begin(), candidates.end());
    candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
    for (std::size_t j : candidates)
      overlaps += interiorsOverlap(uvTriangles[i], uvTriangles[j]) ? 1 : 0;
  }
  EXPECT_EQ(overlaps, 0u) << "overlapping uv triangles";

  // Edge conformity by node id.
  std::map<std::pair<int, int>, int> loopUses; // undirected id pair -> directed uses in loops
  // Directed loop edges in the orientation a face needs: the loop of largest |area| runs
  // counter-clockwise, the holes clockwise (computed here independently of the mesher).
  std::size_t outer = 0;
  auto area = [](const BoundaryLoop& loop)
  {
    double a = 0;
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      const Eigen::Vector2d& p = loop[i].uv;
      const Eigen::Vector2d& q = loop[(i + 1) % loop.size()].uv;
      a += p.x() * q.y() - p.y() * q.x();
    }
    return a;
  };
  for (std::size_t l = 1; l < loops.size(); ++l)
    if (std::abs(area(loops[l])) > std::abs(area(loops[outer])))
      outer = l;
  std::set<std::pair<int, int>> loopDirection;
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    const bool reversed = (l == outer) != (area(loops[l]) > 0);
    const BoundaryLoop& loop = loops[l];
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      const int a = loop[i].id, b = loop[(i + 1) % loop.size()].id;
      if (a == b)
        continue;
      ++loopUses[{ std::min(a, b), std::max(a, b) }];
      loopDirection.insert(reversed ? std::make_pair(b, a) : std::make_pair(a, b));
    }
  }
  std::map<std::pair<int, int>, int> directed;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
    {
      const int a = keyOf(mesh.triangles[t][static_cast<std::size_t>(k)]);
      const int b = keyOf(mesh.triangles[t][static_cast<std::size_t>((k + 1) % 3)]);
      ASSERT_NE(a, b) << "triangle with a repeated node";
      ++directed[{ a, b }];
    }
  std::size_t bad = 0;
  for (const auto& [edge, count] : directed)
  {
    const auto undirected =
      std::make_pair(std::min(edge.first, edge.second), std::max(edge.first, edge.second));
    const auto it = loopUses.find(undirected);
    const bool boundary = it != loopUses.end() && it->second == 1;
    const int reverse =
      directed.count({ edge.second, edge.first }) ? directed.at({ edge.second, edge.first }) : 0;
    if (boundary)
    {
      // A true boundary segment: once, in the direction of its oriented loop.
      const bool ok = count == 1 && reverse == 0 && loopDirection.count(edge) == 1;
      if (!ok)
      {
        ++bad;
        ADD_FAILURE() << "boundary edge " << edge.first << "-" << edge.second << " used " << count
                      << " + " << reverse << " times";
      }
    }
    else if (count != 1 || reverse != 1)
    {
      ++bad;
      ADD_FAILURE() << "edge " << edge.first << "-" << edge.second << " used " << count << " + "
                    << reverse << " times";
    }
  }
  for (const auto& [edge, uses] : loopUses)
    if (uses == 1 && !directed.count(edge) && !directed.count({ edge.second, edge.first }))
      ++bad; // a boundary segment no triangle uses
  EXPECT_EQ(bad, 0u) << "non-conforming edges";
}

void expectQuality(const MeshStatistics& stats,
                   double minFraction30,
                   double minAngle,
                   double minMeanRatio)
{
  EXPECT_GE(stats.fractionAbove30, minFraction30) << stats.summary();
  EXPECT_GE(stats.minAngle, minAngle) << stats.summary();
  EXPECT_GE(stats.meanRadiusRatio, minMeanRatio) << stats.summary();
}

} // namespace afm::test
