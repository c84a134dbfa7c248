#include "SyntheticSurfaces.h"

#include <cmath>
#include <map>
#include <tuple>

namespace afm::testing
{

SurfaceTriangulation voxelSolid(int nx,
                                int ny,
                                int nz,
                                const std::function<bool(int, int, int)>& filled,
                                const Eigen::Vector3d& spacing)
{
  SurfaceTriangulation s;
  std::map<std::tuple<int, int, int>, int> ids;
  auto node = [&](int i, int j, int k)
  {
    const auto key = std::make_tuple(i, j, k);
    auto it = ids.find(key);
    if (it != ids.end())
      return it->second;
    s.points.push_back(Eigen::Vector3d(i * spacing.x(), j * spacing.y(), k * spacing.z()));
    return ids[key] = static_cast<int>(s.points.size()) - 1;
  };
  auto inside = [&](int i, int j, int k)
  { return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz && filled(i, j, k); };
  // A boundary square with corners q0..q3 counterclockwise seen from outside.
  auto quad = [&](int q0, int q1, int q2, int q3)
  {
    s.triangles.push_back({ q0, q1, q2 });
    s.triangles.push_back({ q0, q2, q3 });
  };
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k)
      {
        if (!inside(i, j, k))
          continue;
        if (!inside(i - 1, j, k))
          quad(node(i, j, k), node(i, j, k + 1), node(i, j + 1, k + 1), node(i, j + 1, k));
        if (!inside(i + 1, j, k))
          quad(node(i + 1, j, k),
               node(i + 1, j + 1, k),
               node(i + 1, j + 1, k + 1),
               node(i + 1, j, k + 1));
        if (!inside(i, j - 1, k))
          quad(node(i, j, k), node(i + 1, j, k), node(i + 1, j, k + 1), node(i, j, k + 1));
        if (!inside(i, j + 1, k))
          quad(node(i, j + 1, k),
               node(i, j + 1, k + 1),
               node(i + 1, j + 1, k + 1),
               node(i + 1, j + 1, k));
        if (!inside(i, j, k - 1))
          quad(node(i, j, k), node(i, j + 1, k), node(i + 1, j + 1, k), node(i + 1, j, k));
        if (!inside(i, j, k + 1))
          quad(node(i, j, k + 1),
               node(i + 1, j, k + 1),
               node(i + 1, j + 1, k + 1),
               node(i, j + 1, k + 1));
      }
  return s;
}

SurfaceTriangulation subdividedCube(int n, double size)
{
  return voxelSolid(
    n, n, n, [](int, int, int) { return true; }, Eigen::Vector3d::Constant(size / n));
}

SurfaceTriangulation boxWithHoles(int holes)
{
  // 3 cells of wall around each 1x1 hole, along x.
  const int nx = 4 * holes + 3, ny = 7, nz = 3;
  return voxelSolid(nx,
                    ny,
                    nz,
                    [holes](int i, int j, int)
                    {
                      for (int h = 0; h < holes; ++h)
                        if (i == 3 + 4 * h && j == 3)
                          return false;
                      return true;
                    });
}

SurfaceTriangulation thinPlate()
{
  return voxelSolid(
    50, 10, 1, [](int, int, int) { return true; }, Eigen::Vector3d(1, 1, 1));
}

SurfaceTriangulation icosphere(int level, double radius, const Eigen::Vector3d& centre)
{
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Eigen::Vector3d> P = { { -1, t, 0 }, { 1, t, 0 }, { -1, -t, 0 }, { 1, -t, 0 },
                                     { 0, -1, t }, { 0, 1, t }, { 0, -1, -t }, { 0, 1, -t },
                                     { t, 0, -1 }, { t, 0, 1 }, { -t, 0, -1 }, { -t, 0, 1 } };
  std::vector<std::array<int, 3>> T = { { 0, 11, 5 },  { 0, 5, 1 },  { 0, 1, 7 },  { 0, 7, 10 },
                                        { 0, 10, 11 }, { 1, 5, 9 },  { 5, 11, 4 }, { 11, 10, 2 },
                                        { 10, 7, 6 },  { 7, 1, 8 },  { 3, 9, 4 },  { 3, 4, 2 },
                                        { 3, 2, 6 },   { 3, 6, 8 },  { 3, 8, 9 },  { 4, 9, 5 },
                                        { 2, 4, 11 },  { 6, 2, 10 }, { 8, 6, 7 },  { 9, 8, 1 } };
  for (auto& p : P)
    p.normalize();
  for (int l = 0; l < level; ++l)
  {
    std::map<std::pair<int, int>, int> mid;
    auto midpoint = [&](int u, int v)
    {
      const auto key = std::make_pair(std::min(u, v), std::max(u, v));
      auto it = mid.find(key);
      if (it != mid.end())
        return it->second;
      P.push_back((P[u] + P[v]).normalized());
      return mid[key] = static_cast<int>(P.size()) - 1;
    };
    std::vector<std::array<int, 3>> next;
    for (const auto& f : T)
    {
      const int a = midpoint(f[0], f[1]), b = midpoint(f[1], f[2]), c = midpoint(f[2], f[0]);
      next.push_back({ f[0], a, c });
      next.push_back({ f[1], b, a });
      next.push_back({ f[2], c, b });
      next.push_back({ a, b, c });
    }
    T = std::move(next);
  }
  SurfaceTriangulation s;
  for (const auto& p : P)
    s.points.push_back(centre + radius * p);
  s.triangles = T;
  return s;
}

