#include "SurfaceValidation.h"

#include "Predicates.h"
#include "SurfaceIntersections.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numeric>
#include <sstream>
#include <unordered_map>

namespace afm
{
namespace
{
std::string format(const Eigen::Vector3d& p)
{
  std::ostringstream s;
  s.precision(17);
  s << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return s.str();
}

long long edgeKey(int u, int v)
{
  return (static_cast<long long>(std::min(u, v)) << 32) | static_cast<unsigned>(std::max(u, v));
}

bool degenerate(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  return orient2dProjected(a, b, c, 0) == 0 && orient2dProjected(a, b, c, 1) == 0 &&
         orient2dProjected(a, b, c, 2) == 0;
}

// Generalized winding number of a closed shell around q (about +-1 inside, 0 outside).
double windingNumber(const std::vector<Eigen::Vector3d>& P,
                     const std::vector<std::array<int, 3>>& tris,
                     const std::vector<int>& shell,
                     const Eigen::Vector3d& q)
{
  double total = 0;
  for (int t : shell)
  {
    const Eigen::Vector3d a = P[tris[t][0]] - q, b = P[tris[t][1]] - q, c = P[tris[t][2]] - q;
    const double la = a.norm(), lb = b.norm(), lc = c.norm();
    const double numerator = a.dot(b.cross(c));
    const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    total += 2.0 * std::atan2(numerator, denominator);
  }
  return total / (4.0 * M_PI);
}
} // namespace

SurfaceValidation validateSurface(const SurfaceTriangulation& input)
{
  SurfaceValidation result;
  const auto& P = input.points;
  const auto& T = input.triangles;
  auto fail = [&](const std::string& message)
  {
    result.error = message;
    return result;
  };
  const int pointCount = static_cast<int>(P.size());
  for (int i = 0; i < pointCount; ++i)
    if (!P[i].allFinite())
      return fail("point " + std::to_string(i) + " has a non-finite coordinate (NaN or infinite) " +
                  format(P[i]));
  // Duplicated points among those the triangles use.
  std::vector<char> used(P.size(), 0);
  for (std::size_t t = 0; t < T.size(); ++t)
    for (int k = 0; k < 3; ++k)
    {
      const int n = T[t][k];
      if (n < 0 || n >= pointCount)
        return fail("triangle " + std::to_string(t) + " refers to point " + std::to_string(n) +
                    ", which does not exist (" + std::to_string(pointCount) + " points)");
      used[n] = 1;
    }
  {
    std::vector<int> order;
    for (int i = 0; i < pointCount; ++i)
      if (used[i])
        order.push_back(i);
    std::sort(order.begin(),
              order.end(),
              [&](int x, int y)
              {
                return std::lexicographical_compare(
                  P[x].data(), P[x].data() + 3, P[y].data(), P[y].data() + 3);
              });
    for (std::size_t i = 1; i < order.size(); ++i)
      if (P[order[i]] == P[order[i - 1]])
        return fail("points " + std::to_string(order[i - 1]) + " and " + std::to_string(order[i]) +
                    " are duplicates at " + format(P[order[i]]) +
                    " (both used by triangles: an unwelded seam, or coincident shells)");
  }
  auto nodes = [](const std::array<int, 3>& tri)
  {
    return "(" + std::to_string(tri[0]) + ", " + std::to_string(tri[1]) + ", " +
           std::to_string(tri[2]) + ")";
  };
  for (std::size_t t = 0; t < T.size(); ++t)
  {
    const auto& tri = T[t];
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[2] == tri[0])
      return fail("triangle " + std::to_string(t) + " " + nodes(tri) +
                  " repeats a point (zero area) at " +
                  format(P[tri[0] == tri[1] || tri[0] == tri[2] ? tri[0] : tri[1]]));
    if (degenerate(P[tri[0]], P[tri[1]], P[tri[2]]))
      return fail("triangle " + std::to_string(t) + " " + nodes(tri) +
                  " has zero area: its points are collinear, " + format(P[tri[0]]) + ", " +
                  format(P[tri[1]]) + ", " + format(P[tri[2]]));
  }
  // The same three points twice (a duplicated triangle, or a shell given twice on shared points).
  {
    std::vector<std::pair<std::array<int, 3>, int>> sorted(T.size());
    for (std::size_t t = 0; t < T.size(); ++t)
    {
      sorted[t] = { T[t], static_cast<int>(t) };
      std::sort(sorted[t].first.begin(), sorted[t].first.end());
    }
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t i = 1; i < sorted.size(); ++i)
      if (sorted[i].first == sorted[i - 1].first)
        return fail("triangles " + std::to_string(sorted[i - 1].second) + " and " +
                    std::to_string(sorted[i].second) + " are duplicates on the same points " +
                    nodes(sorted[i].first) + " at " + format(P[sorted[i].first[0]]) +
                    " (a triangle given twice, or coincident shells)");
  }

  // Edges: each used by exactly two triangles, once in each direction.
  struct EdgeUse
  {
    int forward = 0, backward = 0; // forward: min->max
    int firstTriangle = -1, lastTriangle = -1;
  };
  std::unordered_map<long long, EdgeUse> edges;
  edges.reserve(T.size() * 2);
  for (std::size_t t = 0; t < T.size(); ++t)
    for (int k = 0; k < 3; ++k)
    {
      const int u = T[t][k], v = T[t][(k + 1) % 3];
      EdgeUse& use = edges[edgeKey(u, v)];
      (u < v ? use.forward : use.backward) += 1;
      if (use.firstTriangle < 0)
        use.firstTriangle = static_cast<int>(t);
      use.lastTriangle = static_cast<int>(t);
    }
  // In triangle order, so that the edge reported does not depend on the hash table's order.
  for (std::size_t edgeOf = 0; edgeOf < 3 * T.size(); ++edgeOf)
  {
    const long long key = edgeKey(T[edgeOf / 3][edgeOf % 3], T[edgeOf / 3][(edgeOf % 3 + 1) % 3]);
    const EdgeUse& use = edges.at(key);
    const int u = static_cast<int>(key >> 32), v = static_cast<int>(key & 0xffffffff);
    // Formatted only for the message: this loop runs over every edge of a valid surface too.
    auto where = [&]
    {
      return "edge (" + std::to_string(u) + ", " + std::to_string(v) + ") from " + format(P[u]) +
             " to " + format(P[v]) + " (triangle " + std::to_string(use.firstTriangle) + ")";
    };
    const int uses = use.forward + use.backward;
    if (uses == 1)
      return fail("surface is not closed: " + where() + " belongs to one triangle only");
    if (uses > 2)
    {
      std::string list;
      for (std::size_t t = 0; t < T.size(); ++t)
        for (int k = 0; k < 3; ++k)
          if (edgeKey(T[t][k], T[t][(k + 1) % 3]) == key)
            list += (list.empty() ? "" : ", ") + std::to_string(t);
      return fail("surface is not edge-manifold: " + where() + " belongs to " +
                  std::to_string(uses) + " triangles (" + list + ")");
    }
    if (use.forward != 1)
      return fail("surface is not consistently oriented: " + where() +
                  " is used twice in the same direction, by triangles " +
                  std::to_string(use.firstTriangle) + " and " + std::to_string(use.lastTriangle));
  }

  // Self-intersection: the first pair of triangles that meet away from their shared nodes.
  const auto crossing = intersectingTriangles(P, T, 1);
  if (!crossing.empty())
  {
    const auto [first, second] = crossing.front();
    return fail("surface intersects itself: triangles " + std::to_string(first) + " and " +
                std::to_string(second) + " meet away from their shared nodes, near " +
                format(P[T[first][0]]));
  }

  // Shells: components connected through edges.
  std::vector<int> parent(T.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](int x)
  {
    while (parent[x] != x)
      x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const auto& [key, use] : edges)
    parent[find(use.firstTriangle)] = find(use.lastTriangle);
  std::unordered_map<int, int> shellOfRoot;
  std::vector<std::vector<int>> shells;
  for (std::size_t t = 0; t < T.size(); ++t)
  {
    const int root = find(static_cast<int>(t));
    auto it = shellOfRoot.find(root);
    if (it == shellOfRoot.end())
    {
      it = shellOfRoot.emplace(root, static_cast<int>(shells.size())).first;
      shells.emplace_back();
    }
    shells[it->second].push_back(static_cast<int>(t));
  }
  ValidatedSurface surface;
  surface.triangles = T;
  surface.shellCount = static_cast<int>(shells.size());
  for (std::size_t s = 0; s < shells.size(); ++s)
  {
    // Signed volume about one of the shell's own nodes (keeps the sums well conditioned).
    const Eigen::Vector3d origin = P[T[shells[s].front()][0]];
    double volume = 0;
    for (int t : shells[s])
      volume += (P[T[t][0]] - origin).dot((P[T[t][1]] - origin).cross(P[T[t][2]] - origin)) / 6.0;
    // Nesting depth: how many other shells enclose this one (shells do not intersect, so one
    // node decides). Even depth: a solid's outer boundary; odd depth: a cavity.
    const Eigen::Vector3d probe = P[T[shells[s].front()][0]];
    int depth = 0;
    for (std::size_t o = 0; o < shells.size(); ++o)
      if (o != s && std::abs(windingNumber(P, T, shells[o], probe)) > 0.5)
        ++depth;
    const bool wantPositive = depth % 2 == 0;
    if ((volume > 0) != wantPositive)
    {
      ++surface.flippedShells;
      for (int t : shells[s])
        std::swap(surface.triangles[t][1], surface.triangles[t][2]);
      volume = -volume;
    }
    surface.enclosedVolume += volume;
  }
  result.surface = std::move(surface);
  return result;
}

} // namespace afm
