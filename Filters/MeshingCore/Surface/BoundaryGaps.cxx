#include "BoundaryGaps.h"

#include "Distance.h"
#include "StaticBoxTree.h"

#include <limits>

namespace afm
{
namespace
{

// Within 60 degrees of the direction into the face.
constexpr double kEntersCosine = 0.5;

struct Segment
{
  int curve;
  int index; // its first node in the curve
};

bool neighbours(const FaceBoundaryCurve& a, const FaceBoundaryCurve& b)
{
  for (const int u : a.ends)
    for (const int v : b.ends)
      if (u >= 0 && u == v)
        return true;
  return false;
}

} // namespace

std::vector<BoundaryGap> gapsAcrossFace(const std::vector<FaceBoundaryCurve>& curves,
                                        const std::function<double(const Eigen::Vector3d&)>& reach)
{
  std::vector<Segment> segments;
  std::vector<Box> boxes;
  for (int c = 0; c < static_cast<int>(curves.size()); ++c)
    for (int k = 0; k + 1 < static_cast<int>(curves[c].points.size()); ++k)
    {
      const Eigen::Vector3d& a = curves[c].points[k];
      const Eigen::Vector3d& b = curves[c].points[k + 1];
      segments.push_back({ c, k });
      boxes.push_back({ a.cwiseMin(b), a.cwiseMax(b) });
    }
  std::vector<BoundaryGap> gaps;
  if (segments.empty())
    return gaps;
  const StaticBoxTree tree(boxes);
  std::vector<int> found, stack;
  // The gap at p, a point of curve c whose direction into the face is `into`.
  const auto gapAt = [&](int c, const Eigen::Vector3d& p, const Eigen::Vector3d& into)
  {
    const double radius = reach(p);
    double best = std::numeric_limits<double>::infinity();
    if (!(radius > 0) || into.isZero())
      return best;
    found.clear();
    tree.query(Box{ (p.array() - radius).matrix(), (p.array() + radius).matrix() }, found, stack);
    for (const int s : found)
    {
      const FaceBoundaryCurve& other = curves[segments[s].curve];
      if (segments[s].curve == c || neighbours(curves[c], other))
        continue;
      const int k = segments[s].index;
      const Eigen::Vector3d q = closestPointOnSegment(p, other.points[k], other.points[k + 1]);
      const Eigen::Vector3d across = q - p;
      const double d = across.norm();
      if (!(d > 0) || d >= best || d > radius)
        continue;
      if (across.dot(into) < kEntersCosine * d || -across.dot(other.inward[k]) < kEntersCosine * d)
        continue;
      best = d;
    }
    return best;
  };
  for (int c = 0; c < static_cast<int>(curves.size()); ++c)
  {
    const FaceBoundaryCurve& curve = curves[c];
    const int n = static_cast<int>(curve.points.size());
    for (int k = 0; k < n; ++k)
    {
      // At a node, the mean of its segments' directions; at a segment's midpoint, its own.
      Eigen::Vector3d into = Eigen::Vector3d::Zero();
      if (k > 0)
        into += curve.inward[k - 1];
      if (k + 1 < n)
        into += curve.inward[k];
      if (into.norm() > 1e-12)
        into.normalize();
      const double atNode = gapAt(c, curve.points[k], into);
      if (atNode < std::numeric_limits<double>::infinity())
        gaps.push_back({ curve.points[k], atNode });
      if (k + 1 < n)
      {
        const Eigen::Vector3d mid = 0.5 * (curve.points[k] + curve.points[k + 1]);
        const double atMid = gapAt(c, mid, curve.inward[k]);
        if (atMid < std::numeric_limits<double>::infinity())
          gaps.push_back({ mid, atMid });
      }
    }
  }
  return gaps;
}

} // namespace afm
