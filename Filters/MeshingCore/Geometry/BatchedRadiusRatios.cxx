#include "BatchedRadiusRatios.h"

#include <cmath>

namespace afm
{
namespace
{
// TetRadiusRatioOfMovingVertex::operator() written out on scalars, in its operations' order
// (Eigen sums three terms as (x + y) + z), so that both give the same bits. w = q - a, then the
// members U, V, E, N, M and NNorm.
inline double radiusRatio(double wx,
                          double wy,
                          double wz,
                          double ux,
                          double uy,
                          double uz,
                          double vx,
                          double vy,
                          double vz,
                          double ex,
                          double ey,
                          double ez,
                          double nx,
                          double ny,
                          double nz,
                          double mx,
                          double my,
                          double mz,
                          double nNorm)
{
  const double volume6 = wx * nx + wy * ny + wz * nz;
  auto norm = [](double x, double y, double z) { return std::sqrt(x * x + y * y + z * z); };
  const double uw = norm(uy * wz - uz * wy, uz * wx - ux * wz, ux * wy - uy * wx);
  const double vw = norm(vy * wz - vz * wy, vz * wx - vx * wz, vx * wy - vy * wx);
  const double ew = norm(ey * wz - ez * wy + nx, ez * wx - ex * wz + ny, ex * wy - ey * wx + nz);
  const double areas2 = nNorm + uw + vw + ew;
  const double w2 = wx * wx + wy * wy + wz * wz;
  const double numerator =
    norm(my * wz - mz * wy + w2 * nx, mz * wx - mx * wz + w2 * ny, mx * wy - my * wx + w2 * nz);
  const double s = 6.0 * volume6 * volume6 / (areas2 * numerator);
  // std::min(1.0, s), and 0 where the tet is flat or inverted (or volume6 is NaN).
  const double clipped = s < 1.0 ? s : 1.0;
  return volume6 > 0 ? clipped : 0.0;
}
} // namespace

void StarRadiusRatios::resize(std::size_t count)
{
  Count = count;
  Terms.resize(NumTerms * count);
}

void StarRadiusRatios::set(std::size_t i, const std::array<Eigen::Vector3d, 4>& tet, int moving)
{
  const TetRadiusRatioOfMovingVertex s(tet, moving);
  const Eigen::Vector3d* vectors[] = { &s.A, &s.U, &s.V, &s.E, &s.N, &s.M };
  for (int v = 0; v < 6; ++v)
    for (int k = 0; k < 3; ++k)
      term(static_cast<Term>(3 * v + k))[i] = (*vectors[v])[k];
  term(NNorm)[i] = s.NNorm;
}

void StarRadiusRatios::evaluate(const Eigen::Vector3d& q, double* out) const
{
  const double* ax = term(Ax);
  const double* ay = term(Ay);
  const double* az = term(Az);
  const double* ux = term(Ux);
  const double* uy = term(Uy);
  const double* uz = term(Uz);
  const double* vx = term(Vx);
  const double* vy = term(Vy);
  const double* vz = term(Vz);
  const double* ex = term(Ex);
  const double* ey = term(Ey);
  const double* ez = term(Ez);
  const double* nx = term(Nx);
  const double* ny = term(Ny);
  const double* nz = term(Nz);
  const double* mx = term(Mx);
  const double* my = term(My);
  const double* mz = term(Mz);
  const double* nNorm = term(NNorm);
  const double qx = q.x(), qy = q.y(), qz = q.z();
  const std::size_t count = Count;
  // out is not one of the terms' arrays.
#pragma GCC ivdep
  for (std::size_t i = 0; i < count; ++i)
    out[i] = radiusRatio(qx - ax[i],
                         qy - ay[i],
                         qz - az[i],
                         ux[i],
                         uy[i],
                         uz[i],
                         vx[i],
                         vy[i],
                         vz[i],
                         ex[i],
                         ey[i],
                         ez[i],
                         nx[i],
                         ny[i],
                         nz[i],
                         mx[i],
                         my[i],
                         mz[i],
                         nNorm[i]);
}

double StarRadiusRatios::operator()(std::size_t i, const Eigen::Vector3d& q) const
{
  auto at = [&](Term t) { return term(t)[i]; };
  return radiusRatio(q.x() - at(Ax),
                     q.y() - at(Ay),
                     q.z() - at(Az),
                     at(Ux),
                     at(Uy),
                     at(Uz),
                     at(Vx),
                     at(Vy),
                     at(Vz),
                     at(Ex),
                     at(Ey),
                     at(Ez),
                     at(Nx),
                     at(Ny),
                     at(Nz),
                     at(Mx),
                     at(My),
                     at(Mz),
                     at(NNorm));
}

void FaceRadiusRatios::evaluate(const Eigen::Vector3d* apexes, std::size_t count, double* out) const
{
  // TetRadiusRatioOnFace::operator() on scalars, in its operations' order.
  const TetRadiusRatioOnFace& f = Face;
  const double p0x = f.P0.x(), p0y = f.P0.y(), p0z = f.P0.z();
  const double p1x = f.P1.x(), p1y = f.P1.y(), p1z = f.P1.z();
  const double ax = f.A.x(), ay = f.A.y(), az = f.A.z();
  const double bx = f.B.x(), by = f.B.y(), bz = f.B.z();
  const double ox = f.Opposite.x(), oy = f.Opposite.y(), oz = f.Opposite.z();
  const double nx = f.AxB.x(), ny = f.AxB.y(), nz = f.AxB.z();
  const double nNorm = f.AxBNorm, a2 = f.A2, b2 = f.B2;
  auto norm = [](double x, double y, double z) { return std::sqrt(x * x + y * y + z * z); };
  // out is not one of the apexes.
#pragma GCC ivdep
  for (std::size_t i = 0; i < count; ++i)
  {
    const double* p3 = apexes[i].data();
    const double cx = p3[0] - p0x, cy = p3[1] - p0y, cz = p3[2] - p0z;
    const double bcx = by * cz - bz * cy, bcy = bz * cx - bx * cz, bcz = bx * cy - by * cx;
    const double volume = (ax * bcx + ay * bcy + az * bcz) / 6.0;
    const double dx = p3[0] - p1x, dy = p3[1] - p1y, dz = p3[2] - p1z;
    const double area =
      0.5 * (norm(oy * dz - oz * dy, oz * dx - ox * dz, ox * dy - oy * dx) + norm(bcx, bcy, bcz) +
             norm(ay * cz - az * cy, az * cx - ax * cz, ax * cy - ay * cx) + nNorm);
    const double inradius = 3.0 * volume / area;
    const double c2 = cx * cx + cy * cy + cz * cz;
    // c x A
    const double cax = cy * az - cz * ay, cay = cz * ax - cx * az, caz = cx * ay - cy * ax;
    const double circumradius = norm(a2 * bcx + b2 * cax + c2 * nx,
                                     a2 * bcy + b2 * cay + c2 * ny,
                                     a2 * bcz + b2 * caz + c2 * nz) /
                                (12.0 * volume);
    const double s = 3.0 * inradius / circumradius;
    const double clipped = s < 1.0 ? s : 1.0;
    out[i] = volume > 0 ? clipped : 0.0;
  }
}

} // namespace afm
