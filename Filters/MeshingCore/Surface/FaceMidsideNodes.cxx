#include "FaceMidsideNodes.h"

#include <algorithm>
#include <map>

namespace afm
{
namespace
{
// The uv of node `end` to use on an edge coming from uv `from`: a node on a degenerate edge is
// every point of its uv line, so take the foot of the perpendicular from `from`. On a sphere or
// cone that makes the edge a meridian instead of a skewed curve into the pole.
Eigen::Vector2d towardsDegenerate(const Eigen::Vector2d& from, const FaceMeshNode& end)
{
  const Eigen::Vector2d& d = end.degenerateDirection;
  if (d.isZero())
    return end.uv;
  return end.uv + (from - end.uv).dot(d) * d;
}
} // namespace

FaceMidsideNodes computeMidsideNodes(const ParametricSurface& surface,
                                     const FaceMesh& mesh,
                                     MidsideRule rule)
{
  FaceMidsideNodes result;
  // Node identity: the caller's id for boundary nodes, a distinct negative value for interior ones.
  auto identity = [&](int node)
  {
    const int id = mesh.nodes[static_cast<std::size_t>(node)].boundaryId;
    return id >= 0 ? id : -1 - node;
  };
  std::map<std::pair<int, int>, int> edgeEntry;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
  {
    std::array<int, 3> entries{};
    for (int k = 0; k < 3; ++k)
    {
      const int a = mesh.triangles[t][static_cast<std::size_t>(k)];
      const int b = mesh.triangles[t][static_cast<std::size_t>((k + 1) % 3)];
      const std::pair<int, int> key(std::min(identity(a), identity(b)),
                                    std::max(identity(a), identity(b)));
      const auto [it, added] = edgeEntry.emplace(key, static_cast<int>(result.nodes.size()));
      if (added)
      {
        const Eigen::Vector2d& ua = mesh.nodes[static_cast<std::size_t>(a)].uv;
        const Eigen::Vector2d& ub = mesh.nodes[static_cast<std::size_t>(b)].uv;
        const bool boundary = mesh.onBoundary[t][static_cast<std::size_t>(k)];
        const Eigen::Vector2d uvA = towardsDegenerate(ub, mesh.nodes[static_cast<std::size_t>(a)]);
        const Eigen::Vector2d uvB = towardsDegenerate(ua, mesh.nodes[static_cast<std::size_t>(b)]);
        result.nodes.push_back(rule == MidsideRule::UvSegment
                                 ? surfaceMidsideNode(surface, uvA, uvB)
                                 : projectedMidsideNode(surface, uvA, uvB));
        result.onBoundary.push_back(boundary);
      }
      entries[static_cast<std::size_t>(k)] = it->second;
    }
    result.triangleNodes.push_back(entries);
  }
  return result;
}

} // namespace afm
