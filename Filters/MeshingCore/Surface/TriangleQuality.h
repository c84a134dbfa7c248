#pragma once
// Shape measures of a 3D triangle.
#include <Eigen/Core>

namespace afm
{

/// 2r/R (inradius over circumradius, normalized): 1 for the equilateral triangle, 0 degenerate.
double triangleRadiusRatio(const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c);

/// Smallest interior angle in degrees (0 for a degenerate triangle).
double minimumAngleDegrees(const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c);

} // namespace afm
