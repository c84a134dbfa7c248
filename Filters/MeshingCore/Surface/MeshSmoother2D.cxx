#include "MeshSmoother2D.h"

#include "Predicates2D.h"
#include "TriangleQuality.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace afm
{
namespace
{
struct RingEdge
{
  int triangle;
  int a, b;       // the edge opposite the node, counter-clockwise: (node, a, b) is the triangle
  bool collapsed; // dropped from the output: only its orientation matters
};

struct RingScore
{
  double minimum;
  double mean;
  bool valid;
};

RingScore scoreRing(const FaceTriangulation& mesh,
                    const std::vector<RingEdge>& ring,
                    const Eigen::Vector2d& uv,
                    const Eigen::Vector3d& xyz,
                    int node)
{
  RingScore score{ 1.0, 0.0, true };
  int counted = 0;
  for (const RingEdge& e : ring)
  {
    if (orient2dDeterminant(uv, mesh.tri.point(e.a), mesh.tri.point(e.b)) <= 0)
      return { 0.0, 0.0, false };
    if (e.collapsed)
      continue;
    const double q = mesh.repeatsNode(node, e.a, e.b)
                       ? 0.0
                       : triangleRadiusRatio(xyz,
                                             mesh.xyz[static_cast<std::size_t>(e.a)],
                                             mesh.xyz[static_cast<std::size_t>(e.b)]);
    score.minimum = std::min(score.minimum, q);
    score.mean += q;
    ++counted;
  }
  score.mean /= std::max(counted, 1);
  return score;
}

bool better(const RingScore& candidate, const RingScore& current)
{
  if (!candidate.valid)
    return false;
  if (candidate.minimum > current.minimum + 1e-9)
    return true;
  return candidate.minimum > current.minimum - 1e-9 && candidate.mean > current.mean + 1e-9;
}
} // namespace

int smoothInteriorNodes(FaceTriangulation& mesh, const SurfaceMetric& metric, int passes)
{
  Triangulation2D& tri = mesh.tri;
  int moves = 0;
  for (int pass = 0; pass < passes; ++pass)
  {
    // Rings from one sweep over the triangles (the smoother moves nodes, never links).
    std::vector<std::vector<RingEdge>> rings(static_cast<std::size_t>(tri.pointCount()));
    for (int t = 0; t < tri.triangleCount(); ++t)
    {
      const Triangulation2D::Triangle& tr = tri.triangle(t);
      if (!tr.alive)
        continue;
      const bool collapsed = mesh.collapsed(t);
      for (int i = 0; i < 3; ++i)
        rings[static_cast<std::size_t>(tr.v[static_cast<std::size_t>(i)])].push_back(
          { t,
            tr.v[static_cast<std::size_t>(Triangulation2D::next(i))],
            tr.v[static_cast<std::size_t>(Triangulation2D::prev(i))],
            collapsed });
    }
    int passMoves = 0;
    for (int node = 0; node < tri.pointCount(); ++node)
    {
      const std::vector<RingEdge>& ring = rings[static_cast<std::size_t>(node)];
      if (!mesh.movable[static_cast<std::size_t>(node)] || ring.size() < 3)
        continue;
      const Eigen::Vector2d current = tri.point(node);
      const Eigen::Matrix2d m = metric.metric(current), mInverse = m.inverse();
      Eigen::Vector2d ideal = Eigen::Vector2d::Zero(), centroid = Eigen::Vector2d::Zero();
      for (const RingEdge& e : ring)
      {
        const Eigen::Vector2d& pa = tri.point(e.a);
        const Eigen::Vector2d& pb = tri.point(e.b);
        const Eigen::Vector2d edge = pb - pa;
        Eigen::Vector2d n = mInverse * Eigen::Vector2d(-edge.y(), edge.x());
        n /= std::sqrt(std::max(n.dot(m * n), 1e-300));
        const double length = std::sqrt(edge.dot(m * edge));
        ideal += 0.5 * (pa + pb) + 0.5 * std::sqrt(3.0) * length * n;
        centroid += pa;
      }
      ideal /= static_cast<double>(ring.size());
      centroid /= static_cast<double>(ring.size());

      RingScore best =
        scoreRing(mesh, ring, current, mesh.xyz[static_cast<std::size_t>(node)], node);
      Eigen::Vector2d bestUV = current;
      Eigen::Vector3d bestXYZ = mesh.xyz[static_cast<std::size_t>(node)];
      for (const Eigen::Vector2d& target : { ideal, centroid })
        for (double step : { 1.0, 0.5 })
        {
          const Eigen::Vector2d uv = metric.clamp(current + step * (target - current));
          const Eigen::Vector3d xyz = metric.point(uv);
          const RingScore score = scoreRing(mesh, ring, uv, xyz, node);
          if (better(score, best))
          {
            best = score;
            bestUV = uv;
            bestXYZ = xyz;
          }
        }
      if (bestUV != current)
      {
        tri.movePoint(node, bestUV);
        mesh.xyz[static_cast<std::size_t>(node)] = bestXYZ;
        ++passMoves;
      }
    }
    moves += passMoves;
    if (passMoves == 0)
      break;
  }
  return moves;
}

} // namespace afm
