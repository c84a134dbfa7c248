#include "EdgeFaceSwaps.h"

#include "Predicates.h"
#include "Quality.h"
#include "TetAdjacency.h"

#include <algorithm>

namespace afm
{
namespace
{

using Tet = std::array<int, 4>;

struct Swapper
{
  const std::vector<Eigen::Vector3d>& points;
  const std::vector<Tet>& tets;
  NodeTets adj;
  std::vector<char> touched;
  std::vector<double> tetS; // S of every input tet, asked for once per edge and face
  std::vector<Tet> created;
  mutable std::vector<int> edgeBuffer; // reused: the sweep asks for every edge of every tet

  const Eigen::Vector3d& p(int v) const { return points[static_cast<std::size_t>(v)]; }
  const Tet& tet(int t) const { return tets[static_cast<std::size_t>(t)]; }
  double quality(const Tet& t) const
  {
    return normalizedRadiusRatio(p(t[0]), p(t[1]), p(t[2]), p(t[3]));
  }
  double oldS(int t) const { return tetS[static_cast<std::size_t>(t)]; }
  bool positive(const Tet& t) const { return orient3d(p(t[0]), p(t[1]), p(t[2]), p(t[3])) > 0; }
  static bool has(const Tet& t, int v) { return std::find(t.begin(), t.end(), v) != t.end(); }

  // Tets containing both a and b: the intersection of two ascending lists.
  const std::vector<int>& edgeTets(int a, int b) const
  {
    std::vector<int>& out = edgeBuffer;
    out.clear();
    const int* ia = adj.ids.data() + adj.offsets[static_cast<std::size_t>(a)];
    const int* ea = adj.ids.data() + adj.offsets[static_cast<std::size_t>(a) + 1];
    const int* ib = adj.ids.data() + adj.offsets[static_cast<std::size_t>(b)];
    const int* eb = adj.ids.data() + adj.offsets[static_cast<std::size_t>(b) + 1];
    std::set_intersection(ia, ea, ib, eb, std::back_inserter(out));
    return out;
  }

  // 3-2 on edge (a,b) of tet t; t must be the lowest-numbered tet of the ring so each edge is
  // tried once.
  bool tryThreeTwo(int t, int a, int b)
  {
    const std::vector<int> ring = edgeTets(a, b);
    if (ring.size() != 3 || ring[0] != t)
      return false;
    for (int r : ring)
      if (touched[static_cast<std::size_t>(r)])
        return false;
    // The other two nodes of each ring tet; a closed ring (interior edge) uses three nodes,
    // each twice. A boundary edge with three tets would give four nodes.
    std::array<int, 6> others{};
    std::size_t n = 0;
    for (int r : ring)
      for (int v : tet(r))
        if (v != a && v != b)
          others[n++] = v;
    if (n != 6)
      return false;
    std::array<int, 3> rv{ others[0], others[1], -1 };
    for (int v : others)
      if (v != rv[0] && v != rv[1])
      {
        rv[2] = v;
        break;
      }
    for (int v : rv)
      if (v < 0 || std::count(others.begin(), others.end(), v) != 2)
        return false;

    // Valid only when a and b lie strictly on opposite sides of the new face.
    int oa = orient3d(p(rv[0]), p(rv[1]), p(rv[2]), p(a));
    int ob = orient3d(p(rv[0]), p(rv[1]), p(rv[2]), p(b));
    if (oa == 0 || ob == 0 || oa == ob)
      return false;
    Tet x{ rv[0], rv[1], rv[2], a };
    Tet y{ rv[0], rv[1], rv[2], b };
    std::swap(oa < 0 ? x[0] : y[0], oa < 0 ? x[1] : y[1]);

    double oldMin = std::min({ oldS(ring[0]), oldS(ring[1]), oldS(ring[2]) });
    if (!(std::min(quality(x), quality(y)) > oldMin))
      return false;
    for (int r : ring)
      touched[static_cast<std::size_t>(r)] = 1;
    created.push_back(x);
    created.push_back(y);
    return true;
  }

