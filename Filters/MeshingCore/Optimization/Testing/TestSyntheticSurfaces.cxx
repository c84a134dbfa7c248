// The optimizer on advancing-front meshes of the synthetic surfaces, surface nodes fixed (as the
// VTK filter calls it): validity, conformity, fixed nodes and boundary, quality never lower.
#include "MeshChecks.h"
#include "SyntheticSurfaces.h"
#include "TetMeshOptimizer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <numeric>

using namespace afm;
using namespace afm::testing;

namespace
{

struct AfMesh
{
  SurfaceTriangulation surface;
  Points points;
  Tets tets;
  std::vector<int> origin;
  std::vector<bool> fixed;
};

AfMesh mesh(const SurfaceTriangulation& surface)
{
  AfMesh m;
  m.surface = surface;
  TetrahedralizeResult r = tetrahedralize(surface, {});
  EXPECT_EQ(r.status, TetrahedralizeResult::Status::Success) << r.message;
  m.points = r.points;
  m.tets = r.tets;
  m.origin.resize(m.tets.size());
  std::iota(m.origin.begin(), m.origin.end(), 0);
  m.fixed.assign(m.points.size(), false);
  std::fill(m.fixed.begin(), m.fixed.begin() + static_cast<long>(surface.points.size()), true);
  return m;
}

std::set<std::array<int, 3>> sortedTriangles(const SurfaceTriangulation& s)
{
  std::set<std::array<int, 3>> out;
  for (auto t : s.triangles)
  {
    std::sort(t.begin(), t.end());
    out.insert(t);
  }
  return out;
}

void expectValidOptimization(const AfMesh& before,
                             const AfMesh& after,
                             const TetOptimizationReport& r)
{
  EXPECT_TRUE(allPositive(after.points, after.tets));
  EXPECT_TRUE(facesUsedAtMostTwice(after.tets));
  // Collapses remove free nodes: the surviving ones keep their order, so the surface nodes (the
  // first ones, all fixed) keep their indices and positions.
  ASSERT_TRUE(nodeOriginAscending(r.nodeOrigin, before.points.size(), after.points.size()));
  EXPECT_EQ(before.points.size() + static_cast<std::size_t>(r.sliverInsertions) -
              after.points.size(),
            static_cast<std::size_t>(r.collapses));
  int movedFixed = 0;
  for (std::size_t i = 0; i < before.surface.points.size(); ++i)
    if (r.nodeOrigin[i] != static_cast<int>(i) || before.points[i] != after.points[i])
      ++movedFixed;
  EXPECT_EQ(movedFixed, 0);
  // The boundary is exactly the input surface, before and after.
  EXPECT_EQ(boundaryFaces(before.tets), sortedTriangles(before.surface));
  EXPECT_EQ(boundaryFaces(after.tets), sortedTriangles(before.surface));
  for (std::size_t i = 0; i < after.points.size(); ++i)
    EXPECT_FALSE(r.nodeOrigin[i] >= 0 &&
                 r.nodeOrigin[i] < static_cast<int>(before.surface.points.size()) &&
                 r.nodeOrigin[i] != static_cast<int>(i));
  const double v0 = totalVolume(before.points, before.tets);
  EXPECT_NEAR(totalVolume(after.points, after.tets), v0, 1e-12 * v0);
  EXPECT_NEAR(v0, enclosedVolume(before.surface), 1e-9 * v0);
  ASSERT_EQ(after.origin.size(), after.tets.size());
  const Stats s0 = stats(before.points, before.tets), s1 = stats(after.points, after.tets);
  EXPECT_GE(s1.minS, s0.minS);
  EXPECT_GT(s1.meanS, s0.meanS);
  EXPECT_DOUBLE_EQ(r.minSAfter, s1.minS);
  std::printf("  before: minS %.3f mean %.4f >=0.8 %.1f%% min dihedral %.1f\n"
              "  after:  minS %.3f mean %.4f >=0.8 %.1f%% min dihedral %.1f (%d passes, %d "
              "collapses)\n",
              s0.minS,
              s0.meanS,
              100 * s0.fractionAbove08,
              s0.minDihedral,
              s1.minS,
              s1.meanS,
              100 * s1.fractionAbove08,
              s1.minDihedral,
              r.passes,
              r.collapses);
}

Stats optimizeAndCheck(const SurfaceTriangulation& surface)
{
  const AfMesh before = mesh(surface);
  AfMesh m = before;
  TetOptimizationReport r =
    optimizeTetMesh(m.points, m.tets, m.origin, m.fixed, testOptimizationOptions());
  expectValidOptimization(before, m, r);
  return stats(m.points, m.tets);
}

} // namespace

