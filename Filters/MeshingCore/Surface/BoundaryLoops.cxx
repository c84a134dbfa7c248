#include "BoundaryLoops.h"

#include "Predicates2D.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace afm
{
namespace
{
struct Segment
{
  std::size_t loop, index; // segment from node index to node index + 1 of the loop
  Eigen::Vector2d a, b;
  double minX, maxX, minY, maxY;
};

bool onClosedSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
  return orient2dDeterminant(a, b, p) == 0 && std::min(a.x(), b.x()) <= p.x() &&
         p.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= p.y() &&
         p.y() <= std::max(a.y(), b.y());
}

bool segmentsTouch(const Segment& s, const Segment& t)
{
  const double o1 = orient2dDeterminant(s.a, s.b, t.a), o2 = orient2dDeterminant(s.a, s.b, t.b);
  const double o3 = orient2dDeterminant(t.a, t.b, s.a), o4 = orient2dDeterminant(t.a, t.b, s.b);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0)))
    return true;
  return onClosedSegment(t.a, s.a, s.b) || onClosedSegment(t.b, s.a, s.b) ||
         onClosedSegment(s.a, t.a, t.b) || onClosedSegment(s.b, t.a, t.b);
}

// Winding number of the loop around p (p not on the loop).
int winding(const BoundaryLoop& loop, const Eigen::Vector2d& p)
{
  int w = 0;
  for (std::size_t i = 0; i < loop.size(); ++i)
  {
    const Eigen::Vector2d& a = loop[i].uv;
    const Eigen::Vector2d& b = loop[(i + 1) % loop.size()].uv;
    if (a.y() <= p.y())
    {
      if (b.y() > p.y() && orient2dDeterminant(a, b, p) > 0)
        ++w;
    }
    else if (b.y() <= p.y() && orient2dDeterminant(a, b, p) < 0)
      --w;
  }
  return w;
}
} // namespace

double loopArea(const BoundaryLoop& loop)
{
  double area = 0;
  for (std::size_t i = 0; i < loop.size(); ++i)
  {
    const Eigen::Vector2d& a = loop[i].uv;
    const Eigen::Vector2d& b = loop[(i + 1) % loop.size()].uv;
    area += a.x() * b.y() - a.y() * b.x();
  }
  return area;
}

bool normalizeLoops(std::vector<BoundaryLoop>& loops, std::string& message)
{
  if (loops.empty())
  {
    message = "no boundary loop";
    return false;
  }
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    BoundaryLoop& loop = loops[l];
    if (loop.size() > 1 && loop.front().uv == loop.back().uv && loop.front().id == loop.back().id)
      loop.pop_back();
    for (const BoundaryNode& node : loop)
      if (!std::isfinite(node.uv.x()) || !std::isfinite(node.uv.y()))
      {
        message = "boundary loop " + std::to_string(l) + " has a non-finite uv coordinate";
        return false;
      }
    if (loop.size() < 3)
    {
      message = "boundary loop " + std::to_string(l) + " has fewer than three nodes";
      return false;
    }
  }
  std::size_t outer = 0;
  for (std::size_t l = 1; l < loops.size(); ++l)
    if (std::abs(loopArea(loops[l])) > std::abs(loopArea(loops[outer])))
      outer = l;
  std::swap(loops[0], loops[outer]);
  for (std::size_t l = 0; l < loops.size(); ++l)
  {
    const double area = loopArea(loops[l]);
    if (area == 0)
    {
      message = "boundary loop encloses no uv area";
      return false;
    }
    if ((l == 0) != (area > 0))
      std::reverse(loops[l].begin(), loops[l].end());
  }
  return true;
}

bool validateLoops(const std::vector<BoundaryLoop>& loops, std::string& message)
{
  std::vector<Segment> segments;
  for (std::size_t l = 0; l < loops.size(); ++l)
    for (std::size_t i = 0; i < loops[l].size(); ++i)
    {
      Segment s;
      s.loop = l;
      s.index = i;
      s.a = loops[l][i].uv;
      s.b = loops[l][(i + 1) % loops[l].size()].uv;
      if (s.a == s.b)
      {
        message = "boundary loop " + std::to_string(l) + " has a zero-length uv segment at node " +
                  std::to_string(i);
        return false;
      }
      s.minX = std::min(s.a.x(), s.b.x());
      s.maxX = std::max(s.a.x(), s.b.x());
      s.minY = std::min(s.a.y(), s.b.y());
      s.maxY = std::max(s.a.y(), s.b.y());
      segments.push_back(s);
    }
  std::sort(segments.begin(),
            segments.end(),
            [](const Segment& s, const Segment& t) { return s.minX < t.minX; });
  for (std::size_t i = 0; i < segments.size(); ++i)
  {
    const Segment& s = segments[i];
    for (std::size_t j = i + 1; j < segments.size() && segments[j].minX <= s.maxX; ++j)
    {
      const Segment& t = segments[j];
      if (t.minY > s.maxY || t.maxY < s.minY)
        continue;
      const std::size_t n = loops[s.loop].size();
      const bool consecutive =
        s.loop == t.loop && ((s.index + 1) % n == t.index || (t.index + 1) % n == s.index);
      bool bad;
      if (consecutive)
      {
        // Consecutive segments share one node; they cross only by folding back on a line.
        const Segment& first = (s.index + 1) % n == t.index ? s : t;
        const Segment& second = &first == &s ? t : s;
        bad = orient2dDeterminant(first.a, first.b, second.b) == 0 &&
              (first.b - first.a).dot(second.b - second.a) < 0;
      }
      else
        bad = segmentsTouch(s, t);
      if (bad)
      {
        std::ostringstream out;
        out << "boundary loops cross or touch: loop " << s.loop << " segment " << s.index
            << " and loop " << t.loop << " segment " << t.index << " near (" << s.a.x() << ", "
            << s.a.y() << ")";
        message = out.str();
        return false;
      }
    }
  }
  for (std::size_t l = 1; l < loops.size(); ++l)
  {
    // Segments do not touch, so any node of a hole decides on which side of a loop it lies.
    const Eigen::Vector2d& p = loops[l].front().uv;
    if (winding(loops[0], p) == 0)
    {
      message = "hole loop " + std::to_string(l) + " lies outside the outer loop";
      return false;
    }
    for (std::size_t k = 1; k < loops.size(); ++k)
      if (k != l && winding(loops[k], p) != 0)
      {
        message = "hole loop " + std::to_string(l) + " lies inside hole loop " + std::to_string(k);
        return false;
      }
  }
  return true;
}

} // namespace afm
