// Exact orientation predicates: a floating-point evaluation with a forward error bound, and an
// exact expansion-arithmetic evaluation when the filter cannot decide the sign.
#pragma once

#include <Eigen/Dense>

namespace afm
{

/// Sign of det[b-a, c-a, d-a]: +1 when (a,b,c,d) is a positively oriented tetrahedron
/// ((b-a).((c-a)x(d-a)) > 0), i.e. d lies on the side of plane (a,b,c) its normal
/// (b-a)x(c-a) points to; 0 when the four points are coplanar. Always exact.
int orient3d(const Eigen::Vector3d& a,
             const Eigen::Vector3d& b,
             const Eigen::Vector3d& c,
             const Eigen::Vector3d& d);

/// Sign of (b-a)x(c-a): +1 when a,b,c turn counterclockwise. Always exact.
int orient2d(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c);

/// orient2d of the three points projected by dropping coordinate axis `dropAxis` (0,1,2); the
/// projection keeps a right-handed frame, so the sign equals that of the normal's component.
int orient2dProjected(const Eigen::Vector3d& a,
                      const Eigen::Vector3d& b,
                      const Eigen::Vector3d& c,
                      int dropAxis);

/// The same computations without the filter (always exact arithmetic); for tests.
int orient3dExact(const Eigen::Vector3d& a,
                  const Eigen::Vector3d& b,
                  const Eigen::Vector3d& c,
                  const Eigen::Vector3d& d);
int orient2dExact(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c);

} // namespace afm