TEST(OptimizeSyntheticSurfaces, Icosphere)
{
  Stats s = optimizeAndCheck(icosphere(3));
  // The targets, met on this surface.
  EXPECT_GE(s.meanS, 0.87);
  EXPECT_GE(s.fractionAbove08, 0.85);
  EXPECT_GE(s.minDihedral, 10.0);
  EXPECT_GE(s.minS, 0.2);
}

TEST(OptimizeSyntheticSurfaces, SubdividedCube)
{
  Stats s = optimizeAndCheck(subdividedCube(8));
  EXPECT_GE(s.meanS, 0.87);
  EXPECT_GE(s.fractionAbove08, 0.85);
  EXPECT_GE(s.minDihedral, 10.0);
}

TEST(OptimizeSyntheticSurfaces, Torus)
{
  Stats s = optimizeAndCheck(torus(2.0, 0.7, 32, 12));
  EXPECT_GE(s.minDihedral, 10.0);
  EXPECT_GE(s.minS, 0.2);
}

TEST(OptimizeSyntheticSurfaces, BoxWithHoles)
{
  Stats s = optimizeAndCheck(boxWithHoles(3));
  EXPECT_GE(s.minDihedral, 10.0);
  EXPECT_GE(s.minS, 0.2);
}

TEST(OptimizeSyntheticSurfaces, ThinPlate)
{
  optimizeAndCheck(thinPlate());
}

TEST(OptimizeSyntheticSurfaces, CubeWithPoorTriangles)
{
  optimizeAndCheck(cubeWithPoorTriangles());
}

TEST(OptimizeSyntheticSurfaces, SameResultForAnyThreadCount)
{
  // Bitwise the same mesh and node mapping for 1, 2 and 3 threads, nodes removed on the way.
  const AfMesh before = mesh(icosphere(3));
  std::vector<AfMesh> runs;
  std::vector<TetOptimizationReport> reports;
  for (int threads : { 1, 2, 3 })
  {
    AfMesh m = before;
    TetOptimizationOptions o = testOptimizationOptions();
    o.threads = threads;
    o.minNodesPerThread = 1; // every colour split between the threads
    reports.push_back(optimizeTetMesh(m.points, m.tets, m.origin, m.fixed, o));
    if (threads == 1)
      expectValidOptimization(before, m, reports.back());
    runs.push_back(m);
  }
  EXPECT_GT(reports[0].collapses, 0);
  for (std::size_t k = 1; k < runs.size(); ++k)
  {
    ASSERT_EQ(runs[0].points.size(), runs[k].points.size());
    EXPECT_TRUE(bitwiseEqual(runs[0].points, runs[k].points));
    EXPECT_EQ(runs[0].tets, runs[k].tets);
    EXPECT_EQ(runs[0].origin, runs[k].origin);
    EXPECT_EQ(reports[0].nodeOrigin, reports[k].nodeOrigin);
  }
}

