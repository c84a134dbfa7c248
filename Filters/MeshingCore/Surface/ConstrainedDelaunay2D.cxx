#include "ConstrainedDelaunay2D.h"

#include "Predicates2D.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <numeric>
#include <random>
#include <sstream>

namespace afm
{
namespace
{
constexpr int kFirstInputVertex = 3;

class SegmentRecovery
{
public:
  explicit SegmentRecovery(Triangulation2D& tri)
    : tri_(tri)
  {
    vertexTriangle_.assign(static_cast<std::size_t>(tri.pointCount()), -1);
    for (int t = 0; t < tri.triangleCount(); ++t)
      if (tri.triangle(t).alive)
        for (int vtx : tri.triangle(t).v)
          vertexTriangle_[static_cast<std::size_t>(vtx)] = t;
  }

  bool recover(int a, int b, std::string& message)
  {
    int t = -1, i = -1;
    if (findEdge(a, b, t, i))
    {
      tri_.link(t, i, tri_.triangle(t).nb[static_cast<std::size_t>(i)], true);
      return true;
    }
    std::deque<std::array<int, 2>> crossing;
    if (!collectCrossings(a, b, crossing, message))
      return false;
    // Sloan's recovery: flip crossing edges whose quad is convex until none crosses.
    const std::size_t maxSteps = 50 * crossing.size() * crossing.size() + 1000;
    for (std::size_t step = 0; step < maxSteps && !crossing.empty(); ++step)
    {
      const std::array<int, 2> e = crossing.front();
      crossing.pop_front();
      if (!findEdge(e[0], e[1], t, i))
        continue; // already flipped away
      if (!tri_.canFlip(t, i))
      {
        crossing.push_back(e);
        continue;
      }
      tri_.flip(t, i);
      const int s = tri_.triangle(t).nb[1];
      for (int vtx : tri_.triangle(t).v)
        vertexTriangle_[static_cast<std::size_t>(vtx)] = t;
      vertexTriangle_[static_cast<std::size_t>(tri_.triangle(s).v[1])] = s;
      // The new diagonal is (a', d) = (v[0], v[2]) of t.
      const int p = tri_.triangle(t).v[0], q = tri_.triangle(t).v[2];
      if (crosses(a, b, p, q))
        crossing.push_back({ { p, q } });
    }
    if (!crossing.empty() || !findEdge(a, b, t, i))
    {
      message = "boundary segment could not be recovered";
      return false;
    }
    tri_.link(t, i, tri_.triangle(t).nb[static_cast<std::size_t>(i)], true);
    return true;
  }

private:
  const Eigen::Vector2d& pt(int v) const { return tri_.point(v); }

  bool crosses(int a, int b, int p, int q) const
  {
    if (p == a || p == b || q == a || q == b)
      return false;
    const double s1 = orient2dDeterminant(pt(a), pt(b), pt(p)),
                 s2 = orient2dDeterminant(pt(a), pt(b), pt(q));
    const double s3 = orient2dDeterminant(pt(p), pt(q), pt(a)),
                 s4 = orient2dDeterminant(pt(p), pt(q), pt(b));
    return ((s1 > 0 && s2 < 0) || (s1 < 0 && s2 > 0)) && ((s3 > 0 && s4 < 0) || (s3 < 0 && s4 > 0));
  }

  // Triangles around vertex a in ring order (the ring is closed: a is inside the hull).
  std::vector<int> ring(int a) const
  {
    std::vector<int> result;
    const int start = vertexTriangle_[static_cast<std::size_t>(a)];
    int t = start;
    for (int guard = 0; guard < 10000 && t >= 0; ++guard)
    {
      result.push_back(t);
      const int i = tri_.vertexIndex(t, a);
      t = tri_.triangle(t).nb[static_cast<std::size_t>(Triangulation2D::next(i))];
      if (t == start)
        break;
    }
    return result;
  }

  // Finds the triangle t holding edge (a, b) in either direction, with i the opposite index.
  bool findEdge(int a, int b, int& t, int& i) const
  {
    for (int r : ring(a))
    {
      const int k = tri_.vertexIndex(r, b);
      if (k >= 0)
      {
        t = r;
        i = 3 - k - tri_.vertexIndex(r, a);
        return true;
      }
    }
    return false;
  }

  bool collectCrossings(int a,
                        int b,
                        std::deque<std::array<int, 2>>& crossing,
                        std::string& message) const
  {
    const Eigen::Vector2d& pa = pt(a);
    const Eigen::Vector2d& pb = pt(b);
    auto onSegment = [&](int w)
    {
      return orient2dDeterminant(pa, pb, pt(w)) == 0 && (pt(w) - pa).dot(pb - pa) > 0 &&
             (pt(w) - pb).dot(pa - pb) > 0;
    };
    int t = -1, right = -1, left = -1;
    for (int r : ring(a))
    {
      const int i = tri_.vertexIndex(r, a);
      const int v1 = tri_.triangle(r).v[static_cast<std::size_t>(Triangulation2D::next(i))];
      const int v2 = tri_.triangle(r).v[static_cast<std::size_t>(Triangulation2D::prev(i))];
      if (onSegment(v1) || onSegment(v2))
      {
        message = "a boundary node lies on another boundary segment";
        return false;
      }
      if (orient2dDeterminant(pa, pt(v1), pb) > 0 && orient2dDeterminant(pa, pt(v2), pb) < 0)
      {
        t = r;
        right = v1;
        left = v2;
        break;
      }
    }
    if (t < 0)
    {
      message = "boundary segment start not found in triangulation";
      return false;
    }
    for (int guard = 0; guard < tri_.triangleCount() + 3; ++guard)
    {
      crossing.push_back({ { right, left } });
      // Step into the triangle beyond edge (right, left).
      const int i = 3 - tri_.vertexIndex(t, right) - tri_.vertexIndex(t, left);
      const int n = tri_.triangle(t).nb[static_cast<std::size_t>(i)];
      if (n < 0)
        break;
      const int j = tri_.mirrorEdge(t, i);
      const int w = tri_.triangle(n).v[static_cast<std::size_t>(j)];
      if (w == b)
        return true;
      const double side = orient2dDeterminant(pa, pb, pt(w));
      if (side == 0)
      {
        message = "a boundary node lies on another boundary segment";
        return false;
      }
      if (side < 0)
        right = w;
      else
        left = w;
      t = n;
    }
    message = "boundary segment walk failed";
    return false;
  }

