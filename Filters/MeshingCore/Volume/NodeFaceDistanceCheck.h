// Minimum-distance check between a new node and the front faces (Chae and Bathe 1989): a node
// placed too close to the front would make flat elements when the front reaches it.
#pragma once

#include "MeshState.h"

namespace afm
{

bool passesNodeFaceDistanceCheck(const MeshState& state,
                                 const Eigen::Vector3d& node,
                                 double minDistance);

} // namespace afm
