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
  // det = ux (vy wz - vz wy) + uy (vz wx - vx wz) + uz (vx wy - vy wx) on exact differences,
  // in stack buffers sized for the worst case (2-term differences).
  double u[3][2], v[3][2], w[3][2];
  int nu[3], nv[3], nw[3];
  for (int k = 0; k < 3; ++k)
  {
    nu[k] = expansion::difference(b[k], a[k], u[k]);
    nv[k] = expansion::difference(c[k], a[k], v[k]);
    nw[k] = expansion::difference(d[k], a[k], w[k]);
  }
  double scratch[64];
  double terms[3][64];
  int nTerms[3];
  for (int k = 0; k < 3; ++k)
  {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    double first[8], second[8], minor[16];
    const int n1 = expansion::product(v[i], nv[i], w[j], nw[j], first, scratch);
    int n2 = expansion::product(v[j], nv[j], w[i], nw[i], second, scratch);
    expansion::negate(second, n2);
    const int nMinor = expansion::sum(first, n1, second, n2, minor);
    nTerms[k] = expansion::product(minor, nMinor, u[k], nu[k], terms[k], scratch);
  }
  double partial[128], det[192];
  const int nPartial = expansion::sum(terms[0], nTerms[0], terms[1], nTerms[1], partial);
  const int nDet = expansion::sum(partial, nPartial, terms[2], nTerms[2], det);
  return expansion::sign(det, nDet);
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