SurfaceTriangulation torus(double R, double r, int nu, int nv)
{
  SurfaceTriangulation s;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j)
    {
      const double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
      s.points.push_back(Eigen::Vector3d(
        (R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)));
    }
  auto id = [&](int i, int j) { return ((i + nu) % nu) * nv + (j + nv) % nv; };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j)
    {
      s.triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      s.triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  return s;
}

SurfaceTriangulation reversed(SurfaceTriangulation surface)
{
  for (auto& t : surface.triangles)
    std::swap(t[1], t[2]);
  return surface;
}

SurfaceTriangulation hollowSphere(int level, bool cavityOrientedOutward)
{
  SurfaceTriangulation outer = icosphere(level, 1.0);
  SurfaceTriangulation inner = icosphere(level, 0.5);
  if (!cavityOrientedOutward)
    inner = reversed(inner);
  const int offset = static_cast<int>(outer.points.size());
  outer.points.insert(outer.points.end(), inner.points.begin(), inner.points.end());
  for (auto t : inner.triangles)
    outer.triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
  return outer;
}

SurfaceTriangulation twistedPrism(double twistDegrees,
                                  double topScale,
                                  const Eigen::Vector3d& topShift,
                                  int sides)
{
  SurfaceTriangulation s;
  for (int i = 0; i < sides; ++i)
  {
    const double angle = 2 * M_PI * i / sides;
    s.points.push_back(Eigen::Vector3d(std::cos(angle), std::sin(angle), 0));
  }
  for (int i = 0; i < sides; ++i)
  {
    const double angle = 2 * M_PI * i / sides + twistDegrees * M_PI / 180;
    s.points.push_back(
      topShift + Eigen::Vector3d(topScale * std::cos(angle), topScale * std::sin(angle), 1.2));
  }
  // Bottom and top polygons as fans, the bottom facing down.
  for (int i = 1; i + 1 < sides; ++i)
  {
    s.triangles.push_back({ 0, i + 1, i });
    s.triangles.push_back({ sides, sides + i, sides + i + 1 });
  }
  for (int i = 0; i < sides; ++i)
  {
    const int a0 = i, a1 = (i + 1) % sides, b0 = sides + i, b1 = sides + (i + 1) % sides;
    // Split the side quad (a0,a1,b1,b0) along the diagonal a0-b1, the reflex one for a
    // positive twist.
    s.triangles.push_back({ a0, a1, b1 });
    s.triangles.push_back({ a0, b1, b0 });
  }
  return s;
}

SurfaceTriangulation cubeWithPoorTriangles()
{
  SurfaceTriangulation s = subdividedCube(4, 1.0);
  // Slide a few face-interior nodes towards a neighbour within their face plane.
  int moved = 0;
  for (auto& p : s.points)
  {
    const bool onTop =
      std::abs(p.z() - 1.0) < 1e-12 && p.x() > 0.1 && p.x() < 0.9 && p.y() > 0.1 && p.y() < 0.9;
    const bool onSide =
      std::abs(p.x()) < 1e-12 && p.y() > 0.1 && p.y() < 0.9 && p.z() > 0.1 && p.z() < 0.9;
    if ((onTop || onSide) && moved < 4)
    {
      if (onTop)
        p.x() += 0.22; // 0.03 short of the next node
      else
        p.z() -= 0.23;
      ++moved;
    }
  }
  return s;
}

double enclosedVolume(const SurfaceTriangulation& surface)
{
  // About one of the surface's own points, so that far-off or tiny models keep their digits.
  const Eigen::Vector3d origin =
    surface.points.empty() ? Eigen::Vector3d::Zero() : surface.points.front();
  double volume = 0;
  for (const auto& t : surface.triangles)
    volume += (surface.points[t[0]] - origin)
                .dot((surface.points[t[1]] - origin).cross(surface.points[t[2]] - origin)) /
              6.0;
  return volume;
}

} // namespace afm::testing
