// Euclidean distances between points, segments and triangles (floating point; used by the
// distance checks, never for topological decisions).
#pragma once

#include <Eigen/Dense>

namespace afm
{

/// The point of segment ab nearest to p.
Eigen::Vector3d closestPointOnSegment(const Eigen::Vector3d& p,
                                      const Eigen::Vector3d& a,
                                      const Eigen::Vector3d& b);

double pointSegmentDistance(const Eigen::Vector3d& p,
                            const Eigen::Vector3d& a,
                            const Eigen::Vector3d& b);

double pointTriangleDistance(const Eigen::Vector3d& p,
                             const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b,
                             const Eigen::Vector3d& c);

double segmentSegmentDistance(const Eigen::Vector3d& p1,
                              const Eigen::Vector3d& q1,
                              const Eigen::Vector3d& p2,
                              const Eigen::Vector3d& q2);

} // namespace afm
