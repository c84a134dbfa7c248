#include "EdgeFaceSwaps.h"
#include "MeshChecks.h"
#include "NodeCollapse.h"
#include "QualitySmoothing.h"
#include "TetMeshOptimizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>

using namespace afm;
using namespace afm::testing;
using Tet = std::array<int, 4>;

namespace
{

struct Mesh
{
  Points points;
  Tets tets;
  std::vector<int> origin;
  std::vector<bool> fixed;
};

// Own generator: std:: distributions are not identical across standard libraries.
struct Lcg
{
  std::uint64_t state;
  double next() // uniform in [-1, 1)
  {
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return static_cast<double>(state >> 11) / 4503599627370496.0 - 1.0;
  }
};

// The unit cube as an n^3 grid, each cell split into the 6 Kuhn tets around its main diagonal
// (the same split in every cell, so the mesh is conforming). Interior nodes are jittered by up
// to `jitter` cell sizes per coordinate; surface nodes are fixed.
Mesh jitteredGrid(int n, double jitter, std::uint64_t seed)
{
  Mesh m;
  const double h = 1.0 / n;
  Lcg rng{ seed };
  auto id = [n](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
      {
        bool surface = i == 0 || j == 0 || k == 0 || i == n || j == n || k == n;
        Eigen::Vector3d p(i * h, j * h, k * h);
        if (!surface)
          for (int d = 0; d < 3; ++d)
            p[d] += jitter * h * rng.next();
        m.points.push_back(p);
        m.fixed.push_back(surface);
      }
  const int perms[6][3] = { { 0, 1, 2 }, { 0, 2, 1 }, { 1, 0, 2 },
                            { 1, 2, 0 }, { 2, 0, 1 }, { 2, 1, 0 } };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& perm : perms)
        {
          std::array<int, 3> c{ i, j, k };
          std::array<int, 4> t{};
          t[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s)
          {
            ++c[static_cast<std::size_t>(perm[s])];
            t[static_cast<std::size_t>(s) + 1] = id(c[0], c[1], c[2]);
          }
          const auto& p = m.points;
          if (orient3d(p[static_cast<std::size_t>(t[0])],
                       p[static_cast<std::size_t>(t[1])],
                       p[static_cast<std::size_t>(t[2])],
                       p[static_cast<std::size_t>(t[3])]) < 0)
            std::swap(t[0], t[1]);
          m.tets.push_back(t);
        }
  for (int t = 0; t < static_cast<int>(m.tets.size()); ++t)
    m.origin.push_back(t);
  return m;
}

// Body-centred cubic mesh of the unit cube: n^3 cells with a node at each centre; two adjacent
// centres and the four edges of their shared square give four tets, and on the cube's surface
// the pyramid from a centre to its square is split in two. Closer to an advancing-front mesh than
// the Kuhn grid (interior tets S 0.95); jitter as in jitteredGrid.
Mesh jitteredBcc(int n, double jitter, std::uint64_t seed)
{
  Mesh m;
  const double h = 1.0 / n;
  Lcg rng{ seed };
  auto corner = [n](int i, int j, int k) { return (k * (n + 1) + j) * (n + 1) + i; };
  const int nc = (n + 1) * (n + 1) * (n + 1);
  auto center = [n, nc](int i, int j, int k) { return nc + (k * n + j) * n + i; };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
      {
        bool surface = i == 0 || j == 0 || k == 0 || i == n || j == n || k == n;
        Eigen::Vector3d p(i * h, j * h, k * h);
        if (!surface)
          for (int d = 0; d < 3; ++d)
            p[d] += jitter * h * rng.next();
        m.points.push_back(p);
        m.fixed.push_back(surface);
      }
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
      {
        Eigen::Vector3d p((i + 0.5) * h, (j + 0.5) * h, (k + 0.5) * h);
        for (int d = 0; d < 3; ++d)
          p[d] += jitter * h * rng.next();
        m.points.push_back(p);
        m.fixed.push_back(false);
      }
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (int axis = 0; axis < 3; ++axis)
          for (int side = 0; side < 2; ++side)
          {
            // The square of cell (i,j,k) on its `side` face normal to `axis`.
            std::array<int, 3> c{ i, j, k };
            std::array<int, 3> base = c;
            base[static_cast<std::size_t>(axis)] += side;
            const int u = (axis + 1) % 3, w = (axis + 2) % 3;
            std::array<int, 4> q{};
            const int du[4] = { 0, 1, 1, 0 }, dw[4] = { 0, 0, 1, 1 };
            for (int s = 0; s < 4; ++s)
            {
              std::array<int, 3> x = base;
              x[static_cast<std::size_t>(u)] += du[s];
              x[static_cast<std::size_t>(w)] += dw[s];
              q[static_cast<std::size_t>(s)] = corner(x[0], x[1], x[2]);
            }
            std::array<int, 3> other = c;
            other[static_cast<std::size_t>(axis)] += side == 0 ? -1 : 1;
            int o = other[static_cast<std::size_t>(axis)];
            const int c1 = center(i, j, k);
            if (o < 0 || o >= n)
            {
              m.tets.push_back({ c1, q[0], q[1], q[2] });
              m.tets.push_back({ c1, q[0], q[2], q[3] });
            }
            else if (side == 1) // each interior square once
            {
              const int c2 = center(other[0], other[1], other[2]);
              for (int s = 0; s < 4; ++s)
                m.tets.push_back({ c1,
                                   c2,
                                   q[static_cast<std::size_t>(s)],
                                   q[static_cast<std::size_t>((s + 1) % 4)] });
            }
          }
  for (auto& t : m.tets)
  {
    const auto& p = m.points;
    if (orient3d(p[static_cast<std::size_t>(t[0])],
                 p[static_cast<std::size_t>(t[1])],
                 p[static_cast<std::size_t>(t[2])],
                 p[static_cast<std::size_t>(t[3])]) < 0)
      std::swap(t[0], t[1]);
  }
  for (int t = 0; t < static_cast<int>(m.tets.size()); ++t)
    m.origin.push_back(t);
  return m;
}

double worstIncident(const Mesh& m, int v, const Eigen::Vector3d& q)
{
  double w = 1;
  for (const auto& t : m.tets)
    if (std::find(t.begin(), t.end(), v) != t.end())
    {
      std::array<Eigen::Vector3d, 4> c;
      for (int i = 0; i < 4; ++i)
        c[static_cast<std::size_t>(i)] =
          t[static_cast<std::size_t>(i)] == v
            ? q
            : m.points[static_cast<std::size_t>(t[static_cast<std::size_t>(i)])];
      if (orient3d(c[0], c[1], c[2], c[3]) <= 0)
        return 0;
      w = std::min(w, tetRadiusRatio(c[0], c[1], c[2], c[3]));
    }
  return w;
}

// Drags interior node v towards the plane of the face opposite it in its first tet, as far as
// every incident tet stays valid: the node ends next to a degenerate configuration.
void flattenAt(Mesh& m, int v)
{
  const auto* first = &m.tets[0];
  for (const auto& t : m.tets)
    if (std::find(t.begin(), t.end(), v) != t.end())
    {
      first = &t;
      break;
    }
  std::array<Eigen::Vector3d, 3> f;
  for (int i = 0, n = 0; i < 4; ++i)
    if ((*first)[static_cast<std::size_t>(i)] != v)
      f[static_cast<std::size_t>(n++)] =
        m.points[static_cast<std::size_t>((*first)[static_cast<std::size_t>(i)])];
  Eigen::Vector3d normal = (f[1] - f[0]).cross(f[2] - f[0]).normalized();
  const Eigen::Vector3d p = m.points[static_cast<std::size_t>(v)];
  const Eigen::Vector3d target = p - normal * normal.dot(p - f[0]);
  double lo = 0, hi = 1;
  for (int it = 0; it < 60; ++it)
  {
    double mid = 0.5 * (lo + hi);
    (worstIncident(m, v, p + mid * (target - p)) > 0 ? lo : hi) = mid;
  }
  m.points[static_cast<std::size_t>(v)] = p + lo * (target - p);
}

void print(const char* name, const Stats& s)
{
  std::printf("%-22s minS %.3g  meanS %.4f  S>=0.8 %.1f%%  min dihedral %.2f deg\n",
              name,
              s.minS,
              s.meanS,
              100 * s.fractionAbove08,
              s.minDihedral);
}

// Every invariant the optimizer promises, checked against the input mesh: nodes may have been
// removed (collapses), so the output is compared through the report's nodeOrigin.
void expectInvariants(const Mesh& before, const Mesh& after, const TetOptimizationReport& r)
{
  EXPECT_TRUE(allPositive(after.points, after.tets));
  EXPECT_TRUE(facesUsedAtMostTwice(after.tets));
  ASSERT_TRUE(nodeOriginAscending(r.nodeOrigin, before.points.size(), after.points.size()));
  EXPECT_EQ(before.points.size() + static_cast<std::size_t>(r.sliverInsertions) -
              after.points.size(),
            static_cast<std::size_t>(r.collapses));
  const Tets inInput = inInputNumbering(after.tets, r.nodeOrigin);
  EXPECT_EQ(boundaryFaces(before.tets), boundaryFaces(inInput));
  // Every fixed node is still there, where it was.
  std::size_t fixedAfter = 0;
  for (std::size_t i = 0; i < after.points.size(); ++i)
  {
    if (r.nodeOrigin[i] < 0)
      continue; // inserted at a sliver
    const std::size_t from = static_cast<std::size_t>(r.nodeOrigin[i]);
    if (before.fixed[from])
    {
      ++fixedAfter;
      EXPECT_TRUE(before.points[from] == after.points[i]) << "fixed node " << from << " moved";
    }
  }
  EXPECT_EQ(fixedAfter,
            static_cast<std::size_t>(std::count(before.fixed.begin(), before.fixed.end(), true)));
  double v0 = totalVolume(before.points, before.tets);
  EXPECT_NEAR(totalVolume(after.points, after.tets), v0, 1e-12 * v0);
  ASSERT_EQ(after.origin.size(), after.tets.size());
  int created = 0;
  for (std::size_t t = 0; t < after.tets.size(); ++t)
  {
    int o = after.origin[t];
    if (o < 0)
    {
      ++created;
      continue;
    }
    auto a = inInput[t], b = before.tets[static_cast<std::size_t>(o)];
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    EXPECT_EQ(a, b) << "tet " << t << " does not match its origin " << o;
  }
  EXPECT_EQ(created > 0, r.swaps + r.collapses > 0);
  Stats s0 = stats(before.points, before.tets), s1 = stats(after.points, after.tets);
  EXPECT_DOUBLE_EQ(r.minSBefore, s0.minS);
  EXPECT_DOUBLE_EQ(r.minSAfter, s1.minS);
  EXPECT_NEAR(r.meanSBefore, s0.meanS, 1e-12);
  EXPECT_NEAR(r.meanSAfter, s1.meanS, 1e-12);
  EXPECT_GE(s1.minS, s0.minS);
  EXPECT_GT(s1.meanS, s0.meanS);
}

} // namespace

