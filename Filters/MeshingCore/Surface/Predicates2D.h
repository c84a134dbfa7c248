#pragma once
// Robust 2D orientation and a filtered incircle test for the parameter-plane mesher.
#include <Eigen/Core>

namespace afm
{

/// Twice the signed area of (a, b, c): > 0 when counter-clockwise. The sign is exact: a
/// floating-point filter decides the easy cases and afm::orient2d (Predicates.h, exact
/// expansion arithmetic) the rest; the magnitude is then that of the floating-point value.
double orient2dDeterminant(const Eigen::Vector2d& a,
                           const Eigen::Vector2d& b,
                           const Eigen::Vector2d& c);

/// > 0 when d lies inside the circle through the counter-clockwise triangle (a, b, c).
/// Floating point only: the mesher uses it to choose between valid triangulations, never to
/// decide validity, so a rounding error can cost quality but not correctness.
double incircle(const Eigen::Vector2d& a,
                const Eigen::Vector2d& b,
                const Eigen::Vector2d& c,
                const Eigen::Vector2d& d);

} // namespace afm
