#pragma once
// Edge swaps that raise the 3D quality of a face triangulation.
#include "FaceTriangulation.h"

namespace afm
{

/// Swaps unconstrained edges whose swap raises the smaller 3D radius ratio of the two triangles
/// and keeps both strictly counter-clockwise in uv. Returns the number of swaps; at most
/// maxPasses sweeps.
int swapEdgesForQuality(FaceTriangulation& mesh, int maxPasses = 8);

} // namespace afm
