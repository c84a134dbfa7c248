#pragma once
// A face seen through a projection plane (the paper's section 3: faces whose parameter plane
// does not serve are meshed on a plane they project onto one-to-one). The plane coordinates
// (s, t) become the parameters of a new surface: S'(s, t) is the point of the face whose
// orthogonal projection onto the plane is (s, t), found by Newton iterations in the face's uv.
#include "ParametricSurface.h"

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace afm
{

/// A plane: origin and two orthonormal directions; (s, t) = ((x - o).e1, (x - o).e2).
struct ProjectionPlane
{
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX();
  Eigen::Vector3d e2 = Eigen::Vector3d::UnitY();
  Eigen::Vector3d normal() const { return e1.cross(e2); }
  Eigen::Vector2d project(const Eigen::Vector3d& x) const
  {
    return { (x - origin).dot(e1), (x - origin).dot(e2) };
  }
};

/// The plane through `points` normal to `normal` (any nonzero vector), with the in-plane axes
/// along the points' principal directions.
ProjectionPlane planeWithNormal(const std::vector<Eigen::Vector3d>& points,
                                const Eigen::Vector3d& normal);
/// The least-squares plane of the points (normal along the smallest principal direction).
ProjectionPlane bestFitPlane(const std::vector<Eigen::Vector3d>& points);

/// The surface over a projection plane. Not safe for concurrent use (it remembers its last
/// solution); make one per face and thread.
class ProjectedSurface : public ParametricSurface
{
public:
  /// `seeds` are uv points of the face (its boundary nodes, samples inside): Newton starts from
  /// the one whose projection is nearest. `lo` and `hi` bound the plane coordinates.
  ProjectedSurface(const ParametricSurface& surface,
                   const ProjectionPlane& plane,
                   const std::vector<Eigen::Vector2d>& seeds,
                   const Eigen::Vector2d& lo,
                   const Eigen::Vector2d& hi);

  Eigen::Vector3d point(double s, double t) const override;
  SurfaceDerivatives derivatives(double s, double t) const override;
  double uMin() const override { return lo_.x(); }
  double uMax() const override { return hi_.x(); }
  double vMin() const override { return lo_.y(); }
  double vMax() const override { return hi_.y(); }

  /// The face's uv over plane point (s, t).
  Eigen::Vector2d surfaceParameters(const Eigen::Vector2d& st) const;
  const ProjectionPlane& plane() const { return plane_; }
  const ParametricSurface& surface() const { return surface_; }

private:
  Eigen::Vector2d solve(const Eigen::Vector2d& st, Eigen::Vector2d uv) const;

  const ParametricSurface& surface_;
  ProjectionPlane plane_;
  std::vector<Eigen::Vector2d> seedUv_, seedSt_;
  Eigen::Vector2d lo_, hi_;
  mutable bool haveLast_ = false;
  mutable Eigen::Vector2d lastSt_, lastUv_;
};

} // namespace afm