  // Edge removal for an interior edge (a,b) with a closed ring of 4..kMaxRing tets: the ring
  // polygon is triangulated as a fan from one of its nodes and every triangle joined to a and b
  // (the 4-4 swap when the ring has four nodes). The fan with the best worst S is kept. As in
  // 3-2, t must be the lowest-numbered tet around the edge.
  static constexpr std::size_t kMaxRing = 6;
  bool tryEdgeRemoval(int t, int a, int b)
  {
    const std::vector<int> around = edgeTets(a, b);
    const std::size_t n = around.size();
    if (n < 4 || n > kMaxRing || around[0] != t)
      return false;
    double oldMin = 1;
    for (int r : around)
    {
      if (touched[static_cast<std::size_t>(r)])
        return false;
      oldMin = std::min(oldMin, oldS(r));
    }
    // Each tet gives the ordered pair (x,y) with (a,b,x,y) positive; chained, the pairs give the
    // ring in one direction. A boundary edge does not close its chain.
    std::vector<std::array<int, 2>> pairs;
    for (int r : around)
    {
      std::array<int, 2> xy{};
      std::size_t m = 0;
      for (int v : tet(r))
        if (v != a && v != b)
          xy[m++] = v;
      if (orient3d(p(a), p(b), p(xy[0]), p(xy[1])) < 0)
        std::swap(xy[0], xy[1]);
      pairs.push_back(xy);
    }
    std::vector<int> ring{ pairs[0][0], pairs[0][1] };
    std::vector<char> used(n, 0);
    used[0] = 1;
    while (ring.size() < n + 1)
    {
      std::size_t next = n;
      for (std::size_t i = 0; i < n; ++i)
        if (!used[i] && pairs[i][0] == ring.back())
          next = i;
      if (next == n)
        return false;
      used[next] = 1;
      ring.push_back(pairs[next][1]);
    }
    if (ring.back() != ring.front())
      return false;
    ring.pop_back();

    // With this ring direction a lies below every ring-ordered triangle and b above: the new
    // tets (y,x,z,a) and (x,y,z,b) must all be positive (exact), which makes them a valid
    // triangulation of the same cavity.
    double bestMin = oldMin;
    std::vector<Tet> best, fan;
    for (std::size_t apex = 0; apex < n; ++apex)
    {
      fan.clear();
      double fanMin = 1;
      for (std::size_t i = 1; i + 1 < n && fanMin > bestMin; ++i)
      {
        int x = ring[apex], y = ring[(apex + i) % n], z = ring[(apex + i + 1) % n];
        Tet ta{ y, x, z, a }, tb{ x, y, z, b };
        if (!positive(ta) || !positive(tb))
        {
          fanMin = 0;
          break;
        }
        fanMin = std::min({ fanMin, quality(ta), quality(tb) });
        fan.push_back(ta);
        fan.push_back(tb);
      }
      if (fanMin > bestMin)
      {
        bestMin = fanMin;
        best = fan;
      }
    }
    if (best.empty())
      return false;
    for (int r : around)
      touched[static_cast<std::size_t>(r)] = 1;
    created.insert(created.end(), best.begin(), best.end());
    return true;
  }

