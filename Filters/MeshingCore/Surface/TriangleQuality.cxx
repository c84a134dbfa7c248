#include "TriangleQuality.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace afm
{

double triangleRadiusRatio(const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c)
{
  const double la = (b - c).norm(), lb = (c - a).norm(), lc = (a - b).norm();
  const double twiceAreaSquared = (b - a).cross(c - a).squaredNorm();
  const double denominator = la * lb * lc * (la + lb + lc);
  // r = 2A / (la + lb + lc) and R = la lb lc / (4A), so 2r/R = 16 A^2 / (la lb lc (la + lb + lc)).
  if (!(denominator > 0))
    return 0.0;
  return std::min(1.0, 4.0 * twiceAreaSquared / denominator);
}

double minimumAngleDegrees(const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c)
{
  const Eigen::Vector3d* p[3] = { &a, &b, &c };
  double smallest = 180.0;
  for (int i = 0; i < 3; ++i)
  {
    const Eigen::Vector3d e1 = *p[(i + 1) % 3] - *p[i];
    const Eigen::Vector3d e2 = *p[(i + 2) % 3] - *p[i];
    // atan2 of |cross| and dot is accurate for small and large angles alike.
    const double angle = std::atan2(e1.cross(e2).norm(), e1.dot(e2));
    if (e1.squaredNorm() == 0 || e2.squaredNorm() == 0)
      return 0.0;
    smallest = std::min(smallest, angle * 180.0 / M_PI);
  }
  return smallest;
}

} // namespace afm