TEST(OptimizeSyntheticSurfaces, CollapsesKeepTheContract)
{
  // With and without collapses on advancing-front meshes: both valid; nodeOrigin maps every
  // output node to the input node at the same position (unmoved) or a free one; the collapses
  // remove free nodes only.
  for (const SurfaceTriangulation& surface : { torus(2.0, 0.7, 32, 12), boxWithHoles(3) })
  {
    const AfMesh before = mesh(surface);
    AfMesh with = before, without = before;
    TetOptimizationOptions o = testOptimizationOptions();
    const TetOptimizationReport r =
      optimizeTetMesh(with.points, with.tets, with.origin, with.fixed, o);
    o.collapses = false;
    const TetOptimizationReport r0 =
      optimizeTetMesh(without.points, without.tets, without.origin, without.fixed, o);
    expectValidOptimization(before, with, r);
    expectValidOptimization(before, without, r0);
    EXPECT_EQ(r0.collapses, 0);
    EXPECT_EQ(without.points.size(), before.points.size());
    EXPECT_GT(r.collapses, 0);
    for (std::size_t i = 0; i < with.points.size(); ++i)
    {
      if (r.nodeOrigin[i] < 0)
        continue; // inserted at a sliver
      const std::size_t from = static_cast<std::size_t>(r.nodeOrigin[i]);
      EXPECT_TRUE(!before.fixed[from] || with.points[i] == before.points[from]);
    }
    // Tets that kept their origin are that input tet, renumbered.
    const Tets inInput = inInputNumbering(with.tets, r.nodeOrigin);
    for (std::size_t t = 0; t < with.tets.size(); ++t)
      if (with.origin[t] >= 0)
      {
        auto a = inInput[t], b = before.tets[static_cast<std::size_t>(with.origin[t])];
        std::sort(a.begin(), a.end());
        std::sort(b.begin(), b.end());
        EXPECT_EQ(a, b);
      }
  }
}

TEST(OptimizeSyntheticSurfaces, WorstElementPhaseRaisesTheMinimum)
{
  // The worst-elements phase after the passes: with it, min S at least what it is without it on
  // every surface, and higher on some; the mean S and the fraction >= 0.8 hold (to 2e-4 for the
  // mean: its moves may trade a little of it); the contract holds, and 1 or 3 threads give
  // bitwise the same mesh.
  int raised = 0;
  for (const SurfaceTriangulation& surface :
       { torus(2.0, 0.7, 48, 24), boxWithHoles(3), thinPlate(), cubeWithPoorTriangles() })
  {
    const AfMesh before = mesh(surface);
    AfMesh with = before, without = before, threaded = before;
    TetOptimizationOptions o = testOptimizationOptions();
    ASSERT_GT(o.worstElementSweeps, 0);
    const TetOptimizationReport r =
      optimizeTetMesh(with.points, with.tets, with.origin, with.fixed, o);
    o.threads = 3;
    o.minNodesPerThread = 1;
    optimizeTetMesh(threaded.points, threaded.tets, threaded.origin, threaded.fixed, o);
    o.threads = 1;
    o.worstElementSweeps = 0;
    const TetOptimizationReport r0 =
      optimizeTetMesh(without.points, without.tets, without.origin, without.fixed, o);
    expectValidOptimization(before, with, r);
    EXPECT_EQ(r0.worstElementSweeps, 0);
    EXPECT_GT(r.worstElementSweeps, 0);
    const Stats s = stats(with.points, with.tets), s0 = stats(without.points, without.tets);
    std::printf("  worst-elements phase: minS %.4f -> %.4f, mean %.5f -> %.5f, >=0.8 %.2f%% -> "
                "%.2f%% (%d sweeps)\n",
                s0.minS,
                s.minS,
                s0.meanS,
                s.meanS,
                100 * s0.fractionAbove08,
                100 * s.fractionAbove08,
                r.worstElementSweeps);
    EXPECT_GE(s.minS, s0.minS);
    EXPECT_GE(s.meanS, s0.meanS - 2e-4);
    EXPECT_GE(s.fractionAbove08, s0.fractionAbove08);
    raised += s.minS > s0.minS ? 1 : 0;
    ASSERT_EQ(with.points.size(), threaded.points.size());
    EXPECT_TRUE(bitwiseEqual(with.points, threaded.points));
    EXPECT_EQ(with.tets, threaded.tets);
  }
  EXPECT_GE(raised, 2);
}