TEST(TetMeshOptimizer, JitteredGridImproves)
{
  const Mesh before = jitteredGrid(8, 0.2, 7);
  ASSERT_TRUE(allPositive(before.points, before.tets));
  Mesh m = before;
  TetOptimizationReport r =
    optimizeTetMesh(m.points, m.tets, m.origin, m.fixed, testOptimizationOptions());
  print("jittered grid before", stats(before.points, before.tets));
  print("jittered grid after", stats(m.points, m.tets));
  std::printf("nodes moved %d, swaps %d\n", r.nodesMoved, r.swaps);
  expectInvariants(before, m, r);
  EXPECT_GT(r.nodesMoved, 0);
}

TEST(TetMeshOptimizer, SmoothingAloneImproves)
{
  const Mesh before = jitteredGrid(6, 0.2, 11);
  Mesh m = before;
  TetOptimizationOptions o = testOptimizationOptions();
  o.swaps = false;
  o.collapses = false;
  TetOptimizationReport r = optimizeTetMesh(m.points, m.tets, m.origin, m.fixed, o);
  print("smoothing only after", stats(m.points, m.tets));
  expectInvariants(before, m, r);
  EXPECT_EQ(r.swaps, 0);
  EXPECT_EQ(m.tets, before.tets);
  EXPECT_GT(r.nodesMoved, 0);
}

