#include "Distance.h"

#include <gtest/gtest.h>

using Eigen::Vector3d;

TEST(Distance, PointTriangleRegions)
{
  const Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_NEAR(afm::pointTriangleDistance(Vector3d(0.2, 0.2, 3), a, b, c), 3.0, 1e-14); // face
  EXPECT_NEAR(afm::pointTriangleDistance(Vector3d(-1, -1, 0), a, b, c), std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(afm::pointTriangleDistance(Vector3d(0.5, -2, 0), a, b, c), 2.0, 1e-14); // edge
  EXPECT_NEAR(afm::pointTriangleDistance(Vector3d(1, 1, 0), a, b, c), std::sqrt(0.5), 1e-14);
}

TEST(Distance, SegmentSegment)
{
  EXPECT_NEAR(afm::segmentSegmentDistance(
                Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0.5, -1, 2), Vector3d(0.5, 1, 2)),
              2.0,
              1e-14);
  // Parallel, overlapping.
  EXPECT_NEAR(afm::segmentSegmentDistance(
                Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0.5, 1, 0), Vector3d(2, 1, 0)),
              1.0,
              1e-14);
  // Skew, closest at endpoints.
  EXPECT_NEAR(afm::segmentSegmentDistance(
                Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(2, 1, 0), Vector3d(2, 2, 0)),
              std::sqrt(2.0),
              1e-14);
  EXPECT_NEAR(afm::pointSegmentDistance(Vector3d(0.5, 3, 0), Vector3d(0, 0, 0), Vector3d(1, 0, 0)),
              3.0,
              1e-14);
}
