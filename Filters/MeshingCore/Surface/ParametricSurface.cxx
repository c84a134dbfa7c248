#include "ParametricSurface.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace afm
{

SurfaceSecondDerivatives ParametricSurface::secondDerivatives(double u, double v) const
{
  // Steps relative to the parameter range; one-sided near the ends of the rectangle.
  const double du = 1e-5 * std::max(uMax() - uMin(), 1e-12);
  const double dv = 1e-5 * std::max(vMax() - vMin(), 1e-12);
  const double u0 = std::max(uMin(), u - du), u1 = std::min(uMax(), u + du);
  const double v0 = std::max(vMin(), v - dv), v1 = std::min(vMax(), v + dv);
  const SurfaceDerivatives a = derivatives(u0, v), b = derivatives(u1, v);
  const SurfaceDerivatives c = derivatives(u, v0), d = derivatives(u, v1);
  SurfaceSecondDerivatives result;
  result.suu = (b.su - a.su) / (u1 - u0);
  result.suv = 0.5 * ((b.sv - a.sv) / (u1 - u0) + (d.su - c.su) / (v1 - v0));
  result.svv = (d.sv - c.sv) / (v1 - v0);
  return result;
}

Eigen::Vector2d ParametricSurface::clampParameters(const Eigen::Vector2d& uv) const
{
  const double u = uPeriod() > 0 ? uv.x() : std::clamp(uv.x(), uMin(), uMax());
  const double v = vPeriod() > 0 ? uv.y() : std::clamp(uv.y(), vMin(), vMax());
  return { u, v };
}

Eigen::Vector3d ParametricSurface::normal(double u, double v) const
{
  const SurfaceDerivatives d = derivatives(u, v);
  return d.su.cross(d.sv);
}

double ParametricSurface::maxAbsCurvature(double u, double v) const
{
  const SurfaceDerivatives d = derivatives(u, v);
  const Eigen::Vector3d n = d.su.cross(d.sv);
  const double nNorm = n.norm();
  const double scale = d.su.squaredNorm() * d.sv.squaredNorm();
  if (!(nNorm > 1e-12 * std::sqrt(scale)) || scale == 0.0)
    return 0.0;
  const Eigen::Vector3d unitNormal = n / nNorm;
  const SurfaceSecondDerivatives s = secondDerivatives(u, v);
  Eigen::Matrix2d first, second;
  first << d.su.dot(d.su), d.su.dot(d.sv), d.su.dot(d.sv), d.sv.dot(d.sv);
  second << s.suu.dot(unitNormal), s.suv.dot(unitNormal), s.suv.dot(unitNormal),
    s.svv.dot(unitNormal);
  // Principal curvatures: eigenvalues of I^-1 II (the shape operator).
  const Eigen::Matrix2d shape = first.inverse() * second;
  const double trace = shape.trace(), det = shape.determinant();
  const double disc = std::sqrt(std::max(0.0, 0.25 * trace * trace - det));
  return std::max(std::abs(0.5 * trace + disc), std::abs(0.5 * trace - disc));
}

} // namespace afm
