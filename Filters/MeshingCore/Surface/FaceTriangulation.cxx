#include "FaceTriangulation.h"

#include "TriangleQuality.h"

#include <Eigen/Dense>
#include <algorithm>
#include <tuple>

namespace afm
{

void FaceTriangulation::registerVertex(int vertex, const SurfaceMetric& metric)
{
  const auto count = static_cast<std::size_t>(vertex) + 1;
  while (xyz.size() < count)
  {
    const int v = static_cast<int>(xyz.size());
    xyz.push_back(metric.point(tri.point(v)));
    key.push_back(-1 - v);
    movable.push_back(true);
    sharedKey.push_back(false);
  }
}

void FaceTriangulation::markSharedKeys()
{
  std::unordered_map<int, int> uses;
  for (int k : key)
    ++uses[k];
  for (std::size_t v = 0; v < key.size(); ++v)
    sharedKey[v] = uses[key[v]] > 1;
}

bool FaceTriangulation::collapsed(int t) const
{
  const Triangulation2D::Triangle& tr = tri.triangle(t);
  if (!shared(tr.v[0]) && !shared(tr.v[1]) && !shared(tr.v[2]))
    return false;
  for (int i = 0; i < 3; ++i)
  {
    const int a = tr.v[static_cast<std::size_t>(Triangulation2D::next(i))];
    const int b = tr.v[static_cast<std::size_t>(Triangulation2D::prev(i))];
    if (tr.constrained[static_cast<std::size_t>(i)] &&
        key[static_cast<std::size_t>(a)] == key[static_cast<std::size_t>(b)])
      return true;
  }
  return false;
}

bool FaceTriangulation::repeatsNode(int a, int b, int c) const
{
  const int ka = key[static_cast<std::size_t>(a)], kb = key[static_cast<std::size_t>(b)];
  const int kc = key[static_cast<std::size_t>(c)];
  return ka == kb || kb == kc || kc == ka;
}

double FaceTriangulation::quality(int a, int b, int c) const
{
  if (repeatsNode(a, b, c))
    return 0.0;
  const Eigen::Vector3d& xa = xyz[static_cast<std::size_t>(a)];
  const Eigen::Vector3d& xb = xyz[static_cast<std::size_t>(b)];
  const Eigen::Vector3d& xc = xyz[static_cast<std::size_t>(c)];
  if (surface && turnsAwayFromSurface(a, b, c))
    return 0.0;
  return triangleRadiusRatio(xa, xb, xc);
}

namespace
{
constexpr double kMinNormalCosine = 0.35; // about 70 degrees
constexpr double kMaxEdgeCosine = -0.8;   // an edge's ends about 145 degrees apart

// Unit normal of the surface at uv; zero where Su x Sv is too small to have a direction.
Eigen::Vector3d unitNormal(const ParametricSurface& surface,
                           const Eigen::Vector2d& uv,
                           double relativeTolerance)
{
  const SurfaceDerivatives d = surface.derivatives(uv.x(), uv.y());
  const Eigen::Vector3d n = d.su.cross(d.sv);
  return n.norm() > relativeTolerance * d.su.norm() * d.sv.norm() ? Eigen::Vector3d(n.normalized())
                                                                  : Eigen::Vector3d::Zero();
}
} // namespace

std::pair<Eigen::Vector3d, Eigen::Vector3d> FaceTriangulation::normals(int a, int b, int c) const
{
  const Eigen::Vector3d& xa = xyz[static_cast<std::size_t>(a)];
  const Eigen::Vector3d normal =
    (xyz[static_cast<std::size_t>(b)] - xa).cross(xyz[static_cast<std::size_t>(c)] - xa);
  const Eigen::Vector2d centroid = (tri.point(a) + tri.point(b) + tri.point(c)) / 3.0;
  return { normal, unitNormal(*surface, centroid, 1e-9) };
}

bool FaceTriangulation::flippedOnSurface(int a, int b, int c) const
{
  if (!surface)
    return false;
  const auto [normal, n] = normals(a, b, c);
  return !n.isZero() && normal.dot(n) < 0;
}

bool FaceTriangulation::turnsAwayFromSurface(int a, int b, int c) const
{
  const auto [normal, n] = normals(a, b, c);
  const double length = normal.norm();
  if (!(length > 0))
    return false; // a triangle without area: nothing to compare
  if (!n.isZero() && normal.dot(n) < kMinNormalCosine * length)
    return true;
  return spansTurn(a, b, c);
}

bool FaceTriangulation::spansTurn(int a, int b, int c) const
{
  if (!surface)
    return false;
  const Eigen::Vector3d& xa = xyz[static_cast<std::size_t>(a)];
  const Eigen::Vector3d normal =
    (xyz[static_cast<std::size_t>(b)] - xa).cross(xyz[static_cast<std::size_t>(c)] - xa);
  const double length = normal.norm();
  if (!(length > 0))
    return false;
  const int corners[4] = { a, b, c, a };
  for (int k = 0; k < 3; ++k)
    if (normalCosine(corners[k], corners[k + 1]) < kMaxEdgeCosine &&
        !isBoundarySegment(corners[k], corners[k + 1]))
      return true;
  auto disagrees = [&](const Eigen::Vector3d& n)
  { return !n.isZero() && normal.dot(n) < kMinNormalCosine * length; };
  // The corners' normals are cached: most triangles end here without evaluating the surface.
  if (!disagrees(vertexNormal(a)) && !disagrees(vertexNormal(b)) && !disagrees(vertexNormal(c)))
    return false;
  for (int k = 0; k < 3; ++k)
  {
    const Eigen::Vector2d mid = 0.5 * (tri.point(corners[k]) + tri.point(corners[k + 1]));
    if (disagrees(unitNormal(*surface, mid, 1e-6)))
      return true;
  }
  return false;
}

int FaceTriangulation::mostTurningEdge(int t) const
{
  const Triangulation2D::Triangle& tr = tri.triangle(t);
  int best = -1;
  double lowest = 2;
  for (int i = 0; i < 3; ++i)
  {
    if (tr.constrained[static_cast<std::size_t>(i)])
      continue;
    const double cosine = normalCosine(tr.v[static_cast<std::size_t>(Triangulation2D::next(i))],
                                       tr.v[static_cast<std::size_t>(Triangulation2D::prev(i))]);
    if (cosine < lowest)
    {
      lowest = cosine;
      best = i;
    }
  }
  return best;
}

bool FaceTriangulation::spansTurnAwayFromItsBoundary(int t) const
{
  const Triangulation2D::Triangle& tr = tri.triangle(t);
  if (!spansTurn(tr.v[0], tr.v[1], tr.v[2]))
    return false;
  for (int i = 0; i < 3; ++i)
  {
    const int p = tr.v[static_cast<std::size_t>(Triangulation2D::next(i))];
    const int q = tr.v[static_cast<std::size_t>(Triangulation2D::prev(i))];
    if (!tr.constrained[static_cast<std::size_t>(i)] || normalCosine(p, q) >= kMinNormalCosine)
      continue;
    // A boundary segment across the turn: every triangle on it spans, and the best has its apex
    // facing the segment's middle. One whose apex faces away (towards an end) is split.
    const Eigen::Vector3d middle = unitNormal(*surface, 0.5 * (tri.point(p) + tri.point(q)), 1e-6);
    const Eigen::Vector3d apex = vertexNormal(tr.v[static_cast<std::size_t>(i)]);
    if (middle.isZero() || apex.isZero() || middle.dot(apex) >= kMinNormalCosine)
      return false;
  }
  return true;
}

bool FaceTriangulation::isBoundarySegment(int a, int b) const
{
  if (!boundarySegmentsBuilt_)
  {
    // Constrained edges are the boundary: the mesher never adds or splits them.
    for (int t = 0; t < tri.triangleCount(); ++t)
    {
      const Triangulation2D::Triangle& tr = tri.triangle(t);
      if (!tr.alive)
        continue;
      for (int i = 0; i < 3; ++i)
        if (tr.constrained[static_cast<std::size_t>(i)])
        {
          const auto p =
            static_cast<std::uint32_t>(tr.v[static_cast<std::size_t>(Triangulation2D::next(i))]);
          const auto q =
            static_cast<std::uint32_t>(tr.v[static_cast<std::size_t>(Triangulation2D::prev(i))]);
          boundarySegments_.insert((static_cast<std::uint64_t>(std::min(p, q)) << 32) |
                                   std::max(p, q));
        }
    }
    boundarySegmentsBuilt_ = true;
  }
  const auto p = static_cast<std::uint32_t>(a), q = static_cast<std::uint32_t>(b);
  return boundarySegments_.count((static_cast<std::uint64_t>(std::min(p, q)) << 32) |
                                 std::max(p, q)) > 0;
}

double FaceTriangulation::normalCosine(int a, int b) const
{
  const Eigen::Vector3d na = vertexNormal(a), nb = vertexNormal(b);
  return na.isZero() || nb.isZero() ? 1.0 : na.dot(nb);
}

Eigen::Vector3d FaceTriangulation::vertexNormal(int v) const
{
  const auto i = static_cast<std::size_t>(v);
  if (normal_.size() <= i)
  {
    normal_.resize(i + 1);
    normalUV_.resize(i + 1);
    normalKnown_.resize(i + 1, 0);
  }
  const Eigen::Vector2d& uv = tri.point(v);
  if (!normalKnown_[i] || normalUV_[i] != uv)
  {
    // A stricter test than at the centroid: corners sit on poles and degenerate edges, where
    // the direction of a nearly vanishing cross product means nothing.
    normal_[i] = unitNormal(*surface, uv, 1e-6);
    normalUV_[i] = uv;
    normalKnown_[i] = 1;
  }
  return normal_[i];
}

double FaceTriangulation::radiusRatio(int a, int b, int c) const
{
  return triangleRadiusRatio(xyz[static_cast<std::size_t>(a)],
                             xyz[static_cast<std::size_t>(b)],
                             xyz[static_cast<std::size_t>(c)]);
}

double FaceTriangulation::quality(int t) const
{
  const Triangulation2D::Triangle& tr = tri.triangle(t);
  return quality(tr.v[0], tr.v[1], tr.v[2]);
}

std::uint64_t FaceTriangulation::keyEdge(int a, int b) const
{
  const auto ka = static_cast<std::uint32_t>(key[static_cast<std::size_t>(a)]);
  const auto kb = static_cast<std::uint32_t>(key[static_cast<std::size_t>(b)]);
  return (static_cast<std::uint64_t>(ka) << 32) | kb;
}

void FaceTriangulation::countKeyEdges()
{
  keyEdgeCount_.clear();
  for (int t = 0; t < tri.triangleCount(); ++t)
  {
    const Triangulation2D::Triangle& tr = tri.triangle(t);
    if (tr.alive && !collapsed(t))
      updateKeyEdges(tr.v[0], tr.v[1], tr.v[2], 1);
  }
}

void FaceTriangulation::updateKeyEdges(int a, int b, int c, int delta)
{
  // Only edges touching a shared node id can repeat; the others are not tracked.
  const int corners[4] = { a, b, c, a };
  for (int k = 0; k < 3; ++k)
    if (shared(corners[k]) || shared(corners[k + 1]))
      keyEdgeCount_[keyEdge(corners[k], corners[k + 1])] += delta;
}

bool FaceTriangulation::tangled(int a, int b, int c) const
{
  if (keyEdgeCount_.empty())
    return false;
  const int corners[4] = { a, b, c, a };
  for (int k = 0; k < 3; ++k)
  {
    if (!shared(corners[k]) && !shared(corners[k + 1]))
      continue;
    const auto it = keyEdgeCount_.find(keyEdge(corners[k], corners[k + 1]));
    if (it != keyEdgeCount_.end() && it->second > 1)
      return true;
  }
  return false;
}

bool FaceTriangulation::fanTangles(const std::vector<Triangulation2D::CavityEdge>& fan,
                                   const Eigen::Vector2d& p,
                                   const SurfaceMetric& metric) const
{
  auto shortEdge = [&](int v)
  {
    const Eigen::Vector2d w = tri.point(v) - p;
    const Eigen::Matrix2d m = metric.metric(0.5 * (tri.point(v) + p));
    return w.dot(m * w) < 4.0; // shorter than two target lengths
  };
  // Triangle (a, b, p) adds the directed edges b -> p and p -> a; p is new, so only repeats of
  // key(b) or of key(a) among the non-collapsed fan triangles can tangle.
  std::unordered_map<int, int> from, to; // key -> vertex
  for (const Triangulation2D::CavityEdge& e : fan)
  {
    const int ka = key[static_cast<std::size_t>(e.a)], kb = key[static_cast<std::size_t>(e.b)];
    if (e.constrained && ka == kb)
      continue;
    for (auto [map, k, v] : { std::make_tuple(&from, kb, e.b), std::make_tuple(&to, ka, e.a) })
    {
      const auto [it, added] = map->emplace(k, v);
      if (!added && shortEdge(it->second) && shortEdge(v))
        return true;
    }
  }
  return false;
}

} // namespace afm