TEST(TetMeshOptimizer, FlattenedSliverIsRemoved)
{
  Mesh before = jitteredGrid(6, 0.1, 3);
  const int center = (3 * 7 + 3) * 7 + 3;
  ASSERT_FALSE(before.fixed[static_cast<std::size_t>(center)]);
  flattenAt(before, center);
  ASSERT_TRUE(allPositive(before.points, before.tets));
  Stats s0 = stats(before.points, before.tets);
  ASSERT_LT(s0.minS, 1e-3);
  Mesh m = before;
  TetOptimizationReport r =
    optimizeTetMesh(m.points, m.tets, m.origin, m.fixed, testOptimizationOptions());
  print("flattened before", s0);
  print("flattened after", stats(m.points, m.tets));
  expectInvariants(before, m, r);
  EXPECT_GT(r.minSAfter, 0.3);
}

TEST(TetMeshOptimizer, JitteredBccImproves)
{
  const Mesh before = jitteredBcc(8, 0.25, 21);
  ASSERT_TRUE(allPositive(before.points, before.tets));
  Mesh m = before;
  TetOptimizationReport r =
    optimizeTetMesh(m.points, m.tets, m.origin, m.fixed, testOptimizationOptions());
  print("jittered BCC before", stats(before.points, before.tets));
  print("jittered BCC after", stats(m.points, m.tets));
  std::printf("nodes moved %d, swaps %d, tets %zu -> %zu\n",
              r.nodesMoved,
              r.swaps,
              before.tets.size(),
              m.tets.size());
  expectInvariants(before, m, r);
  // The targets, met on this mesh.
  Stats s = stats(m.points, m.tets);
  EXPECT_GE(s.meanS, 0.87);
  EXPECT_GE(s.fractionAbove08, 0.85);
  EXPECT_GE(s.minDihedral, 10.0);
}

TEST(TetMeshOptimizer, FlattenedSliverInBccIsRemoved)
{
  Mesh before = jitteredBcc(6, 0.1, 13);
  const int center = (3 * 7 + 3) * 7 + 3; // an interior cube corner
  ASSERT_FALSE(before.fixed[static_cast<std::size_t>(center)]);
  flattenAt(before, center);
  ASSERT_TRUE(allPositive(before.points, before.tets));
  Stats s0 = stats(before.points, before.tets);
  ASSERT_LT(s0.minS, 1e-3);
  ASSERT_LT(s0.minDihedral, 1.0);
  Mesh m = before;
  TetOptimizationReport r =
    optimizeTetMesh(m.points, m.tets, m.origin, m.fixed, testOptimizationOptions());
  print("flattened BCC before", s0);
  print("flattened BCC after", stats(m.points, m.tets));
  expectInvariants(before, m, r);
  Stats s = stats(m.points, m.tets);
  EXPECT_GE(s.minDihedral, 10.0);
  EXPECT_GE(s.meanS, 0.87);
}

TEST(TetMeshOptimizer, FixedNodesOnlyAllowSwaps)
{
  Mesh before = jitteredBcc(5, 0.3, 5);
  std::fill(before.fixed.begin(), before.fixed.end(), true);
  Mesh m = before;
  TetOptimizationReport r =
    optimizeTetMesh(m.points, m.tets, m.origin, m.fixed, testOptimizationOptions());
  std::printf("fixed BCC: swaps %d\n", r.swaps);
  EXPECT_GT(r.swaps, 0);
  EXPECT_EQ(r.nodesMoved, 0);
  // Fixed nodes stay; nodes inserted at slivers come after them.
  ASSERT_GE(m.points.size(), before.points.size());
  EXPECT_EQ(Points(m.points.begin(), m.points.begin() + static_cast<long>(before.points.size())),
            before.points);
  expectInvariants(before, m, r);
}

