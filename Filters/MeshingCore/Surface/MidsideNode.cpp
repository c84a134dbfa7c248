#include "MidsideNode.h"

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

} // namespace afm
