#pragma once
// Removal of interior nodes whose ring stays poor whatever edge swaps and smoothing do.
#include "FaceTriangulation.h"

namespace afm
{

/// Tries to remove each interior (movable) node of a triangle whose 3D quality is below
/// `cutoff`, worst first: edge flips around the node bring it down to three neighbours, the three
/// triangles merge into one, and edge swaps follow. Kept only when the smallest 3D quality of the
/// triangles touching the node's ring rises and the face's smallest does not drop. A narrow face
/// tapering to a point, meshed as a fan from one interior node, becomes a strip between its
/// boundary nodes. At most `maxTries` nodes are tried. Returns the number removed.
int removeInteriorNodesForQuality(FaceTriangulation& mesh, double cutoff, int maxTries = 100);

} // namespace afm