TEST(TetMeshOptimizer, Deterministic)
{
  const Mesh before = jitteredGrid(6, 0.2, 9);
  Mesh a = before, b = before;
  const TetOptimizationReport ra =
    optimizeTetMesh(a.points, a.tets, a.origin, a.fixed, testOptimizationOptions());
  const TetOptimizationReport rb =
    optimizeTetMesh(b.points, b.tets, b.origin, b.fixed, testOptimizationOptions());
  ASSERT_EQ(a.points.size(), b.points.size());
  EXPECT_TRUE(bitwiseEqual(a.points, b.points));
  EXPECT_EQ(a.tets, b.tets);
  EXPECT_EQ(a.origin, b.origin);
  EXPECT_EQ(ra.nodeOrigin, rb.nodeOrigin);
}

TEST(TetMeshOptimizer, ActiveNodeSweepsMatchFullSweeps)
{
  // Later swap sweeps visit only the nodes of the tets created before; with the points fixed
  // they must find exactly the swaps that full sweeps find.
  const Mesh before = jitteredBcc(6, 0.3, 17);
  Mesh full = before, partial = before;
  std::vector<char> active(before.points.size(), 1);
  int total = 0, sweepsWithSwaps = 0;
  for (int sweep = 0; sweep < 20; ++sweep)
  {
    SwapCounts a = swapTetMeshSweep(full.points, full.tets, full.origin);
    SwapCounts b =
      swapTetMeshSweep(partial.points, partial.tets, partial.origin, true, true, true, &active);
    EXPECT_EQ(a.twoThree, b.twoThree);
    EXPECT_EQ(a.threeTwo, b.threeTwo);
    EXPECT_EQ(a.edgeRemoval, b.edgeRemoval);
    ASSERT_EQ(full.tets, partial.tets) << "sweep " << sweep;
    total += a.twoThree + a.threeTwo + a.edgeRemoval;
    if (a.twoThree + a.threeTwo + a.edgeRemoval == 0)
      break;
    ++sweepsWithSwaps;
  }
  EXPECT_GT(total, 0);
  EXPECT_GE(sweepsWithSwaps, 2); // the partial sweeps were exercised
  EXPECT_EQ(full.origin, partial.origin);
  EXPECT_TRUE(allPositive(partial.points, partial.tets));
  EXPECT_EQ(boundaryFaces(before.tets), boundaryFaces(partial.tets));
}

TEST(TetMeshOptimizer, SameResultForAnyThreadCount)
{
  // Smoothing runs the nodes of one colour in parallel: 1, 2 and 3 threads must give bitwise
  // the same points and tets. Every colour is split between the threads.
  const Mesh before = jitteredBcc(8, 0.25, 23);
  ASSERT_TRUE(allPositive(before.points, before.tets));
  std::vector<Mesh> runs;
  std::vector<TetOptimizationReport> reports;
  for (int threads : { 1, 2, 3 })
  {
    Mesh m = before;
    TetOptimizationOptions o = testOptimizationOptions();
    o.threads = threads;
    o.minNodesPerThread = 1;
    TetOptimizationReport r = optimizeTetMesh(m.points, m.tets, m.origin, m.fixed, o);
    if (threads == 1)
      expectInvariants(before, m, r);
    runs.push_back(m);
    reports.push_back(r);
  }
  for (std::size_t k = 1; k < runs.size(); ++k)
  {
    ASSERT_EQ(runs[0].points.size(), runs[k].points.size());
    EXPECT_TRUE(bitwiseEqual(runs[0].points, runs[k].points));
    EXPECT_EQ(runs[0].tets, runs[k].tets);
    EXPECT_EQ(runs[0].origin, runs[k].origin);
    EXPECT_EQ(reports[0].nodeOrigin, reports[k].nodeOrigin);
  }
  EXPECT_GT(reports[0].nodesMoved, 0);
}

TEST(TetMeshOptimizer, ActiveSmoothingMatchesFullSmoothing)
{
  // A smoothing sweep that tries only the nodes whose star changed in the sweep before (and
  // those a move of this sweep reaches) gives bitwise what a sweep over every node gives. Free:
  // the cell centres with i+j+k even (no two share a tet, so each settles on its own and is
  // then skipped) and the interior cell corners below z = 0.5 (which keep interacting).
  const int n = 6;
  Mesh m = jitteredBcc(n, 0.25, 31);
  const std::size_t corners = static_cast<std::size_t>((n + 1) * (n + 1) * (n + 1));
  for (std::size_t i = 0; i < m.points.size(); ++i)
  {
    if (i >= corners)
    {
      const int c = static_cast<int>(i - corners);
      m.fixed[i] = (c % n + c / n % n + c / (n * n)) % 2 != 0;
    }
    else if (!m.fixed[i])
      m.fixed[i] = m.points[i].z() > 0.5;
  }
  ASSERT_TRUE(allPositive(m.points, m.tets));
  std::vector<bool> moved(m.points.size(), false);
  std::vector<char> changed(m.points.size(), 1);
  int skipped = 0;
  for (int sweep = 0; sweep < 8; ++sweep)
  {
    const std::vector<char> active = changed;
    Points full = m.points;
    std::vector<bool> movedFull = moved;
    smoothTetMeshSweep(full, m.tets, m.fixed, movedFull);
    std::fill(changed.begin(), changed.end(), 0);
    smoothTetMeshSweep(m.points, m.tets, m.fixed, moved, {}, &active, &changed);
    ASSERT_TRUE(bitwiseEqual(full, m.points)) << "sweep " << sweep;
    for (std::size_t i = 0; i < active.size(); ++i)
      skipped += !m.fixed[i] && !active[i] ? 1 : 0;
  }
  std::printf("free nodes skipped over 8 sweeps: %d\n", skipped);
  EXPECT_GT(skipped, 0);
}

