#include "EdgeDistanceCheck.h"

#include "Distance.h"

namespace afm
{

bool passesEdgeDistanceCheck(const MeshState& state, int u, int v, double minDistance)
{
  if (!(minDistance > 0))
    return true;
  const Eigen::Vector3d& pu = state.points[u];
  const Eigen::Vector3d& pv = state.points[v];
  thread_local std::vector<int> nearby;
  nearby.clear();
  state.front.queryFaces(Box{ pu.cwiseMin(pv), pu.cwiseMax(pv) }.inflated(minDistance), nearby);
  for (int g : nearby)
  {
    const Face& f = state.front.face(g);
    for (int i = 0; i < 3; ++i)
    {
      const int x = f[i], y = f[(i + 1) % 3];
      if (x == u || x == v || y == u || y == v)
        continue;
      if (segmentSegmentDistance(pu, pv, state.points[x], state.points[y]) < minDistance)
        return false;
    }
  }
  return true;
}

} // namespace afm
