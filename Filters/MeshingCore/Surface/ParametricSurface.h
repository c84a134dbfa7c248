#pragma once
// The surface a face lives on, seen through its parametrization S(u, v).
#include <Eigen/Core>

namespace afm
{

/// First derivatives of S at (u, v).
struct SurfaceDerivatives
{
  Eigen::Vector3d su;
  Eigen::Vector3d sv;
};

/// Second derivatives of S at (u, v).
struct SurfaceSecondDerivatives
{
  Eigen::Vector3d suu;
  Eigen::Vector3d suv;
  Eigen::Vector3d svv;
};

/// A parametric surface S(u, v). Implementations provide the point and first derivatives;
/// second derivatives default to central differences of the first ones.
class ParametricSurface
{
public:
  virtual ~ParametricSurface() = default;

  virtual Eigen::Vector3d point(double u, double v) const = 0;
  virtual SurfaceDerivatives derivatives(double u, double v) const = 0;
  virtual SurfaceSecondDerivatives secondDerivatives(double u, double v) const;

  /// Parameter rectangle; finite differences stay inside it.
  virtual double uMin() const = 0;
  virtual double uMax() const = 0;
  virtual double vMin() const = 0;
  virtual double vMax() const = 0;

  /// Periodicity in u or v (period 0 = not periodic). Informative for callers: the face
  /// mesher only sees the loops, where a seam appears as two boundary segments.
  virtual double uPeriod() const { return 0.0; }
  virtual double vPeriod() const { return 0.0; }

  /// uv clamped into the parameter rectangle in the non-periodic directions (a face may run
  /// across the period boundary of a periodic one). Everything the mesher evaluates goes through
  /// here or lies between boundary nodes, so surfaces are never asked for far-away points.
  Eigen::Vector2d clampParameters(const Eigen::Vector2d& uv) const;

  /// Unnormalized normal Su x Sv, the orientation of counter-clockwise uv triangles.
  Eigen::Vector3d normal(double u, double v) const;

  /// Largest absolute principal curvature at (u, v); 0 where the metric is singular.
  double maxAbsCurvature(double u, double v) const;
};

} // namespace afm
