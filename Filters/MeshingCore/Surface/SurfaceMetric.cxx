#include "SurfaceMetric.h"

#include <Eigen/Dense>
#include <algorithm>

namespace afm
{

double SurfaceMetric::size(const Eigen::Vector3d& x) const
{
  double h = sizeField_.size(x);
  if (boundarySizeField_)
    h = std::min(h, boundarySizeField_->size(x));
  return std::max(h, 1e-300);
}

Eigen::Matrix2d SurfaceMetric::metric(const Eigen::Vector2d& uv) const
{
  const SurfaceDerivatives d = surface_.derivatives(uv.x(), uv.y());
  Eigen::Matrix2d g;
  g << d.su.dot(d.su), d.su.dot(d.sv), d.su.dot(d.sv), d.sv.dot(d.sv);
  const double h = size(surface_.point(uv.x(), uv.y()));
  g /= h * h;
  // A tiny isotropic floor keeps the metric invertible on poles and cone apexes.
  const double floor = 1e-10 * std::max(g.trace(), 1e-300);
  g(0, 0) += floor;
  g(1, 1) += floor;
  return g;
}

bool SurfaceMetric::singular(const Eigen::Matrix2d& m) const
{
  return m.determinant() <= 1e-8 * m.trace() * m.trace();
}

Eigen::Vector2d SurfaceMetric::clamp(const Eigen::Vector2d& uv) const
{
  return surface_.clampParameters(uv);
}

} // namespace afm
