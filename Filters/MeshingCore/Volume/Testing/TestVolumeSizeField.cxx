// The interior size field: graded from the surface at the growth rate, and faster only near
// the features that would otherwise undercut the coarse triangles around them.
#include "SyntheticSurfaces.h"
#include "VolumeSizeField.h"

#include <gtest/gtest.h>

namespace
{

using afm::SurfaceTriangulation;
using afm::VolumeSizeField;

// The unit cube in 4 x 4 squares a side, and a tiny triangle (edges 0.005) in its bottom face
// 0.04 from the coarse node at the face's centre.
SurfaceTriangulation cubeWithTinyFeature()
{
  SurfaceTriangulation s = afm::testing::subdividedCube(4, 1.0);
  const int first = static_cast<int>(s.points.size());
  s.points.emplace_back(0.54, 0.5, 0.0);
  s.points.emplace_back(0.545, 0.5, 0.0);
  s.points.emplace_back(0.5425, 0.5043, 0.0);
  s.triangles.push_back({ first, first + 2, first + 1 });
  return s;
}

TEST(VolumeSizeField, GradesAtTheGrowthRateFromTheSurface)
{
  const SurfaceTriangulation cube = afm::testing::subdividedCube(4, 1.0);
  const VolumeSizeField sizes(cube.points, cube.triangles, 1.0, 1.2);
  EXPECT_DOUBLE_EQ(sizes.slope(), 0.2);
  // The centre is 0.5 from the nearest surface nodes (size about 0.29): 0.29 + 0.2 * 0.5, a
  // little more on the grid's paths.
  EXPECT_GT(sizes.sizeAt({ 0.5, 0.5, 0.5 }), 0.35);
  EXPECT_LT(sizes.sizeAt({ 0.5, 0.5, 0.5 }), 0.45);
}

TEST(VolumeSizeField, OnlyTheFeatureThatUndercutsItsNeighboursGradesFaster)
{
  const SurfaceTriangulation cube = cubeWithTinyFeature();
  const VolumeSizeField sizes(cube.points, cube.triangles, 1.0, 1.2);
  // The coarse node beside the feature keeps at least half its own size (about 0.29).
  EXPECT_GT(sizes.sizeAt({ 0.5, 0.5, 0.0 }), 0.14);
  // The feature keeps its own size.
  EXPECT_LT(sizes.sizeAt({ 0.5425, 0.502, 0.0 }), 0.05);
  // The feature's cone grows faster than the growth rate...
  EXPECT_GT(sizes.slope(), 1.0);
  // ...but the rest of the cube is graded as without it: raising the slope everywhere would
  // put the cap (1.0) at the centre.
  const SurfaceTriangulation plain = afm::testing::subdividedCube(4, 1.0);
  const VolumeSizeField reference(plain.points, plain.triangles, 1.0, 1.2);
  for (const Eigen::Vector3d& x : { Eigen::Vector3d(0.5, 0.5, 0.5),
                                    Eigen::Vector3d(0.3, 0.7, 0.6),
                                    Eigen::Vector3d(0.5, 0.5, 0.3) })
    EXPECT_NEAR(sizes.sizeAt(x), reference.sizeAt(x), 1e-9) << x.transpose();
}

} // namespace
