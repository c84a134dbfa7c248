// One solid on several threads (ParallelFront): boxes build elements only strictly inside
// themselves, the merged mesh is valid and conforming, and it is the same for 1, 2 and 3 threads.
#include "AdvancingFrontDriver.h"
#include "MeshValidation.h"
#include "SurfaceValidation.h"
#include "SyntheticSurfaces.h"

#include <gtest/gtest.h>

#include <atomic>

using namespace afm;
using namespace afm::testing;

namespace
{
TetrahedralizeResult meshInBoxes(const SurfaceTriangulation& surface, int threads, double perBox)
{
  TetrahedralizeOptions options;
  options.threads = threads;
  options.tetsPerBox = perBox;
  return tetrahedralize(surface, options);
}

void expectSameMesh(const TetrahedralizeResult& a, const TetrahedralizeResult& b)
{
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i)
    ASSERT_EQ(a.points[i], b.points[i]) << "point " << i;
  EXPECT_EQ(a.tets, b.tets);
  EXPECT_EQ(a.tetOperator, b.tetOperator);
}

void expectValidInBoxes(const SurfaceTriangulation& surface, const TetrahedralizeResult& result)
{
  ASSERT_EQ(result.status, TetrahedralizeResult::Status::Success) << result.message;
  const MeshReport report = checkMesh(surface, result);
  EXPECT_TRUE(report.valid()) << report.summary();
  EXPECT_GE(result.statistics.boxes, 2);
  EXPECT_GT(result.statistics.boxElements, 0);
}
} // namespace

TEST(ParallelFront, SameMeshForOneTwoAndThreeThreads)
{
  const SurfaceTriangulation surface = torus(2.0, 0.7, 96, 24); // about 32 000 tets
  const TetrahedralizeResult one = meshInBoxes(surface, 1, 3000);
  expectValidInBoxes(surface, one);
  // Nearly everything is built in the boxes; the ordinary driver only closes what is left.
  EXPECT_GT(static_cast<double>(one.statistics.boxElements), 0.8 * one.tets.size());
  for (int threads : { 2, 3 })
  {
    SCOPED_TRACE(threads);
    const TetrahedralizeResult other = meshInBoxes(surface, threads, 3000);
    expectValidInBoxes(surface, other);
    expectSameMesh(one, other);
  }
  // The same twice (no dependence on timing).
  expectSameMesh(meshInBoxes(surface, 2, 3000), meshInBoxes(surface, 2, 3000));
}

TEST(ParallelFront, QualityCloseToOneFront)
{
  const SurfaceTriangulation surface = torus(2.0, 0.7, 96, 24);
  const MeshReport boxes = checkMesh(surface, meshInBoxes(surface, 2, 3000));
  const MeshReport whole = checkMesh(surface, meshInBoxes(surface, 2, 0));
  std::cout << "in boxes: " << boxes.summary() << "\none front: " << whole.summary() << std::endl;
  EXPECT_GT(boxes.meanQuality, whole.meanQuality - 0.02);
  EXPECT_GT(boxes.fractionAbove08, whole.fractionAbove08 - 0.05);
}

TEST(ParallelFront, CavitiesAndSeparateSolids)
{
  // A hollow sphere: the boxes see the cavity's shell as front too.
  const SurfaceTriangulation hollow = hollowSphere(3);
  expectValidInBoxes(hollow, meshInBoxes(hollow, 2, 1000));
  // Two solids in one surface: every box meshes pieces of both.
  SurfaceTriangulation two = icosphere(3, 1.0);
  const SurfaceTriangulation second = icosphere(3, 0.8, Eigen::Vector3d(2.5, 0.3, 0.1));
  const int offset = static_cast<int>(two.points.size());
  two.points.insert(two.points.end(), second.points.begin(), second.points.end());
  for (const auto& t : second.triangles)
    two.triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
  expectValidInBoxes(two, meshInBoxes(two, 3, 1000));
}

TEST(ParallelFront, SmallSolidsAreNotSplit)
{
  const SurfaceTriangulation surface = icosphere(2, 1.0); // about 1 200 tets
  const TetrahedralizeResult boxes = meshInBoxes(surface, 2, 1000);
  EXPECT_EQ(boxes.statistics.boxes, 0);
  expectSameMesh(boxes, meshInBoxes(surface, 1, 0));
}

TEST(ParallelFront, ConfinedRunBuildsOnlyInsideItsBox)
{
  const SurfaceTriangulation surface = icosphere(3, 1.0);
  const SurfaceValidation validation = validateSurface(surface);
  ASSERT_TRUE(validation.surface);
  MeshState state(surface.points);
  for (const auto& t : validation.surface->triangles)
    state.front.addFace(t);
  const VolumeSizeField sizes(surface.points, validation.surface->triangles, 0, 1.2);
  const Box nodes{ Eigen::Vector3d(0.05, -2, -2), Eigen::Vector3d(2, 2, 2) };
  const Confinement confinement{ nodes, nodes.inflated(-0.1) };
  TetrahedralizeOptions options;
  AdvancingFrontDriver driver(state, sizes, options, 0, &confinement);
  EXPECT_EQ(driver.run(), TetrahedralizeResult::Status::Failed); // the front cannot close
  ASSERT_GT(state.liveTetCount(), 1000);
  for (std::size_t t = 0; t < state.tets.size(); ++t)
  {
    if (!state.tetAlive[t])
      continue;
    for (int n : state.tets[t])
      ASSERT_TRUE(Confinement::strictlyInside(nodes, state.points[n]))
        << "tet " << t << " node " << n;
  }
  // Nothing relaxed, nothing recovered.
  const AdvancingFrontStatistics& statistics = driver.statistics();
  for (int level = 1; level < checkLevelCount; ++level)
    EXPECT_EQ(statistics.elementsAtLevel[level], 0);
  EXPECT_EQ(statistics.recoveries, 0);
}

TEST(ParallelFront, AbortStopsTheBoxes)
{
  const SurfaceTriangulation surface = torus(2.0, 0.7, 96, 24);
  std::atomic<int> polls{ 0 };
  TetrahedralizeOptions options;
  options.threads = 2;
  options.tetsPerBox = 3000;
  options.abortRequested = [&polls]() { return ++polls > 20; };
  const TetrahedralizeResult result = tetrahedralize(surface, options);
  EXPECT_EQ(result.status, TetrahedralizeResult::Status::Aborted);
  EXPECT_EQ(result.message, "aborted on request");
}