TEST(TetMeshOptimizer, MoveActivatesLaterNeighbours)
{
  // Only node u is flagged; once it moves, its free neighbours of later colours are tried in the
  // same sweep (and move: the mesh is jittered). Every other node that moves is in the star of
  // one that moved.
  Mesh m = jitteredBcc(4, 0.25, 41);
  const std::size_t n = m.points.size();
  std::size_t u = 0;
  while (m.fixed[u])
    ++u; // the first free node: colour 0
  std::vector<char> active(n, 0), changed(n, 0);
  active[u] = 1;
  std::vector<bool> moved(n, false);
  smoothTetMeshSweep(m.points, m.tets, m.fixed, moved, {}, &active, &changed);
  ASSERT_TRUE(moved[u]);
  std::set<std::size_t> star;
  for (const auto& t : m.tets)
    if (std::find(t.begin(), t.end(), static_cast<int>(u)) != t.end())
      for (int v : t)
        star.insert(static_cast<std::size_t>(v));
  int neighboursMoved = 0;
  for (std::size_t v = 0; v < n; ++v)
  {
    if (moved[v])
    {
      EXPECT_TRUE(changed[v]);
    }
    if (star.count(v) && v != u && moved[v])
      ++neighboursMoved;
  }
  EXPECT_GT(neighboursMoved, 0);
  EXPECT_TRUE(allPositive(m.points, m.tets));
}

namespace
{
// One free node (index 6, off-centre) inside a fixed irregular octahedron: eight tets.
Mesh octahedronStar(const Eigen::Vector3d& inner)
{
  Mesh m;
  m.points = { { 1.0, 0, 0 }, { -0.9, 0, 0 }, { 0, 1.3, 0 }, { 0, -1.1, 0 },
               { 0, 0, 0.8 }, { 0, 0, -1.0 }, inner };
  m.fixed = { true, true, true, true, true, true, false };
  for (int x : { 0, 1 })
    for (int y : { 2, 3 })
      for (int z : { 4, 5 })
        m.tets.push_back({ 6, x, y, z });
  for (auto& t : m.tets)
    if (orient3d(m.points[static_cast<std::size_t>(t[0])],
                 m.points[static_cast<std::size_t>(t[1])],
                 m.points[static_cast<std::size_t>(t[2])],
                 m.points[static_cast<std::size_t>(t[3])]) < 0)
      std::swap(t[0], t[1]);
  m.origin = { 0, 1, 2, 3, 4, 5, 6, 7 };
  return m;
}
} // namespace

TEST(TetMeshOptimizer, LogPhaseRaisesTheMean)
{
  // Max-min alone stops moving a node once its worst tet is as good as it gets; the sum(log S)
  // phase (which may give back worst S down to where the node started) keeps improving the
  // other tets. One free node in a fixed octahedron: a small gain, never below the start.
  {
    const Mesh start = octahedronStar({ 0.35, -0.3, 0.1 });
    ASSERT_TRUE(allPositive(start.points, start.tets));
    const Stats s0 = stats(start.points, start.tets);
    Stats result[2];
    for (int withLog : { 0, 1 })
    {
      Mesh m = start;
      std::vector<bool> moved(m.points.size(), false);
      SmoothingSweepOptions o;
      o.smoothObjective = withLog != 0;
      for (int sweep = 0; sweep < 30; ++sweep)
        smoothTetMeshSweep(m.points, m.tets, m.fixed, moved, o);
      EXPECT_TRUE(allPositive(m.points, m.tets));
      result[withLog] = stats(m.points, m.tets);
      EXPECT_GE(result[withLog].minS, s0.minS);
    }
    EXPECT_GT(result[1].meanS, result[0].meanS);
  }
  // On a whole mesh the gain is large: smoothing only, as many passes as it takes.
  const Mesh before = jitteredBcc(6, 0.25, 43);
  Stats result[2];
  for (int withLog : { 0, 1 })
  {
    Mesh m = before;
    TetOptimizationOptions o = testOptimizationOptions();
    o.swaps = false;
    o.collapses = false;
    o.smoothObjective = withLog != 0;
    o.passes = 20;
    TetOptimizationReport r = optimizeTetMesh(m.points, m.tets, m.origin, m.fixed, o);
    expectInvariants(before, m, r);
    result[withLog] = stats(m.points, m.tets);
  }
  std::printf("BCC smoothing: max-min mean %.4f (%.1f%% >= 0.8), with log phase mean %.4f "
              "(%.1f%%)\n",
              result[0].meanS,
              100 * result[0].fractionAbove08,
              result[1].meanS,
              100 * result[1].fractionAbove08);
  // (Here the fraction >= 0.8 drops, 92% -> 84%: the log phase balances the half-pyramids on
  // the fixed cube faces. On advancing-front meshes it rises, see README.md.)
  EXPECT_GT(result[1].meanS, result[0].meanS + 0.01);
}

