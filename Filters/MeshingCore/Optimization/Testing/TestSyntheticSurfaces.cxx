// The optimizer on advancing-front meshes of the synthetic surfaces, surface nodes fixed (as the
// VTK filter calls it): validity, conformity, fixed nodes and boundary, quality never lower.
#include "MeshChecks.h"
#include "SyntheticSurfaces.h"
#include "TetMeshOptimizer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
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
  // The boundary is exactly the input surface, before and after.
  EXPECT_EQ(boundaryFaces(before.tets), sortedTriangles(before.surface));
  EXPECT_EQ(boundaryFaces(after.tets), sortedTriangles(before.surface));
  ASSERT_EQ(after.points.size(), before.points.size());
  int movedFixed = 0;
  for (std::size_t i = 0; i < before.points.size(); ++i)
    if (before.fixed[i] && before.points[i] != after.points[i])
      ++movedFixed;
  EXPECT_EQ(movedFixed, 0);
  const double v0 = totalVolume(before.points, before.tets);
  EXPECT_NEAR(totalVolume(after.points, after.tets), v0, 1e-12 * v0);
  EXPECT_NEAR(v0, enclosedVolume(before.surface), 1e-9 * v0);
  ASSERT_EQ(after.origin.size(), after.tets.size());
  const Stats s0 = stats(before.points, before.tets), s1 = stats(after.points, after.tets);
  EXPECT_GE(s1.minS, s0.minS);
  EXPECT_GT(s1.meanS, s0.meanS);
  EXPECT_DOUBLE_EQ(r.minSAfter, s1.minS);
  std::printf("  before: minS %.3f mean %.4f >=0.8 %.1f%% min dihedral %.1f\n"
              "  after:  minS %.3f mean %.4f >=0.8 %.1f%% min dihedral %.1f (%d passes)\n",
              s0.minS,
              s0.meanS,
              100 * s0.fractionAbove08,
              s0.minDihedral,
              s1.minS,
              s1.meanS,
              100 * s1.fractionAbove08,
              s1.minDihedral,
              r.passes);
}

Stats optimizeAndCheck(const SurfaceTriangulation& surface)
{
  const AfMesh before = mesh(surface);
  AfMesh m = before;
  TetOptimizationReport r = optimizeTetMesh(m.points, m.tets, m.origin, m.fixed);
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
  const AfMesh before = mesh(icosphere(3));
  std::vector<AfMesh> runs;
  for (int threads : { 1, 2 })
  {
    AfMesh m = before;
    TetOptimizationOptions o;
    o.threads = threads;
    o.minNodesPerThread = 1; // every colour split between the threads
    optimizeTetMesh(m.points, m.tets, m.origin, m.fixed, o);
    runs.push_back(m);
  }
  EXPECT_EQ(std::memcmp(runs[0].points.data(),
                        runs[1].points.data(),
                        runs[0].points.size() * sizeof(Eigen::Vector3d)),
            0);
  EXPECT_EQ(runs[0].tets, runs[1].tets);
  EXPECT_EQ(runs[0].origin, runs[1].origin);
}
