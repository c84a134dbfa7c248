// The recovery steps on fronts the regular operators do not close.
#include "AdvancingFrontDriver.h"
#include "FrontFixtures.h"
#include "Predicates.h"
#include "Quality.h"
#include "Recovery.h"
#include "SyntheticSurfaces.h"

#include <gtest/gtest.h>

using namespace afm;
using namespace afm::testing;

namespace
{
// Sum of live tet volumes, and whether every live tet is exactly positive.
std::pair<double, bool> liveVolume(const MeshState& state)
{
  double volume = 0;
  bool positive = true;
  const auto& P = state.points;
  for (size_t t = 0; t < state.tets.size(); ++t)
  {
    if (!state.tetAlive[t])
      continue;
    const Tet& tet = state.tets[t];
    volume += tetVolume(P[tet[0]], P[tet[1]], P[tet[2]], P[tet[3]]);
    positive = positive && orient3d(P[tet[0]], P[tet[1]], P[tet[2]], P[tet[3]]) > 0;
  }
  return { volume, positive };
}
} // namespace

TEST(Recovery, SteinerPointClosesASmallComponent)
{
  const SurfaceTriangulation prism = twistedPrism(10, 1.0, Eigen::Vector3d::Zero(), 4);
  auto state = stateWithFront(prism);
  const VolumeSizeField sizes(prism.points, prism.triangles, 0, 1.2);
  Recovery recovery(*state, sizes);
  ASSERT_TRUE(recovery.closeSmallComponents());
  EXPECT_EQ(state->front.faceCount(), 0);
  EXPECT_EQ(state->liveTetCount(), 12);
  EXPECT_EQ(state->points.size(), prism.points.size() + 1);
  const auto [volume, positive] = liveVolume(*state);
  EXPECT_TRUE(positive);
  EXPECT_NEAR(volume, enclosedVolume(prism), 1e-12);
}

TEST(Recovery, RebuildsAHoleCutIntoAFinishedMesh)
{
  const SurfaceTriangulation cube = subdividedCube(3);
  auto state = stateWithFront(cube);
  const VolumeSizeField sizes(cube.points, cube.triangles, 0, 1.2);
  TetrahedralizeOptions options;
  AdvancingFrontDriver driver(*state, sizes, options, 1.0);
  ASSERT_EQ(driver.run(), TetrahedralizeResult::Status::Success);
  // Cut the tets around the node nearest the centre out again: an interior cavity.
  int centre = 0;
  for (int i = 0; i < static_cast<int>(state->points.size()); ++i)
    if ((state->points[i] - Eigen::Vector3d::Constant(0.5)).norm() <
        (state->points[centre] - Eigen::Vector3d::Constant(0.5)).norm())
      centre = i;
  for (int t = 0; t < static_cast<int>(state->tets.size()); ++t)
    if (state->tetAlive[t] &&
        std::find(state->tets[t].begin(), state->tets[t].end(), centre) != state->tets[t].end())
      state->removeTet(t);
  ASSERT_GT(state->front.faceCount(), 0);
  // Ring removal + Steiner point, repeated a bounded number of times.
  Recovery recovery(*state, sizes);
  for (int attempt = 0; attempt < 5 && state->front.faceCount() > 0; ++attempt)
    ASSERT_TRUE(recovery.rebuildAroundSmallestComponent());
  EXPECT_EQ(state->front.faceCount(), 0);
  const auto [volume, positive] = liveVolume(*state);
  EXPECT_TRUE(positive);
  EXPECT_NEAR(volume, 1.0, 1e-12);
}

TEST(Recovery, RemovingElementsReopensTheFront)
{
  const SurfaceTriangulation cube = subdividedCube(3);
  auto state = stateWithFront(cube);
  const VolumeSizeField sizes(cube.points, cube.triangles, 0, 1.2);
  TetrahedralizeOptions options;
  AdvancingFrontDriver driver(*state, sizes, options, 1.0);
  ASSERT_EQ(driver.run(), TetrahedralizeResult::Status::Success);
  // Leave one face of the front so there is a stuck place: remove one tet, then everything
  // near it.
  state->removeTet(0);
  const int before = state->liveTetCount();
  Recovery recovery(*state, sizes);
  ASSERT_TRUE(recovery.removeElementsNearStuckPlace());
  EXPECT_LT(state->liveTetCount(), before);
  // The front that is left is closed again by the driver.
  AdvancingFrontDriver again(*state, sizes, options, 1.0);
  EXPECT_EQ(again.run(), TetrahedralizeResult::Status::Success);
  const auto [volume, positive] = liveVolume(*state);
  EXPECT_TRUE(positive);
  EXPECT_NEAR(volume, 1.0, 1e-12);
}
