// Edge-based distance check (Cho 2000, used by the paper for wedging and digging): a new edge must
// keep a minimum distance from the front edges it does not share a node with.
#pragma once

#include "MeshState.h"

#include <utility>
#include <vector>

namespace afm
{

/// The new edge runs from node u to node v (ids into state.points).
bool passesEdgeDistanceCheck(const MeshState& state, int u, int v, double minDistance);

/// The same for several new edges at once (one spatial query for all of them).
bool passesEdgeDistanceCheck(const MeshState& state,
                             const std::vector<std::pair<int, int>>& edges,
                             double minDistance);

} // namespace afm