  // 2-3 on the face of tet t opposite its local node k; t must be the lower-numbered of the two
  // tets sharing the face.
  bool tryTwoThree(int t, int k)
  {
    const Tet& t1 = tet(t);
    int d = t1[static_cast<std::size_t>(k)];
    std::array<int, 3> f{};
    for (int i = 0, n = 0; i < 4; ++i)
      if (i != k)
        f[static_cast<std::size_t>(n++)] = t1[static_cast<std::size_t>(i)];
    // Removing an even-indexed node leaves an odd permutation: swap to make (a,b,c,d) positive.
    if (k % 2 == 0)
      std::swap(f[0], f[1]);
    const int a = f[0], b = f[1], c = f[2];

    int neighbor = -1;
    for (int r : edgeTets(a, b))
      if (r != t && has(tet(r), c))
      {
        if (neighbor >= 0)
          return false; // non-manifold face
        neighbor = r;
      }
    if (neighbor < t || touched[static_cast<std::size_t>(neighbor)])
      return false; // boundary face, already tried, or busy this sweep
    int e = -1;
    for (int v : tet(neighbor))
      if (v != a && v != b && v != c)
        e = v;

    // Valid exactly when segment d-e crosses the interior of triangle abc.
    std::array<Tet, 3> fresh{ Tet{ a, b, e, d }, Tet{ b, c, e, d }, Tet{ c, a, e, d } };
    for (const Tet& n : fresh)
      if (!positive(n))
        return false;
    double oldMin = std::min(oldS(t), oldS(neighbor));
    double newMin = std::min({ quality(fresh[0]), quality(fresh[1]), quality(fresh[2]) });
    if (!(newMin > oldMin))
      return false;
    touched[static_cast<std::size_t>(t)] = 1;
    touched[static_cast<std::size_t>(neighbor)] = 1;
    created.insert(created.end(), fresh.begin(), fresh.end());
    return true;
  }
};

constexpr int kEdges[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };

} // namespace

SwapCounts swapTetMeshSweep(const std::vector<Eigen::Vector3d>& points,
                            std::vector<std::array<int, 4>>& tets,
                            std::vector<int>& origin,
                            bool allowTwoThree,
                            bool allowThreeTwo,
                            bool allowEdgeRemoval,
                            std::vector<char>* activeNodes)
{
  Swapper s{ points,
             tets,
             buildNodeTets(static_cast<int>(points.size()), tets),
             std::vector<char>(tets.size(), 0),
             {},
             {},
             {} };
  s.tetS.reserve(tets.size());
  for (const Tet& t : tets)
    s.tetS.push_back(s.quality(t));
  SwapCounts counts;
  for (int t = 0; t < static_cast<int>(tets.size()); ++t)
  {
    if (activeNodes)
    {
      const Tet& tt = tets[static_cast<std::size_t>(t)];
      if (!std::any_of(tt.begin(),
                       tt.end(),
                       [&](int v) { return (*activeNodes)[static_cast<std::size_t>(v)] != 0; }))
        continue;
    }
    bool done = false;
    for (int e = 0; allowThreeTwo && e < 6 && !done; ++e)
    {
      if (s.touched[static_cast<std::size_t>(t)])
        break;
      const Tet& tt = tets[static_cast<std::size_t>(t)];
      if (s.tryThreeTwo(t,
                        tt[static_cast<std::size_t>(kEdges[e][0])],
                        tt[static_cast<std::size_t>(kEdges[e][1])]))
      {
        ++counts.threeTwo;
        done = true;
      }
    }
    for (int e = 0; allowEdgeRemoval && e < 6 && !done; ++e)
    {
      if (s.touched[static_cast<std::size_t>(t)])
        break;
      const Tet& tt = tets[static_cast<std::size_t>(t)];
      if (s.tryEdgeRemoval(t,
                           tt[static_cast<std::size_t>(kEdges[e][0])],
                           tt[static_cast<std::size_t>(kEdges[e][1])]))
      {
        ++counts.edgeRemoval;
        done = true;
      }
    }
    for (int k = 0; allowTwoThree && k < 4 && !done; ++k)
    {
      if (s.touched[static_cast<std::size_t>(t)])
        break;
      if (s.tryTwoThree(t, k))
      {
        ++counts.twoThree;
        done = true;
      }
    }
  }
  if (activeNodes)
  {
    // Points do not move between sweeps, so only candidates whose tets changed can have become
    // possible: those all hold a node of a created tet.
    std::fill(activeNodes->begin(), activeNodes->end(), 0);
    for (const Tet& n : s.created)
      for (int v : n)
        (*activeNodes)[static_cast<std::size_t>(v)] = 1;
  }
  if (s.created.empty())
    return counts;

  std::vector<Tet> outTets;
  std::vector<int> outOrigin;
  outTets.reserve(tets.size() + s.created.size());
  outOrigin.reserve(tets.size() + s.created.size());
  for (std::size_t t = 0; t < tets.size(); ++t)
    if (!s.touched[t])
    {
      outTets.push_back(tets[t]);
      outOrigin.push_back(origin[t]);
    }
  for (const Tet& n : s.created)
  {
    outTets.push_back(n);
    outOrigin.push_back(-1);
  }
  tets.swap(outTets);
  origin.swap(outOrigin);
  return counts;
}

} // namespace afm
