// Overlap check (exact): a new tetrahedron must lie in the region still to be meshed. Its new
// faces may meet front faces only in shared vertices or edges, and no front node may lie in it.
// Given a non-self-intersecting front, this is sufficient for the tetrahedron not to overlap
// anything meshed before.
#pragma once

#include "MeshState.h"

namespace afm
{

bool passesOverlapCheck(const MeshState& state, const Tet& tet);

} // namespace afm
