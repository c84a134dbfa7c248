#pragma once
// The Riemannian metric the uv mesher works in: first fundamental form scaled by 1 / h^2,
// so that a unit metric length is one target element length on the surface.
#include "ParametricSurface.h"
#include "SizeFunction.h"

#include <Eigen/Core>

namespace afm
{

class SurfaceMetric
{
public:
  /// The target size is the smaller of sizeField and, when given, boundarySizeField (the size
  /// the face's own boundary spacing implies, so that the mesh grades away from a fine edge).
  SurfaceMetric(const ParametricSurface& surface,
                const SizeFunction& sizeField,
                const SizeFunction* boundarySizeField = nullptr)
    : surface_(surface)
    , sizeField_(sizeField)
    , boundarySizeField_(boundarySizeField)
  {
  }

  const ParametricSurface& surface() const { return surface_; }
  Eigen::Vector3d point(const Eigen::Vector2d& uv) const { return surface_.point(uv.x(), uv.y()); }
  double size(const Eigen::Vector3d& x) const;
  /// G(uv) / h(S(uv))^2, made positive definite where the parametrization is singular (poles).
  Eigen::Matrix2d metric(const Eigen::Vector2d& uv) const;
  /// True when the metric at uv is (nearly) singular, e.g. on a pole.
  bool singular(const Eigen::Matrix2d& m) const;
  /// uv clamped into the surface's parameter rectangle in its non-periodic directions.
  Eigen::Vector2d clamp(const Eigen::Vector2d& uv) const;

private:
  const ParametricSurface& surface_;
  const SizeFunction& sizeField_;
  const SizeFunction* boundarySizeField_;
};

} // namespace afm
