#include "Triangulation2D.h"

#include "Predicates2D.h"

#include <algorithm>
#include <unordered_map>
#include <unordered_set>

namespace afm
{

int Triangulation2D::addPoint(const Eigen::Vector2d& p)
{
  points_.push_back(p);
  return static_cast<int>(points_.size()) - 1;
}

int Triangulation2D::addTriangle(int a, int b, int c)
{
  Triangle t;
  t.v = { { a, b, c } };
  triangles_.push_back(t);
  cavityStamp_.push_back(0);
  excludedStamp_.push_back(0);
  return static_cast<int>(triangles_.size()) - 1;
}

int Triangulation2D::vertexIndex(int t, int vertex) const
{
  const Triangle& tri = triangle(t);
  for (int i = 0; i < 3; ++i)
    if (tri.v[static_cast<std::size_t>(i)] == vertex)
      return i;
  return -1;
}

int Triangulation2D::mirrorEdge(int t, int i) const
{
  const int n = triangle(t).nb[static_cast<std::size_t>(i)];
  if (n < 0)
    return -1;
  for (int j = 0; j < 3; ++j)
    if (triangle(n).nb[static_cast<std::size_t>(j)] == t)
      return j;
  return -1;
}

double Triangulation2D::orientation(int t) const
{
  const Triangle& tri = triangle(t);
  return orient2dDeterminant(point(tri.v[0]), point(tri.v[1]), point(tri.v[2]));
}

void Triangulation2D::link(int t, int i, int n, bool constrained)
{
  Triangle& tri = triangle(t);
  tri.nb[static_cast<std::size_t>(i)] = n;
  tri.constrained[static_cast<std::size_t>(i)] = constrained;
  if (n < 0)
    return;
  // The neighbour holds the same edge reversed: (v[i+2], v[i+1]).
  const int a = tri.v[static_cast<std::size_t>(next(i))];
  const int b = tri.v[static_cast<std::size_t>(prev(i))];
  Triangle& other = triangle(n);
  for (int j = 0; j < 3; ++j)
  {
    if (other.v[static_cast<std::size_t>(next(j))] == b &&
        other.v[static_cast<std::size_t>(prev(j))] == a)
    {
      other.nb[static_cast<std::size_t>(j)] = t;
      other.constrained[static_cast<std::size_t>(j)] = constrained;
      return;
    }
  }
}

bool Triangulation2D::canFlip(int t, int i) const
{
  const Triangle& tri = triangle(t);
  const int s = tri.nb[static_cast<std::size_t>(i)];
  if (s < 0)
    return false;
  const int j = mirrorEdge(t, i);
  const int a = tri.v[static_cast<std::size_t>(i)];
  const int b = tri.v[static_cast<std::size_t>(next(i))];
  const int c = tri.v[static_cast<std::size_t>(prev(i))];
  const int d = triangle(s).v[static_cast<std::size_t>(j)];
  return orient2dDeterminant(point(a), point(b), point(d)) > 0 &&
         orient2dDeterminant(point(d), point(c), point(a)) > 0;
}

void Triangulation2D::flip(int t, int i)
{
  const int s = triangle(t).nb[static_cast<std::size_t>(i)];
  const int j = mirrorEdge(t, i);
  const Triangle oldT = triangle(t), oldS = triangle(s);
  const auto ui = static_cast<std::size_t>(i), uj = static_cast<std::size_t>(j);
  const int a = oldT.v[ui], b = oldT.v[static_cast<std::size_t>(next(i))];
  const int c = oldT.v[static_cast<std::size_t>(prev(i))], d = oldS.v[uj];
  // Outer edges of the quad a, b, d, c with their neighbours and constraint flags.
  const int nAB = oldT.nb[static_cast<std::size_t>(prev(i))];
  const bool cAB = oldT.constrained[static_cast<std::size_t>(prev(i))];
  const int nCA = oldT.nb[static_cast<std::size_t>(next(i))];
  const bool cCA = oldT.constrained[static_cast<std::size_t>(next(i))];
  // In s = (d, c, b): edge (b, d) is opposite c, edge (d, c) opposite b.
  const int nBD = oldS.nb[static_cast<std::size_t>(next(j))];
  const bool cBD = oldS.constrained[static_cast<std::size_t>(next(j))];
  const int nDC = oldS.nb[static_cast<std::size_t>(prev(j))];
  const bool cDC = oldS.constrained[static_cast<std::size_t>(prev(j))];

  Triangle& newT = triangle(t);
  newT.v = { { a, b, d } };
  newT.nb = { { nBD, s, nAB } };
  newT.constrained = { { cBD, false, cAB } };
  Triangle& newS = triangle(s);
  newS.v = { { d, c, a } };
  newS.nb = { { nCA, t, nDC } };
  newS.constrained = { { cCA, false, cDC } };
  if (nBD >= 0)
    link(t, 0, nBD, cBD);
  if (nCA >= 0)
    link(s, 0, nCA, cCA);
}

int Triangulation2D::locate(const Eigen::Vector2d& p, int start, int maxSteps) const
{
  int t = start;
  for (int step = 0; step < maxSteps; ++step)
  {
    const Triangle& tri = triangle(t);
    bool moved = false;
    // Rotating the first edge tested avoids the cycles of a plain visibility walk.
    for (int k = 0; k < 3 && !moved; ++k)
    {
      const int i = (k + step) % 3;
      const auto ui = static_cast<std::size_t>(i);
      const int a = tri.v[static_cast<std::size_t>(next(i))];
      const int b = tri.v[static_cast<std::size_t>(prev(i))];
      if (orient2dDeterminant(point(a), point(b), p) < 0)
      {
        if (tri.nb[ui] < 0 || tri.constrained[ui])
          return -1;
        t = tri.nb[ui];
        moved = true;
      }
    }
    if (!moved)
      return t;
  }
  return -1;
}

void Triangulation2D::reconnectCavity(int seed, std::vector<int>& cavity)
{
  // Keep only the part of the cavity that is edge-connected to the seed.
  std::unordered_set<int> candidates;
  for (int t : cavity)
  {
    cavityStamp_[static_cast<std::size_t>(t)] = 0;
    if (!excluded(t))
      candidates.insert(t);
  }
  cavity.assign(1, seed);
  cavityStamp_[static_cast<std::size_t>(seed)] = stamp_;
  for (std::size_t k = 0; k < cavity.size(); ++k)
  {
    const Triangle& tri = triangle(cavity[k]);
    for (int i = 0; i < 3; ++i)
    {
      const int n = tri.nb[static_cast<std::size_t>(i)];
      if (n >= 0 && !tri.constrained[static_cast<std::size_t>(i)] && !inCavity(n) &&
          candidates.count(n) != 0)
      {
        cavityStamp_[static_cast<std::size_t>(n)] = stamp_;
        cavity.push_back(n);
      }
    }
  }
}

bool Triangulation2D::insert(const Eigen::Vector2d& p,
                             int containing,
                             const std::function<bool(int)>& inCavityTest,
                             Insertion& result,
                             int existingVertex,
                             const FanTest& acceptFan)
{
  ++stamp_;
  std::vector<int> cavity{ containing };
  cavityStamp_[static_cast<std::size_t>(containing)] = stamp_;
  for (std::size_t k = 0; k < cavity.size(); ++k)
  {
    const Triangle& tri = triangle(cavity[k]);
    for (int i = 0; i < 3; ++i)
    {
      const int n = tri.nb[static_cast<std::size_t>(i)];
      if (n >= 0 && !tri.constrained[static_cast<std::size_t>(i)] && !inCavity(n) &&
          inCavityTest(n))
      {
        cavityStamp_[static_cast<std::size_t>(n)] = stamp_;
        cavity.push_back(n);
      }
    }
  }

  std::vector<CavityEdge> boundary;
  // Each repair step adds or removes one triangle, and a removed triangle never returns.
  const std::size_t maxRepairs = 4 * cavity.size() + 16;
  bool starShaped = false;
  for (std::size_t repair = 0; repair < maxRepairs && !starShaped; ++repair)
  {
    boundary.clear();
    starShaped = true;
    int badTriangle = -1, badEdge = -1;
    for (std::size_t k = 0; k < cavity.size() && starShaped; ++k)
    {
      const Triangle& tri = triangle(cavity[k]);
      for (int i = 0; i < 3 && starShaped; ++i)
      {
        const auto ui = static_cast<std::size_t>(i);
        const int n = tri.nb[ui];
        if (n >= 0 && inCavity(n))
          continue;
        const int a = tri.v[static_cast<std::size_t>(next(i))];
        const int b = tri.v[static_cast<std::size_t>(prev(i))];
        if (orient2dDeterminant(point(a), point(b), p) > 0)
          boundary.push_back({ a, b, n, tri.constrained[ui] });
        else
        {
          starShaped = false;
          badTriangle = cavity[k];
          badEdge = i;
        }
      }
    }
    if (starShaped)
      break;
    const Triangle& bad = triangle(badTriangle);
    const auto ue = static_cast<std::size_t>(badEdge);
    if (badTriangle == containing)
    {
      // p lies on this edge of its own triangle: take the triangle beyond it too.
      const int n = bad.nb[ue];
      if (n < 0 || bad.constrained[ue] || excluded(n))
        return false;
      cavityStamp_[static_cast<std::size_t>(n)] = stamp_;
      cavity.push_back(n);
    }
    else
    {
      excludedStamp_[static_cast<std::size_t>(badTriangle)] = stamp_;
      reconnectCavity(containing, cavity);
    }
  }
  if (!starShaped)
    return false;

  // A star-shaped cavity has a simple boundary: every vertex starts exactly one edge.
  std::unordered_map<int, std::size_t> edgeFrom, edgeTo;
  for (std::size_t k = 0; k < boundary.size(); ++k)
  {
    if (!edgeFrom.emplace(boundary[k].a, k).second || !edgeTo.emplace(boundary[k].b, k).second)
      return false;
  }

  // A cavity that swallows a vertex would drop it from the mesh (a metric circle test on a fan
  // of slivers can take every triangle around one): no valid insertion there.
  for (const int t : cavity)
    for (const int v : triangle(t).v)
      if (edgeFrom.count(v) == 0)
        return false;

  if (acceptFan && !acceptFan(boundary))
    return false;

  const int vertex = existingVertex >= 0 ? existingVertex : addPoint(p);
  result.vertex = vertex;
  result.removed = cavity;
  result.created.clear();
  for (int t : cavity)
    kill(t);
  const int firstNew = triangleCount();
  for (const CavityEdge& e : boundary)
  {
    const int t = addTriangle(e.a, e.b, vertex);
    result.created.push_back(t);
    link(t, 2, e.outer, e.constrained);
  }
  for (std::size_t k = 0; k < boundary.size(); ++k)
  {
    const int t = firstNew + static_cast<int>(k);
    // Edge (b, p) opposite a: the fan triangle starting at b. Edge (p, a): the one ending at a.
    Triangle& tri = triangle(t);
    tri.nb[0] = firstNew + static_cast<int>(edgeFrom.at(boundary[k].b));
    tri.nb[1] = firstNew + static_cast<int>(edgeTo.at(boundary[k].a));
  }
  return true;
}

} // namespace afm
