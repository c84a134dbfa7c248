#include "ProjectedSurface.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace afm
{
namespace
{
Eigen::Vector3d centroid(const std::vector<Eigen::Vector3d>& points)
{
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points)
    c += p;
  return points.empty() ? c : Eigen::Vector3d(c / static_cast<double>(points.size()));
}

Eigen::Matrix3d covariance(const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& c)
{
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points)
    m += (p - c) * (p - c).transpose();
  return m;
}
} // namespace

ProjectionPlane planeWithNormal(const std::vector<Eigen::Vector3d>& points,
                                const Eigen::Vector3d& normal)
{
  ProjectionPlane plane;
  plane.origin = centroid(points);
  const Eigen::Vector3d n = normal.normalized();
  // In-plane axes: the principal directions of the points projected onto the plane.
  const Eigen::Matrix3d p = Eigen::Matrix3d::Identity() - n * n.transpose();
  const Eigen::Matrix3d m = p * covariance(points, plane.origin) * p;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(m);
  Eigen::Vector3d e1 = p * eigen.eigenvectors().col(2);
  if (!(e1.norm() > 1e-12))
    e1 = p * (std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY());
  plane.e1 = e1.normalized();
  plane.e2 = n.cross(plane.e1).normalized();
  return plane;
}

ProjectionPlane bestFitPlane(const std::vector<Eigen::Vector3d>& points)
{
  const Eigen::Vector3d c = centroid(points);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance(points, c));
  return planeWithNormal(points, eigen.eigenvectors().col(0));
}

ProjectedSurface::ProjectedSurface(const ParametricSurface& surface,
                                   const ProjectionPlane& plane,
                                   const std::vector<Eigen::Vector2d>& seeds,
                                   const Eigen::Vector2d& lo,
                                   const Eigen::Vector2d& hi)
  : surface_(surface)
  , plane_(plane)
  , seedUv_(seeds)
  , lo_(lo)
  , hi_(hi)
{
  for (const Eigen::Vector2d& uv : seedUv_)
    seedSt_.push_back(plane_.project(surface_.point(uv.x(), uv.y())));
}

Eigen::Vector2d ProjectedSurface::solve(const Eigen::Vector2d& st, Eigen::Vector2d uv) const
{
  // Levenberg-Marquardt on |P(S(uv)) - st|^2: Newton where the Jacobian is regular, gradient
  // steps near a pole or apex of the parametrization (where it is singular) and at the edges of
  // the parameter rectangle.
  const double scale = std::max((hi_ - lo_).norm(), 1e-300);
  auto residual = [&](const Eigen::Vector2d& w)
  { return Eigen::Vector2d(plane_.project(surface_.point(w.x(), w.y())) - st); };
  Eigen::Vector2d f = residual(uv);
  double damping = 0;
  for (int iteration = 0; iteration < 100 && f.norm() > 1e-13 * scale; ++iteration)
  {
    const SurfaceDerivatives d = surface_.derivatives(uv.x(), uv.y());
    Eigen::Matrix2d j;
    j << plane_.e1.dot(d.su), plane_.e1.dot(d.sv), plane_.e2.dot(d.su), plane_.e2.dot(d.sv);
    const Eigen::Matrix2d jtj = j.transpose() * j;
    const Eigen::Vector2d g = j.transpose() * f;
    const double trace = jtj.trace();
    if (!(trace > 0) || !std::isfinite(trace))
      break;
    bool improved = false;
    for (int attempt = 0; attempt < 30; ++attempt)
    {
      const Eigen::Matrix2d a = jtj + damping * trace * Eigen::Matrix2d::Identity();
      if (std::abs(a.determinant()) > 1e-300)
      {
        const Eigen::Vector2d w = surface_.clampParameters(uv - a.inverse() * g);
        const Eigen::Vector2d r = residual(w);
        if (r.norm() < f.norm())
        {
          uv = w;
          f = r;
          damping = damping > 1e-12 ? damping * 0.1 : 0;
          improved = true;
          break;
        }
      }
      damping = damping > 0 ? damping * 10 : 1e-6;
    }
    if (!improved)
      break;
  }
  return uv;
}

Eigen::Vector2d ProjectedSurface::surfaceParameters(const Eigen::Vector2d& st) const
{
  if (haveLast_ && lastSt_ == st)
    return lastUv_;
  const double tolerance = 1e-10 * std::max((hi_ - lo_).norm(), 1e-300);
  auto error = [&](const Eigen::Vector2d& uv)
  { return (plane_.project(surface_.point(uv.x(), uv.y())) - st).norm(); };
  // Start from the last solution when it is nearer than every seed, then from the nearest
  // seeds: near a pole a start on the far side can end on the pole (a local minimum).
  std::vector<std::pair<double, std::size_t>> nearest;
  for (std::size_t k = 0; k < seedSt_.size(); ++k)
  {
    nearest.emplace_back((seedSt_[k] - st).squaredNorm(), k);
    std::push_heap(nearest.begin(), nearest.end());
    if (nearest.size() > 4)
    {
      std::pop_heap(nearest.begin(), nearest.end());
      nearest.pop_back();
    }
  }
  std::sort(nearest.begin(), nearest.end());
  std::vector<Eigen::Vector2d> starts;
  if (haveLast_ && (nearest.empty() || (lastSt_ - st).squaredNorm() < nearest.front().first))
    starts.push_back(lastUv_);
  for (const auto& [distance, k] : nearest)
    starts.push_back(seedUv_[k]);
  if (starts.empty())
    starts.push_back(Eigen::Vector2d::Zero());
  Eigen::Vector2d best = starts.front();
  double bestError = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& start : starts)
  {
    const Eigen::Vector2d uv = solve(st, start);
    const double e = error(uv);
    if (e < bestError)
    {
      bestError = e;
      best = uv;
    }
    if (bestError <= tolerance)
      break;
  }
  lastUv_ = best;
  lastSt_ = st;
  haveLast_ = true;
  return lastUv_;
}

Eigen::Vector3d ProjectedSurface::point(double s, double t) const
{
  const Eigen::Vector2d uv = surfaceParameters({ s, t });
  return surface_.point(uv.x(), uv.y());
}

SurfaceDerivatives ProjectedSurface::derivatives(double s, double t) const
{
  const Eigen::Vector2d uv = surfaceParameters({ s, t });
  const SurfaceDerivatives d = surface_.derivatives(uv.x(), uv.y());
  // d(s,t)/d(u,v) = J; dS/d(s,t) = [Su Sv] J^-1.
  Eigen::Matrix2d j;
  j << plane_.e1.dot(d.su), plane_.e1.dot(d.sv), plane_.e2.dot(d.su), plane_.e2.dot(d.sv);
  if (!(std::abs(j.determinant()) > 0))
    return { plane_.e1, plane_.e2 };
  const Eigen::Matrix2d inverse = j.inverse();
  return { d.su * inverse(0, 0) + d.sv * inverse(1, 0),
           d.su * inverse(0, 1) + d.sv * inverse(1, 1) };
}

} // namespace afm
