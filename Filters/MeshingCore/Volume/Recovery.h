// What the driver does when no operator passes the checks anywhere on the front, even at the
// most relaxed level: (1) close a small front component from one Steiner point that sees all its
// faces, (2) join a front face to any nearby front node the exact checks allow, (3) remove the
// elements around the stuck place so the front can re-advance there differently.
#pragma once

#include "MeshState.h"
#include "SizeField.h"

namespace afm
{

/// Tries (1) and (2); true when it added elements.
bool recoverByNewElements(MeshState& state, const SizeField& sizes);

/// Step (3): removes the live tetrahedra with a node within `radiusFactor` local sizes of the
/// stuck place (a front face). Returns how many were removed.
int recoverByRemovingElements(MeshState& state,
                              const SizeField& sizes,
                              int stuckFace,
                              double radiusFactor);

} // namespace afm
