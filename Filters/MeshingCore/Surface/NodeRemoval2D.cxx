#include "NodeRemoval2D.h"

#include "EdgeSwap2D.h"

#include <algorithm>
#include <limits>
#include <utility>

namespace afm
{
namespace
{

using Tri = Triangulation2D;

// The triangles around vertex v counter-clockwise from `start`; empty when the ring does not
// close through unconstrained edges (v on the boundary) or is implausibly long.
std::vector<int> ringOf(const Tri& tri, int v, int start)
{
  std::vector<int> ring;
  int t = start;
  do
  {
    if (ring.size() > 64)
      return {};
    ring.push_back(t);
    const Tri::Triangle& tr = tri.triangle(t);
    const int j = tri.vertexIndex(t, v);
    // Triangle (v, b, c): the next one counter-clockwise shares (v, c), the edge opposite b.
    const auto e = static_cast<std::size_t>(Tri::next(j));
    if (tr.nb[e] < 0 || tr.constrained[e])
      return {};
    t = tr.nb[e];
  } while (t != start);
  return ring;
}

double worstQuality(const FaceTriangulation& mesh, const std::vector<char>* near)
{
  double worst = std::numeric_limits<double>::infinity();
  for (int t = 0; t < mesh.tri.triangleCount(); ++t)
  {
    const Tri::Triangle& tr = mesh.tri.triangle(t);
    if (!tr.alive || mesh.collapsed(t))
      continue;
    if (near && !(*near)[static_cast<std::size_t>(tr.v[0])] &&
        !(*near)[static_cast<std::size_t>(tr.v[1])] && !(*near)[static_cast<std::size_t>(tr.v[2])])
      continue;
    worst = std::min(worst, mesh.quality(t));
  }
  return worst;
}

// Removes v from `mesh` (its ring given): false when no valid sequence of flips is found.
bool removeNode(FaceTriangulation& mesh, int v, std::vector<int> ring)
{
  Tri& tri = mesh.tri;
  mesh.countKeyEdges();
  const auto key = [&](int w) { return mesh.key[static_cast<std::size_t>(w)]; };
  // Key-edge counts of the triangles a flip replaces or makes; collapsed ones are not counted.
  const auto count = [&](const std::array<int, 3>& t, bool collapsed, int delta)
  {
    if (!collapsed)
      mesh.updateKeyEdges(t[0], t[1], t[2], delta);
  };
  while (ring.size() > 3)
  {
    // Flip an edge (v, c) of a ring triangle (v, b, c) with its neighbour (v, c, d): best new
    // triangle away from v first. One of the two may be the triangle on a degenerate boundary
    // segment (b, c) or (c, d); it then stays on that segment, now away from v.
    std::vector<std::pair<double, int>> flips; // (-quality, ring position)
    for (std::size_t r = 0; r < ring.size(); ++r)
    {
      const int t = ring[r];
      const int i = Tri::next(tri.vertexIndex(t, v));
      const Tri::Triangle& tr = tri.triangle(t);
      const int s = tr.nb[static_cast<std::size_t>(i)];
      if (s < 0 || !tri.canFlip(t, i))
        continue;
      const bool tc = mesh.collapsed(t), sc = mesh.collapsed(s);
      const int b = tr.v[static_cast<std::size_t>(i)];
      const int c = tr.v[static_cast<std::size_t>(Tri::next(i))];
      const int d = tri.triangle(s).v[static_cast<std::size_t>(tri.mirrorEdge(t, i))];
      const bool away = tc ? key(d) != key(b) : sc ? key(b) != key(c) : !mesh.repeatsNode(b, c, d);
      if (tc && sc)
        continue;
      if (away && !mesh.repeatsNode(d, v, b))
        flips.emplace_back(-(tc || sc ? mesh.quality(d, v, b) : mesh.quality(b, c, d)),
                           static_cast<int>(r));
    }
    std::sort(flips.begin(), flips.end());
    int flipped = -1;
    for (const auto& f : flips)
    {
      const int t = ring[static_cast<std::size_t>(f.second)];
      const int i = Tri::next(tri.vertexIndex(t, v));
      const Tri::Triangle& tr = tri.triangle(t);
      const int s = tr.nb[static_cast<std::size_t>(i)];
      const bool tc = mesh.collapsed(t), sc = mesh.collapsed(s);
      const int b = tr.v[static_cast<std::size_t>(i)];
      const int c = tr.v[static_cast<std::size_t>(Tri::next(i))];
      const int d = tri.triangle(s).v[static_cast<std::size_t>(tri.mirrorEdge(t, i))];
      // As in swapEdgesForQuality: no directed node-id edge twice (a tangle at a seam or pole).
      count({ b, c, v }, tc, -1);
      count({ d, v, c }, sc, -1);
      count({ b, c, d }, tc || sc, 1);
      count({ d, v, b }, false, 1);
      if ((!(tc || sc) && mesh.tangled(b, c, d)) || mesh.tangled(d, v, b))
      {
        count({ b, c, d }, tc || sc, -1);
        count({ d, v, b }, false, -1);
        count({ b, c, v }, tc, 1);
        count({ d, v, c }, sc, 1);
        continue;
      }
      tri.flip(t, i);
      flipped = s; // now (d, v, b)
      break;
    }
    if (flipped < 0)
      return false;
    ring = ringOf(tri, v, flipped);
    if (ring.empty())
      return false;
  }
  // Three triangles (v, b, c), (v, c, e), (v, e, b): the first becomes (e, b, c). A triangle on
  // a degenerate boundary segment (b, c) is the one kept, so the segment keeps its triangle.
  for (std::size_t r = 1; r < 3; ++r)
    if (mesh.collapsed(ring[r]))
      std::rotate(ring.begin(), ring.begin() + static_cast<std::ptrdiff_t>(r), ring.end());
  const int keep = ring[0];
  const int j = tri.vertexIndex(keep, v);
  Tri::Triangle merged = tri.triangle(keep);
  const int b = merged.v[static_cast<std::size_t>(Tri::next(j))];
  const int c = merged.v[static_cast<std::size_t>(Tri::prev(j))];
  int e = -1;
  for (int w : tri.triangle(ring[1]).v)
    if (w != v && w != b && w != c)
      e = w;
  const bool degenerate = mesh.collapsed(keep);
  if (e < 0 || (degenerate ? mesh.repeatsNode(e, b, b) || mesh.repeatsNode(e, c, c)
                           : mesh.repeatsNode(e, b, c)))
    return false;
  for (int t : ring)
  {
    const Tri::Triangle& tr = tri.triangle(t);
    if (!mesh.collapsed(t))
      mesh.updateKeyEdges(tr.v[0], tr.v[1], tr.v[2], -1);
  }
  merged.v[static_cast<std::size_t>(j)] = e;
  tri.triangle(keep).v = merged.v;
  if (!degenerate)
    mesh.updateKeyEdges(merged.v[0], merged.v[1], merged.v[2], 1);
  if (!(tri.orientation(keep) > 0) ||
      (!degenerate && mesh.tangled(merged.v[0], merged.v[1], merged.v[2])))
    return false;
  // The edges (c, e) and (e, b) take the outer neighbours of the two merged triangles.
  for (int r = 1; r < 3; ++r)
  {
    const int t = ring[static_cast<std::size_t>(r)];
    const Tri::Triangle tr = tri.triangle(t);
    const int k = tri.vertexIndex(t, v);
    const int outer = tr.nb[static_cast<std::size_t>(k)];
    const bool constrained = tr.constrained[static_cast<std::size_t>(k)];
    tri.kill(t);
    const int first = tr.v[static_cast<std::size_t>(Tri::next(k))];
    // Edge (first, ...) of `keep`: (c, e) is opposite b, (e, b) opposite c.
    const int slot = first == c ? Tri::next(j) : Tri::prev(j);
    tri.link(keep, slot, outer, constrained);
  }
  mesh.movable[static_cast<std::size_t>(v)] = false;
  return true;
}

} // namespace

int removeInteriorNodesForQuality(FaceTriangulation& mesh, double cutoff, int maxTries)
{
  if (!(cutoff > 0))
    return 0;
  int removed = 0, tries = 0;
  // Rounds: a node next to another poor node's triangles gains only once that one is gone.
  for (int round = 0; round < 4 && tries < maxTries; ++round)
  {
    // Candidates: movable vertices of poor triangles, worst triangle first (ties by vertex).
    std::vector<std::pair<double, int>> candidates;
    for (int t = 0; t < mesh.tri.triangleCount(); ++t)
    {
      const Tri::Triangle& tr = mesh.tri.triangle(t);
      if (!tr.alive || mesh.collapsed(t))
        continue;
      const double q = mesh.quality(t);
      for (int v : tr.v)
        if (q < cutoff && mesh.movable[static_cast<std::size_t>(v)])
          candidates.emplace_back(q, v);
    }
    std::sort(candidates.begin(), candidates.end());
    const int removedBefore = removed;
    std::vector<char> done(static_cast<std::size_t>(mesh.tri.pointCount()), 0);
    for (const auto& candidate : candidates)
    {
      const int v = candidate.second;
      if (done[static_cast<std::size_t>(v)] || !mesh.movable[static_cast<std::size_t>(v)] ||
          tries >= maxTries)
        continue;
      done[static_cast<std::size_t>(v)] = 1;
      int start = -1;
      for (int t = 0; t < mesh.tri.triangleCount() && start < 0; ++t)
        if (mesh.tri.triangle(t).alive && mesh.tri.vertexIndex(t, v) >= 0)
          start = t;
      const std::vector<int> ring = start < 0 ? std::vector<int>() : ringOf(mesh.tri, v, start);
      if (ring.empty())
        continue;
      std::vector<char> near(static_cast<std::size_t>(mesh.tri.pointCount()), 0);
      for (int t : ring)
        for (int w : mesh.tri.triangle(t).v)
          near[static_cast<std::size_t>(w)] = 1;
      ++tries;
      FaceTriangulation trial = mesh;
      if (!removeNode(trial, v, ring))
        continue;
      swapEdgesForQuality(trial);
      if (worstQuality(trial, &near) > worstQuality(mesh, &near) + 1e-6 &&
          worstQuality(trial, nullptr) >= worstQuality(mesh, nullptr))
      {
        mesh = std::move(trial);
        ++removed;
      }
    }
    if (removed == removedBefore)
      break;
  }
  mesh.countKeyEdges();
  return removed;
}

} // namespace afm
