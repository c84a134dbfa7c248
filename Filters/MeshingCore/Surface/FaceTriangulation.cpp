#include "FaceTriangulation.h"

#include "TriangleQuality.h"

namespace afm
{

int FaceTriangulation::addInteriorVertex(const Eigen::Vector2d& uv, const SurfaceMetric& metric)
{
  const int vertex = tri.addPoint(uv);
  registerVertex(vertex, metric);
  return vertex;
}

void FaceTriangulation::registerVertex(int vertex, const SurfaceMetric& metric)
{
  const auto count = static_cast<std::size_t>(vertex) + 1;
  while (xyz.size() < count)
  {
    const int v = static_cast<int>(xyz.size());
    xyz.push_back(metric.point(tri.point(v)));
    key.push_back(-1 - v);
    movable.push_back(true);
  }
}

bool FaceTriangulation::collapsed(int t) const
{
  const Triangulation2D::Triangle& tr = tri.triangle(t);
  for (int i = 0; i < 3; ++i)
  {
    const int a = tr.v[static_cast<std::size_t>(Triangulation2D::next(i))];
    const int b = tr.v[static_cast<std::size_t>(Triangulation2D::prev(i))];
    if (tr.constrained[static_cast<std::size_t>(i)] &&
        key[static_cast<std::size_t>(a)] == key[static_cast<std::size_t>(b)])
      return true;
  }
  return false;
}

bool FaceTriangulation::repeatsNode(int a, int b, int c) const
{
  const int ka = key[static_cast<std::size_t>(a)], kb = key[static_cast<std::size_t>(b)];
  const int kc = key[static_cast<std::size_t>(c)];
  return ka == kb || kb == kc || kc == ka;
}

double FaceTriangulation::quality(int a, int b, int c) const
{
  if (repeatsNode(a, b, c))
    return 0.0;
  return normalizedRadiusRatio(xyz[static_cast<std::size_t>(a)],
                               xyz[static_cast<std::size_t>(b)],
                               xyz[static_cast<std::size_t>(c)]);
}

double FaceTriangulation::quality(int t) const
{
  const Triangulation2D::Triangle& tr = tri.triangle(t);
  return quality(tr.v[0], tr.v[1], tr.v[2]);
}

} // namespace afm
