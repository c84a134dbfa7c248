// The core alone makes the whole volume mesh of several solids: tets, optimization, 10-node
// elements with shared mid-nodes, the curved repair.
#include "SyntheticSurfaces.h"
#include "VolumePipeline.h"

#include "Quality.h"

#include <gtest/gtest.h>

#include <set>

using namespace afm;
using namespace afm::testing;

namespace
{
// Two cubes [0,1]^3 and [1,2]x[0,1]^2 glued along x = 1: input points merged by position.
VolumeMeshingInput gluedCubes()
{
  VolumeMeshingInput input;
  std::map<std::tuple<double, double, double>, std::int64_t> ids;
  for (int k = 0; k < 2; ++k)
  {
    SolidInput solid;
    solid.solidId = 10 + k;
    solid.surface = subdividedCube(3);
    for (auto& p : solid.surface.points)
    {
      p.x() += k;
      const auto key = std::make_tuple(p.x(), p.y(), p.z());
      solid.inputIds.push_back(
        ids.emplace(key, static_cast<std::int64_t>(ids.size())).first->second);
      solid.pointCopies.push_back(0);
    }
    input.solids.push_back(solid);
  }
  return input;
}

double volumeOf(const TetMeshAssembly& mesh)
{
  double v = 0;
  for (const auto& t : mesh.tets)
  {
    v += tetVolume(mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]], mesh.points[t[3]]);
  }
  return v;
}
} // namespace

TEST(VolumePipeline, TwoGluedSolidsGiveOneConformingTenNodeMesh)
{
  const VolumeMeshingInput input = gluedCubes();
  SolidMeshingOptions options;
  options.threads = 2;
  const VolumeMeshingResult result = meshVolume(input, options, true);
  ASSERT_TRUE(result.mesh);
  EXPECT_TRUE(result.failures.empty()) << result.failures;
  const TetMeshAssembly& mesh = *result.mesh;
  ASSERT_FALSE(mesh.tets.empty());
  EXPECT_NEAR(volumeOf(mesh), 2.0, 1e-9);
  EXPECT_EQ(mesh.repair.invalidAfter, 0);
  // The interface nodes are shared: each input point appears once.
  std::set<std::int64_t> inputs;
  int surfacePoints = 0;
  for (const auto id : mesh.inputPointIds)
  {
    if (id >= 0)
    {
      ++surfacePoints;
      inputs.insert(id);
    }
  }
  EXPECT_EQ(surfacePoints, static_cast<int>(inputs.size()));
  // Every edge has one mid-node, shared by all tets around it, between its corners.
  std::map<std::pair<int, int>, int> mid;
  for (const auto& t : mesh.tets)
  {
    for (int e = 0; e < 6; ++e)
    {
      const int a = t[TetEdges[e][0]], b = t[TetEdges[e][1]];
      const auto [it, added] =
        mid.emplace(std::make_pair(std::min(a, b), std::max(a, b)), t[4 + e]);
      EXPECT_EQ(it->second, t[4 + e]);
      if (added)
      {
        EXPECT_NEAR(
          (mesh.points[t[4 + e]] - 0.5 * (mesh.points[a] + mesh.points[b])).norm(), 0, 1e-12);
      }
    }
  }
  for (size_t t = 0; t < mesh.tets.size(); ++t)
  {
    EXPECT_TRUE(mesh.tetSolid[t] == 10 || mesh.tetSolid[t] == 11);
  }
}

TEST(VolumePipeline, TheSameMeshForAnyThreadCount)
{
  const VolumeMeshingInput input = gluedCubes();
  SolidMeshingOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const VolumeMeshingResult a = meshVolume(input, one, false);
  const VolumeMeshingResult b = meshVolume(input, two, false);
  ASSERT_TRUE(a.mesh && b.mesh);
  EXPECT_EQ(a.mesh->tets, b.mesh->tets);
  EXPECT_EQ(a.mesh->points, b.mesh->points);
}

TEST(VolumePipeline, AbortLeavesNoMesh)
{
  const VolumeMeshingInput input = gluedCubes();
  SolidMeshingOptions options;
  options.abortRequested = []() { return true; };
  const VolumeMeshingResult result = meshVolume(input, options, true);
  EXPECT_TRUE(result.aborted);
  EXPECT_FALSE(result.mesh);
}
