#include "Quality.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace afm
{

double tetVolume(const Eigen::Vector3d& p0,
                 const Eigen::Vector3d& p1,
                 const Eigen::Vector3d& p2,
                 const Eigen::Vector3d& p3)
{
  return (p1 - p0).dot((p2 - p0).cross(p3 - p0)) / 6.0;
}

double tetRadiusRatio(const Eigen::Vector3d& p0,
                      const Eigen::Vector3d& p1,
                      const Eigen::Vector3d& p2,
                      const Eigen::Vector3d& p3)
{
  const Eigen::Vector3d a = p1 - p0, b = p2 - p0, c = p3 - p0;
  const double volume = a.dot(b.cross(c)) / 6.0;
  if (!(volume > 0))
    return 0.0;
  const double area = 0.5 * ((p2 - p1).cross(p3 - p1).norm() + b.cross(c).norm() +
                             a.cross(c).norm() + a.cross(b).norm());
  const double inradius = 3.0 * volume / area;
  const Eigen::Vector3d numerator =
    a.squaredNorm() * b.cross(c) + b.squaredNorm() * c.cross(a) + c.squaredNorm() * a.cross(b);
  const double circumradius = numerator.norm() / (12.0 * volume);
  return std::min(1.0, 3.0 * inradius / circumradius);
}

TetRadiusRatioOnFace::TetRadiusRatioOnFace(const Eigen::Vector3d& p0,
                                           const Eigen::Vector3d& p1,
                                           const Eigen::Vector3d& p2)
  : P0(p0)
  , P1(p1)
  , A(p1 - p0)
  , B(p2 - p0)
  , Opposite(p2 - p1)
  , AxB(A.cross(B))
  , AxBNorm(AxB.norm())
  , A2(A.squaredNorm())
  , B2(B.squaredNorm())
{
}

// tetRadiusRatio's operations in its order, the face's terms taken from the members (the test
// TetRadiusRatioOnFaceIsBitwiseTetRadiusRatio holds them together).
double TetRadiusRatioOnFace::operator()(const Eigen::Vector3d& p3) const
{
  const Eigen::Vector3d c = p3 - P0;
  const Eigen::Vector3d bxc = B.cross(c);
  const double volume = A.dot(bxc) / 6.0;
  if (!(volume > 0))
    return 0.0;
  const double area =
    0.5 * (Opposite.cross(p3 - P1).norm() + bxc.norm() + A.cross(c).norm() + AxBNorm);
  const double inradius = 3.0 * volume / area;
  const Eigen::Vector3d numerator = A2 * bxc + B2 * c.cross(A) + c.squaredNorm() * AxB;
  const double circumradius = numerator.norm() / (12.0 * volume);
  return std::min(1.0, 3.0 * inradius / circumradius);
}

TetRadiusRatioOfMovingVertex::TetRadiusRatioOfMovingVertex(
  const std::array<Eigen::Vector3d, 4>& tet,
  int moving)
{
  // The fixed vertices in an order that makes (a, b, c, q) an even permutation of the tet.
  static constexpr int kOrder[4][3] = { { 2, 1, 3 }, { 0, 2, 3 }, { 1, 0, 3 }, { 0, 1, 2 } };
  const int* order = kOrder[moving];
  A = tet[static_cast<std::size_t>(order[0])];
  U = tet[static_cast<std::size_t>(order[1])] - A;
  V = tet[static_cast<std::size_t>(order[2])] - A;
  E = V - U;
  N = U.cross(V);
  M = U.squaredNorm() * V - V.squaredNorm() * U;
  NNorm = N.norm();
}

namespace
{
// Outward unit normal of the face opposite each vertex (zero for a degenerate face).
std::array<Eigen::Vector3d, 4> outwardFaceNormals(const std::array<Eigen::Vector3d, 4>& p)
{
  std::array<Eigen::Vector3d, 4> normal;
  for (int k = 0; k < 4; ++k)
  {
    const Eigen::Vector3d& u = p[(k + 1) % 4];
    const Eigen::Vector3d& v = p[(k + 2) % 4];
    const Eigen::Vector3d& w = p[(k + 3) % 4];
    Eigen::Vector3d n = (v - u).cross(w - u);
    if (n.dot(u - p[k]) < 0)
      n = -n;
    const double len = n.norm();
    normal[k] = len > 0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
  }
  return normal;
}
} // namespace

double degreesFromCosine(double cosine)
{
  return std::acos(cosine) * 180.0 / M_PI;
}

DihedralRange dihedralAngles(const Eigen::Vector3d& p0,
                             const Eigen::Vector3d& p1,
                             const Eigen::Vector3d& p2,
                             const Eigen::Vector3d& p3)
{
  // acos is monotone: the extreme angles are the acos of the extreme cosines, two acos for six.
  const std::array<Eigen::Vector3d, 4> normal = outwardFaceNormals({ p0, p1, p2, p3 });
  double lowest = 2, highest = -2;
  for (int k = 0; k < 4; ++k)
    for (int l = k + 1; l < 4; ++l)
    {
      const double cosine = std::clamp(-normal[k].dot(normal[l]), -1.0, 1.0);
      lowest = std::min(lowest, cosine);
      highest = std::max(highest, cosine);
    }
  return { std::min(180.0, degreesFromCosine(highest)), std::max(0.0, degreesFromCosine(lowest)) };
}

double maxDihedralCosine(const Eigen::Vector3d& p0,
                         const Eigen::Vector3d& p1,
                         const Eigen::Vector3d& p2,
                         const Eigen::Vector3d& p3)
{
  const std::array<Eigen::Vector3d, 4> normal = outwardFaceNormals({ p0, p1, p2, p3 });
  double worst = -1;
  for (int k = 0; k < 4; ++k)
    for (int l = k + 1; l < 4; ++l)
      worst = std::max(worst, std::clamp(-normal[k].dot(normal[l]), -1.0, 1.0));
  return worst;
}

double minDihedralAngle(const Eigen::Vector3d& p0,
                        const Eigen::Vector3d& p1,
                        const Eigen::Vector3d& p2,
                        const Eigen::Vector3d& p3)
{
  return std::min(180.0, degreesFromCosine(maxDihedralCosine(p0, p1, p2, p3)));
}

double dihedralAngleAtEdge(const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c,
                           const Eigen::Vector3d& d)
{
  // The angle between c and d seen around the axis ab: both projected onto its normal plane.
  const Eigen::Vector3d axis = (b - a).normalized();
  const Eigen::Vector3d u = (c - a) - axis.dot(c - a) * axis;
  const Eigen::Vector3d v = (d - a) - axis.dot(d - a) * axis;
  return std::atan2(u.cross(v).norm(), u.dot(v)) * 180.0 / M_PI;
}

double quadraticTetScaledJacobian(const std::array<Eigen::Vector3d, 10>& x)
{
  // Barycentric sample points: the four corners, the six mid-edges, the centroid.
  static const double samples[11][3] = { { 0, 0, 0 },     { 1, 0, 0 },         { 0, 1, 0 },
                                         { 0, 0, 1 },     { 0.5, 0, 0 },       { 0.5, 0.5, 0 },
                                         { 0, 0.5, 0 },   { 0, 0, 0.5 },       { 0.5, 0, 0.5 },
                                         { 0, 0.5, 0.5 }, { 0.25, 0.25, 0.25 } };
  double worst = std::numeric_limits<double>::infinity();
  for (const auto& s : samples)
  {
    const double r = s[0], t = s[1], u = s[2], l = 1 - r - t - u;
    // d N_i / d(r,t,u) for the 10 quadratic shape functions, VTK order.
    const double dN[10][3] = { { 1 - 4 * l, 1 - 4 * l, 1 - 4 * l },
                               { 4 * r - 1, 0, 0 },
                               { 0, 4 * t - 1, 0 },
                               { 0, 0, 4 * u - 1 },
                               { 4 * (l - r), -4 * r, -4 * r },
                               { 4 * t, 4 * r, 0 },
                               { -4 * t, 4 * (l - t), -4 * t },
                               { -4 * u, -4 * u, 4 * (l - u) },
                               { 4 * u, 0, 4 * r },
                               { 0, 4 * u, 4 * t } };
    Eigen::Matrix3d jacobian = Eigen::Matrix3d::Zero();
    for (int i = 0; i < 10; ++i)
      for (int k = 0; k < 3; ++k)
        jacobian.col(k) += x[i] * dN[i][k];
    const double scale = jacobian.col(0).norm() * jacobian.col(1).norm() * jacobian.col(2).norm();
    const double value = scale > 0 ? jacobian.determinant() / scale : 0.0;
    worst = std::min(worst, value);
  }
  return worst * std::sqrt(2.0);
}

} // namespace afm
