#include "Predicates.h"

#include "ExactArithmetic.h"

#include <cmath>
#include <limits>

namespace afm
{
namespace
{
constexpr double epsilon = std::numeric_limits<double>::epsilon() / 2; // 2^-53, unit roundoff
// Shewchuk's bounds for the "A" stage (plain floating-point evaluation of the determinant).
constexpr double orient2dErrorBound = (3.0 + 16.0 * epsilon) * epsilon;
constexpr double orient3dErrorBound = (7.0 + 56.0 * epsilon) * epsilon;

inline int signOf(double v)
{
  return v > 0.0 ? 1 : (v < 0.0 ? -1 : 0);
}
} // namespace

int orient3dExact(const Eigen::Vector3d& a,
                  const Eigen::Vector3d& b,
                  const Eigen::Vector3d& c,
                  const Eigen::Vector3d& d)
{
  const Expansion ux = Expansion::difference(b.x(), a.x());
  const Expansion uy = Expansion::difference(b.y(), a.y());
  const Expansion uz = Expansion::difference(b.z(), a.z());
  const Expansion vx = Expansion::difference(c.x(), a.x());
  const Expansion vy = Expansion::difference(c.y(), a.y());
  const Expansion vz = Expansion::difference(c.z(), a.z());
  const Expansion wx = Expansion::difference(d.x(), a.x());
  const Expansion wy = Expansion::difference(d.y(), a.y());
  const Expansion wz = Expansion::difference(d.z(), a.z());
  const Expansion det =
    ux * (vy * wz - vz * wy) + uy * (vz * wx - vx * wz) + uz * (vx * wy - vy * wx);
  return det.sign();
}

int orient3d(const Eigen::Vector3d& a,
             const Eigen::Vector3d& b,
             const Eigen::Vector3d& c,
             const Eigen::Vector3d& d)
{
  const double ux = b.x() - a.x(), uy = b.y() - a.y(), uz = b.z() - a.z();
  const double vx = c.x() - a.x(), vy = c.y() - a.y(), vz = c.z() - a.z();
  const double wx = d.x() - a.x(), wy = d.y() - a.y(), wz = d.z() - a.z();
  const double m1 = vy * wz, m2 = vz * wy;
  const double m3 = vz * wx, m4 = vx * wz;
  const double m5 = vx * wy, m6 = vy * wx;
  const double det = ux * (m1 - m2) + uy * (m3 - m4) + uz * (m5 - m6);
  const double permanent = std::abs(ux) * (std::abs(m1) + std::abs(m2)) +
                           std::abs(uy) * (std::abs(m3) + std::abs(m4)) +
                           std::abs(uz) * (std::abs(m5) + std::abs(m6));
  const double bound = orient3dErrorBound * permanent;
  if (det > bound || -det > bound)
    return signOf(det);
  return orient3dExact(a, b, c, d);
}

int orient2dExact(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c)
{
  const Expansion ux = Expansion::difference(b.x(), a.x());
  const Expansion uy = Expansion::difference(b.y(), a.y());
  const Expansion vx = Expansion::difference(c.x(), a.x());
  const Expansion vy = Expansion::difference(c.y(), a.y());
  return (ux * vy - uy * vx).sign();
}

int orient2d(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c)
{
  const double left = (b.x() - a.x()) * (c.y() - a.y());
  const double right = (b.y() - a.y()) * (c.x() - a.x());
  const double det = left - right;
  const double bound = orient2dErrorBound * (std::abs(left) + std::abs(right));
  if (det > bound || -det > bound)
    return signOf(det);
  return orient2dExact(a, b, c);
}

int orient2dProjected(const Eigen::Vector3d& a,
                      const Eigen::Vector3d& b,
                      const Eigen::Vector3d& c,
                      int dropAxis)
{
  // Keep (x,y) for z, (y,z) for x, (z,x) for y: each pair is right-handed with the dropped axis.
  const int i = (dropAxis + 1) % 3, j = (dropAxis + 2) % 3;
  return orient2d(
    Eigen::Vector2d(a[i], a[j]), Eigen::Vector2d(b[i], b[j]), Eigen::Vector2d(c[i], c[j]));
}

} // namespace afm