TEST(TetMeshOptimizer, PassesStopWhenTheMeanStopsRising)
{
  const Mesh before = jitteredGrid(6, 0.2, 15);
  Mesh m = before;
  TetOptimizationOptions o = testOptimizationOptions();
  o.passes = 50;
  TetOptimizationReport r = optimizeTetMesh(m.points, m.tets, m.origin, m.fixed, o);
  expectInvariants(before, m, r);
  ASSERT_EQ(static_cast<int>(r.passMeanS.size()), r.passes);
  ASSERT_GE(r.passes, 2);
  EXPECT_LT(r.passes, 50);
  // Every pass but the last gained at least minMeanGain; the last gained less.
  for (int p = 1; p + 1 < r.passes; ++p)
    EXPECT_GE(r.passMeanS[static_cast<std::size_t>(p)] -
                r.passMeanS[static_cast<std::size_t>(p) - 1],
              o.minMeanGain);
  EXPECT_LT(r.passMeanS.back() - r.passMeanS[r.passMeanS.size() - 2], o.minMeanGain);
  EXPECT_DOUBLE_EQ(r.passMeanS.back(), r.meanSAfter);
}

namespace
{
// A regular tetrahedron (fixed) with node `inner` inside it, its four tets around the inner
// node. With `innerFirst` the inner node is node 0 (so removing it renumbers the others).
Mesh splitRegularTet(const Eigen::Vector3d& inner, bool innerFirst)
{
  Mesh m;
  const Points corners = { { 1, 1, 1 }, { 1, -1, -1 }, { -1, 1, -1 }, { -1, -1, 1 } };
  const int c = innerFirst ? 1 : 0, v = innerFirst ? 0 : 4;
  if (innerFirst)
    m.points.push_back(inner);
  m.points.insert(m.points.end(), corners.begin(), corners.end());
  if (!innerFirst)
    m.points.push_back(inner);
  m.fixed.assign(5, true);
  m.fixed[static_cast<std::size_t>(v)] = false;
  Tet outer{ c, c + 1, c + 2, c + 3 };
  if (orient3d(m.points[static_cast<std::size_t>(c)],
               m.points[static_cast<std::size_t>(c + 1)],
               m.points[static_cast<std::size_t>(c + 2)],
               m.points[static_cast<std::size_t>(c + 3)]) < 0)
    std::swap(outer[0], outer[1]);
  for (int k = 0; k < 4; ++k)
  {
    Tet t = outer;
    t[static_cast<std::size_t>(k)] = v; // same orientation as the outer tet
    m.tets.push_back(t);
    m.origin.push_back(k);
  }
  return m;
}
} // namespace

TEST(NodeCollapse, CentroidOfRegularTetIsRemoved)
{
  // The centroid is the best place for the inner node (smoothing cannot raise the worst S of its
  // four tets, S 0.36): only removing it gives the regular tet back (S 1).
  for (bool innerFirst : { false, true })
  {
    const Mesh before = splitRegularTet({ 0, 0, 0 }, innerFirst);
    ASSERT_TRUE(allPositive(before.points, before.tets));
    Mesh m = before;
    TetOptimizationReport r =
      optimizeTetMesh(m.points, m.tets, m.origin, m.fixed, testOptimizationOptions());
    EXPECT_EQ(r.collapses, 1);
    ASSERT_EQ(m.tets.size(), 1u);
    ASSERT_EQ(m.points.size(), 4u);
    EXPECT_EQ(r.nodeOrigin,
              innerFirst ? (std::vector<int>{ 1, 2, 3, 4 }) : (std::vector<int>{ 0, 1, 2, 3 }));
    EXPECT_EQ(m.origin, std::vector<int>{ -1 });
    EXPECT_LT(r.minSBefore, 0.5);
    EXPECT_NEAR(r.minSAfter, 1.0, 1e-12);
    expectInvariants(before, m, r);
    // Off by default: the node stays.
    Mesh off = before;
    TetOptimizationOptions o = testOptimizationOptions();
    o.collapses = false;
    TetOptimizationReport r2 = optimizeTetMesh(off.points, off.tets, off.origin, off.fixed, o);
    EXPECT_EQ(r2.collapses, 0);
    EXPECT_EQ(off.points.size(), 5u);
    EXPECT_EQ(off.tets.size(), 4u);
  }
}

TEST(NodeCollapse, ReferencesBoundTheLoss)
{
  // Four tets of S s each become one of S 1: the sum of S drops by 4s - 1 for 3 tets fewer,
  // allowed when 3 * referenceMeanS is at least that.
  const Mesh start = splitRegularTet({ 0, 0, 0 }, false);
  const double s = stats(start.points, start.tets).minS;
  const double loss = 4 * s - 1;
  ASSERT_GT(loss, 0.05);
  for (double delta : { 0.01, -0.01 })
  {
    Mesh m = start;
    std::vector<char> removed(m.points.size(), 0);
    const int k = collapseNodesSweep(
      m.points, m.tets, m.origin, m.fixed, removed, nullptr, 1.0, loss / 3 + delta, 0);
    EXPECT_EQ(k, delta > 0 ? 1 : 0) << "reference " << loss / 3 + delta;
    EXPECT_EQ(m.tets.size(), delta > 0 ? 1u : 4u);
  }
}

