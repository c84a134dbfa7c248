#include "EdgeDistanceCheck.h"

#include "Distance.h"

namespace afm
{

bool passesEdgeDistanceCheck(const MeshState& state, int u, int v, double minDistance)
{
  return passesEdgeDistanceCheck(state, { { u, v } }, minDistance);
}

bool passesEdgeDistanceCheck(const MeshState& state,
                             const std::vector<std::pair<int, int>>& edges,
                             double minDistance)
{
  if (!(minDistance > 0) || edges.empty())
    return true;
  const auto& P = state.points;
  Box box{ P[edges.front().first], P[edges.front().first] };
  for (const auto& [u, v] : edges)
    box = box.merged({ P[u].cwiseMin(P[v]), P[u].cwiseMax(P[v]) });
  thread_local std::vector<int> nearby;
  nearby.clear();
  state.front.queryFacesAnyOrder(box.inflated(minDistance), nearby);
  for (int g : nearby)
  {
    const Face& f = state.front.face(g);
    for (int i = 0; i < 3; ++i)
    {
      const int x = f[i], y = f[(i + 1) % 3];
      if (x > y)
        continue; // each front edge is in a face as x->y with x < y too
      const Eigen::Vector3d lo = P[x].cwiseMin(P[y]), hi = P[x].cwiseMax(P[y]);
      for (const auto& [u, v] : edges)
      {
        if (x == u || x == v || y == u || y == v)
          continue;
        // Boxes apart by more than minDistance along an axis: the segments are too (exactly the
        // same answer as the distance, much cheaper).
        const Eigen::Vector3d gapBelow = P[u].cwiseMin(P[v]) - hi;
        const Eigen::Vector3d gapAbove = lo - P[u].cwiseMax(P[v]);
        if (gapBelow.maxCoeff() > minDistance || gapAbove.maxCoeff() > minDistance)
          continue;
        if (segmentSegmentDistance(P[u], P[v], P[x], P[y]) < minDistance)
          return false;
      }
    }
  }
  return true;
}

} // namespace afm
