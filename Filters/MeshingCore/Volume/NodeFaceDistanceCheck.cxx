#include "NodeFaceDistanceCheck.h"

#include "Distance.h"

namespace afm
{

bool passesNodeFaceDistanceCheck(const MeshState& state,
                                 const Eigen::Vector3d& node,
                                 double minDistance)
{
  if (!(minDistance > 0))
    return true;
  thread_local std::vector<int> nearby;
  nearby.clear();
  state.front.queryFacesAnyOrder(Box{ node, node }.inflated(minDistance), nearby);
  for (int g : nearby)
  {
    const Face& f = state.front.face(g);
    if (pointTriangleDistance(node, state.points[f[0]], state.points[f[1]], state.points[f[2]]) <
        minDistance)
      return false;
  }
  return true;
}

} // namespace afm
