#include "MidsideNode.h"

#include <Eigen/Dense>

#include <cmath>

namespace afm
{

MidsideNode surfaceMidsideNode(const ParametricSurface& surface,
                               const Eigen::Vector2d& a,
                               const Eigen::Vector2d& b)
{
  const Eigen::Vector3d pa = surface.point(a.x(), a.y());
  const Eigen::Vector3d pb = surface.point(b.x(), b.y());
  // f(s) = |S(s) - S(a)| - |S(s) - S(b)| goes from -|ab| to +|ab|: its sign change is bracketed
  // and found by false position with the Illinois correction (a few surface evaluations where
  // bisection took some fifty), starting at the uv midpoint, where f is nearly 0 on most edges.
  const double length = (pb - pa).norm();
  // Equal to 1e-12 of the edge, or to the rounding of the points' coordinates.
  const double tolerance = 1e-12 * length + 1e-15 * (pa.norm() + pb.norm());
  double lo = 0.0, hi = 1.0, fLo = -length, fHi = length;
  double s = 0.5;
  MidsideNode node;
  int keptSide = 0; // the side kept by the last two steps: +1 lo, -1 hi
  for (int iteration = 0; iteration < 60; ++iteration)
  {
    node.uv = a + s * (b - a);
    node.point = surface.point(node.uv.x(), node.uv.y());
    const double f = (node.point - pa).norm() - (node.point - pb).norm();
    if (std::abs(f) <= tolerance || hi - lo < 1e-15)
      break;
    if (f < 0)
    {
      lo = s;
      fLo = f;
      if (keptSide < 0)
        fHi *= 0.5; // hi kept twice: halve its value so the next point moves towards it
      keptSide = -1;
    }
    else
    {
      hi = s;
      fHi = f;
      if (keptSide > 0)
        fLo *= 0.5;
      keptSide = 1;
    }
    s = (lo * fHi - hi * fLo) / (fHi - fLo);
    if (!(s > lo && s < hi))
      s = 0.5 * (lo + hi);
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