  Triangulation2D& tri_;
  std::vector<int> vertexTriangle_;
};

// Inside/outside by the number of constrained edges crossed from the bounding triangle.
void removeOutside(Triangulation2D& tri)
{
  std::vector<int> depth(static_cast<std::size_t>(tri.triangleCount()), -1);
  std::deque<int> current, nextLayer;
  for (int t = 0; t < tri.triangleCount(); ++t)
  {
    const Triangulation2D::Triangle& tr = tri.triangle(t);
    if (tr.alive &&
        (tr.v[0] < kFirstInputVertex || tr.v[1] < kFirstInputVertex || tr.v[2] < kFirstInputVertex))
    {
      depth[static_cast<std::size_t>(t)] = 0;
      current.push_back(t);
    }
  }
  for (int level = 0; !current.empty(); ++level)
  {
    while (!current.empty())
    {
      const int t = current.front();
      current.pop_front();
      const Triangulation2D::Triangle& tr = tri.triangle(t);
      for (int i = 0; i < 3; ++i)
      {
        const int n = tr.nb[static_cast<std::size_t>(i)];
        if (n < 0 || depth[static_cast<std::size_t>(n)] >= 0)
          continue;
        if (tr.constrained[static_cast<std::size_t>(i)])
          nextLayer.push_back(n);
        else
        {
          depth[static_cast<std::size_t>(n)] = level;
          current.push_back(n);
        }
      }
    }
    for (int n : nextLayer)
      if (depth[static_cast<std::size_t>(n)] < 0)
      {
        depth[static_cast<std::size_t>(n)] = level + 1;
        current.push_back(n);
      }
    nextLayer.clear();
  }
  for (int t = 0; t < tri.triangleCount(); ++t)
    if (tri.triangle(t).alive && depth[static_cast<std::size_t>(t)] % 2 == 0)
      tri.kill(t);
  for (int t = 0; t < tri.triangleCount(); ++t)
  {
    Triangulation2D::Triangle& tr = tri.triangle(t);
    if (!tr.alive)
      continue;
    for (int& n : tr.nb)
      if (n >= 0 && !tri.triangle(n).alive)
        n = -1;
  }
}
} // namespace

bool buildConstrainedDelaunay(const std::vector<Eigen::Vector2d>& points,
                              const std::vector<std::array<int, 2>>& segments,
                              Triangulation2D& result,
                              std::string& message)
{
  result = Triangulation2D();
  if (points.size() < 3)
  {
    message = "fewer than three boundary points";
    return false;
  }
  Eigen::Vector2d lo = points[0], hi = points[0];
  for (const Eigen::Vector2d& p : points)
  {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector2d center = 0.5 * (lo + hi);
  const double radius = std::max((hi - lo).norm(), 1e-300);
  for (int k = 0; k < 3; ++k)
  {
    const double angle = M_PI / 2 + 2 * M_PI * k / 3;
    result.addPoint(center + 20 * radius * Eigen::Vector2d(std::cos(angle), std::sin(angle)));
  }
  result.addTriangle(0, 1, 2);
  for (const Eigen::Vector2d& p : points)
    result.addPoint(p);

  // Random insertion order keeps Bowyer-Watson cavities small on average.
  std::vector<int> order(points.size());
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 random(12345u);
  std::shuffle(order.begin(), order.end(), random);

  int last = 0;
  for (int k : order)
  {
    const Eigen::Vector2d& p = points[static_cast<std::size_t>(k)];
    int t = result.locate(p, last, 100000);
    if (t < 0)
    {
      for (t = 0; t < result.triangleCount(); ++t)
        if (result.triangle(t).alive && result.locate(p, t, 1) == t)
          break;
      if (t == result.triangleCount())
      {
        message = "internal error: point location failed";
        return false;
      }
    }
    auto inCircle = [&](int n)
    {
      const Triangulation2D::Triangle& tr = result.triangle(n);
      return incircle(result.point(tr.v[0]), result.point(tr.v[1]), result.point(tr.v[2]), p) > 0;
    };
    Triangulation2D::Insertion insertion;
    if (!result.insert(p, t, inCircle, insertion, k + kFirstInputVertex))
    {
      std::ostringstream out;
      out << "boundary node " << k << " at (" << p.x() << ", " << p.y()
          << ") duplicates another boundary node";
      message = out.str();
      return false;
    }
    last = insertion.created.front();
  }

  SegmentRecovery recovery(result);
  for (const std::array<int, 2>& s : segments)
  {
    if (!recovery.recover(s[0] + kFirstInputVertex, s[1] + kFirstInputVertex, message))
    {
      std::ostringstream out;
      out << message << " (segment " << s[0] << "-" << s[1] << ")";
      message = out.str();
      return false;
    }
  }
  removeOutside(result);
  return true;
}

} // namespace afm