TEST(NodeCollapse, FixedAndBoundaryNodesStay)
{
  // The same node fixed: never removed.
  {
    Mesh m = splitRegularTet({ 0, 0, 0 }, false);
    m.fixed[4] = true;
    const Tets tets = m.tets;
    std::vector<char> removed(m.points.size(), 0);
    EXPECT_EQ(collapseNodesSweep(m.points, m.tets, m.origin, m.fixed, removed), 0);
    EXPECT_EQ(m.tets, tets);
  }
  // A free node at the centre of a boundary face (three tets): merging it into a corner would
  // give the regular tet, but its boundary faces would lose it.
  {
    Mesh m;
    m.points = { { 1, 1, 1 }, { 1, -1, -1 }, { -1, 1, -1 }, { -1, -1, 1 } };
    m.points.push_back((m.points[0] + m.points[1] + m.points[2]) / 3);
    m.fixed = { true, true, true, true, false };
    for (Tet t : { Tet{ 4, 1, 2, 3 }, Tet{ 0, 4, 2, 3 }, Tet{ 0, 1, 4, 3 } })
    {
      if (orient3d(m.points[static_cast<std::size_t>(t[0])],
                   m.points[static_cast<std::size_t>(t[1])],
                   m.points[static_cast<std::size_t>(t[2])],
                   m.points[static_cast<std::size_t>(t[3])]) < 0)
        std::swap(t[0], t[1]);
      m.tets.push_back(t);
      m.origin.push_back(static_cast<int>(m.origin.size()));
    }
    ASSERT_TRUE(allPositive(m.points, m.tets));
    const Tets tets = m.tets;
    std::vector<char> removed(m.points.size(), 0);
    EXPECT_EQ(collapseNodesSweep(m.points, m.tets, m.origin, m.fixed, removed), 0);
    EXPECT_EQ(m.tets, tets);
    EXPECT_EQ(removed, std::vector<char>(5, 0));
  }
}

namespace
{
// Splits tet t of m at its centroid into four (a new free node appended).
void splitAtCentroid(Mesh& m, std::size_t t)
{
  const Tet old = m.tets[t];
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int v : old)
    c += m.points[static_cast<std::size_t>(v)];
  const int v = static_cast<int>(m.points.size());
  m.points.push_back(c / 4);
  m.fixed.push_back(false);
  for (int k = 0; k < 4; ++k)
  {
    Tet n = old;
    n[static_cast<std::size_t>(k)] = v;
    if (k == 0)
      m.tets[t] = n;
    else
    {
      m.tets.push_back(n);
      m.origin.push_back(static_cast<int>(m.origin.size()));
    }
  }
}
} // namespace

TEST(NodeCollapse, InsertedNodesAreRemovedInAMesh)
{
  // Nodes inserted at the centroids of interior tets of a BCC mesh (their tets S 0.36): collapse
  // sweeps remove a node wherever that raises the worst S of its star, keep the mesh valid and
  // conforming, and the worst S of the mesh rises.
  const Mesh unsplit = jitteredBcc(5, 0.1, 51);
  Mesh before = unsplit;
  int splits = 0;
  for (std::size_t t = 0; t < before.tets.size() && splits < 6; t += 37)
  {
    bool interior = true;
    for (int v : before.tets[t])
      interior = interior && !before.fixed[static_cast<std::size_t>(v)];
    if (interior)
    {
      splitAtCentroid(before, t);
      ++splits;
    }
  }
  ASSERT_EQ(splits, 6);
  ASSERT_TRUE(allPositive(before.points, before.tets));
  const Stats s0 = stats(before.points, before.tets);
  Mesh m = before;
  std::vector<char> removed(m.points.size(), 0);
  int total = 0;
  for (int sweep = 0; sweep < 10; ++sweep)
  {
    const int k = collapseNodesSweep(m.points, m.tets, m.origin, m.fixed, removed, nullptr, 0.8);
    total += k;
    if (k == 0)
      break;
  }
  std::printf("collapses %d (%d nodes inserted), min S %.3f (%.3f unsplit) -> %.3f\n",
              total,
              splits,
              s0.minS,
              stats(unsplit.points, unsplit.tets).minS,
              stats(m.points, m.tets).minS);
  // A node of a split tet goes, not always the inserted one: merging a corner into it can do
  // as well.
  EXPECT_GE(total, splits);
  EXPECT_EQ(static_cast<int>(std::count(removed.begin(), removed.end(), 1)), total);
  for (std::size_t v = 0; v < m.points.size(); ++v)
    EXPECT_FALSE(removed[v] && m.fixed[v]);
  EXPECT_TRUE(allPositive(m.points, m.tets));
  EXPECT_TRUE(facesUsedAtMostTwice(m.tets));
  EXPECT_EQ(boundaryFaces(before.tets), boundaryFaces(m.tets));
  const double v0 = totalVolume(before.points, before.tets);
  EXPECT_NEAR(totalVolume(m.points, m.tets), v0, 1e-12 * v0);
  for (const Tet& t : m.tets)
    for (int v : t)
      EXPECT_FALSE(removed[static_cast<std::size_t>(v)]);
  const Stats s1 = stats(m.points, m.tets);
  EXPECT_GT(s1.minS, s0.minS);
  // Compaction: surviving nodes in order, tets renumbered, same geometry.
  Mesh c = m;
  const std::vector<int> nodeOrigin = compactNodes(c.points, c.tets, removed);
  ASSERT_TRUE(nodeOriginAscending(nodeOrigin, m.points.size(), c.points.size()));
  EXPECT_EQ(c.points.size() + static_cast<std::size_t>(total), m.points.size());
  EXPECT_EQ(inInputNumbering(c.tets, nodeOrigin), m.tets);
  for (std::size_t i = 0; i < c.points.size(); ++i)
    EXPECT_TRUE(c.points[i] == m.points[static_cast<std::size_t>(nodeOrigin[i])]);

  // The whole optimizer on it: every invariant, the inserted nodes gone.
  Mesh o = before;
  TetOptimizationReport r =
    optimizeTetMesh(o.points, o.tets, o.origin, o.fixed, testOptimizationOptions());
  expectInvariants(before, o, r);
  EXPECT_GE(r.collapses, splits);
  EXPECT_GT(r.minSAfter, 0.5);
}

