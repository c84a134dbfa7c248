#include "MidsideNode.h"

#include <Eigen/Dense>

namespace afm
{

MidsideNode surfaceMidsideNode(const ParametricSurface& surface,
                               const Eigen::Vector2d& a,
                               const Eigen::Vector2d& b)
{
  const Eigen::Vector3d pa = surface.point(a.x(), a.y());
  const Eigen::Vector3d pb = surface.point(b.x(), b.y());
  // f(s) = |S(s) - S(a)| - |S(s) - S(b)| goes from -|ab| to +|ab|; bisect its sign change.
  double lo = 0.0, hi = 1.0;
  MidsideNode node{ 0.5 * (a + b), surface.point(0.5 * (a.x() + b.x()), 0.5 * (a.y() + b.y())) };
  for (int iteration = 0; iteration < 60; ++iteration)
  {
    const double s = 0.5 * (lo + hi);
    node.uv = a + s * (b - a);
    node.point = surface.point(node.uv.x(), node.uv.y());
    const double f = (node.point - pa).norm() - (node.point - pb).norm();
    if (f == 0 || hi - lo < 1e-15)
      break;
    (f < 0 ? lo : hi) = s;
  }
  return node;
}

MidsideNode projectedMidsideNode(const ParametricSurface& surface,
                                 const Eigen::Vector2d& a,
                                 const Eigen::Vector2d& b)
{
  const MidsideNode start = surfaceMidsideNode(surface, a, b);
  const Eigen::Vector3d target = 0.5 * (surface.point(a.x(), a.y()) + surface.point(b.x(), b.y()));
  MidsideNode node = start;
  double distance = (node.point - target).squaredNorm();
  for (int iteration = 0; iteration < 20; ++iteration)
  {
    const SurfaceDerivatives d = surface.derivatives(node.uv.x(), node.uv.y());
    Eigen::Matrix<double, 3, 2> jacobian;
    jacobian.col(0) = d.su;
    jacobian.col(1) = d.sv;
    Eigen::Matrix2d normal = jacobian.transpose() * jacobian;
    normal.diagonal().array() += 1e-12 * normal.trace() + 1e-300; // singular at poles
    const Eigen::Vector2d step = normal.ldlt().solve(jacobian.transpose() * (target - node.point));
    // Halve the step until the distance decreases (the surface is curved).
    bool improved = false;
    for (double scale = 1.0; scale > 1e-4 && !improved; scale *= 0.5)
    {
      const Eigen::Vector2d uv = surface.clampParameters(node.uv + scale * step);
      const Eigen::Vector3d x = surface.point(uv.x(), uv.y());
      const double candidate = (x - target).squaredNorm();
      if (candidate < distance)
      {
        improved = true;
        node = { uv, x };
        distance = candidate;
      }
    }
    if (!improved || step.norm() < 1e-14 * (1 + node.uv.norm()))
      break;
  }
  return node;
}

} // namespace afm