TEST(NodeCollapse, ActiveSweepsMatchFullSweeps)
{
  // With the points unchanged, a sweep that tries only the nodes of the tets the last sweep made
  // finds exactly the collapses a full sweep finds.
  const Mesh before = jitteredBcc(6, 0.35, 53);
  Mesh full = before, partial = before;
  std::vector<char> removedFull(before.points.size(), 0), removedPartial = removedFull;
  std::vector<char> active(before.points.size(), 1);
  int total = 0, sweepsWithCollapses = 0;
  for (int sweep = 0; sweep < 20; ++sweep)
  {
    const int a = collapseNodesSweep(
      full.points, full.tets, full.origin, full.fixed, removedFull, nullptr, 1.0);
    const int b = collapseNodesSweep(
      partial.points, partial.tets, partial.origin, partial.fixed, removedPartial, &active, 1.0);
    EXPECT_EQ(a, b);
    ASSERT_EQ(full.tets, partial.tets) << "sweep " << sweep;
    total += a;
    if (a == 0)
      break;
    ++sweepsWithCollapses;
  }
  std::printf("collapses %d in %d sweeps\n", total, sweepsWithCollapses);
  EXPECT_GT(total, 0);
  EXPECT_GE(sweepsWithCollapses, 2);
  EXPECT_EQ(removedFull, removedPartial);
  EXPECT_TRUE(allPositive(partial.points, partial.tets));
  EXPECT_EQ(boundaryFaces(before.tets), boundaryFaces(partial.tets));
}

// Runs `sweeps` (Mesh&, threads) -> changes made on 1, 2 and 3 threads from `before`: the same
// changes and tets each time, and every one replaced exactly the tets it was planned on (none
// taken twice: the volume, the orientation and the boundary stay).
template<class Sweeps>
void expectSameOnAnyThreadCount(const Mesh& before, const Sweeps& sweeps)
{
  ASSERT_TRUE(allPositive(before.points, before.tets));
  std::vector<Mesh> runs;
  std::vector<int> counts;
  for (int threads : { 1, 2, 3 })
  {
    Mesh m = before;
    counts.push_back(sweeps(m, threads));
    runs.push_back(m);
  }
  EXPECT_GT(counts[0], 100);
  for (std::size_t k = 1; k < runs.size(); ++k)
  {
    EXPECT_EQ(counts[0], counts[k]);
    EXPECT_EQ(runs[0].tets, runs[k].tets);
    EXPECT_EQ(runs[0].origin, runs[k].origin);
  }
  EXPECT_TRUE(allPositive(runs[2].points, runs[2].tets));
  EXPECT_NEAR(totalVolume(runs[2].points, runs[2].tets),
              totalVolume(before.points, before.tets),
              1e-9 * totalVolume(before.points, before.tets));
  EXPECT_EQ(boundaryFaces(before.tets), boundaryFaces(runs[2].tets));
}

TEST(NodeCollapse, SameSweepsForAnyThreadCount)
{
  // Candidates are evaluated on all threads, then taken in order. A mesh with more candidates
  // than one block of evaluations (32768), so that stars taken in one block make later blocks'
  // candidates retry.
  expectSameOnAnyThreadCount(
    jitteredBcc(18, 0.25, 61),
    [](Mesh& m, int threads)
    {
      std::vector<char> removed(m.points.size(), 0), active(m.points.size(), 1);
      int total = 0;
      for (int sweep = 0; sweep < 3; ++sweep)
        total += collapseNodesSweep(
          m.points, m.tets, m.origin, m.fixed, removed, &active, 1.0, 1.0, 1.0, threads);
      return total;
    });
}

TEST(EdgeFaceSwaps, SameSweepsForAnyThreadCount)
{
  // Each tet's best swap is planned on all threads as if nothing were taken yet and redone in
  // order where a neighbour was taken, over more than one block of plans (32768 candidates).
  const Mesh before = jitteredBcc(18, 0.25, 67);
  ASSERT_GT(before.tets.size(), 40000u);
  expectSameOnAnyThreadCount(
    before,
    [](Mesh& m, int threads)
    {
      std::vector<char> active(m.points.size(), 1);
      int total = 0;
      for (int sweep = 0; sweep < 3; ++sweep)
      {
        const SwapCounts c =
          swapTetMeshSweep(m.points, m.tets, m.origin, true, true, true, &active, 1.0, threads);
        total += c.twoThree + c.threeTwo + c.edgeRemoval;
      }
      return total;
    });
}
