#pragma once
// Edge swaps that raise the 3D quality of a face triangulation.
#include "FaceTriangulation.h"

namespace afm
{

/// Swaps unconstrained edges whose swap raises the smaller 3D radius ratio of the two triangles
/// and keeps both strictly counter-clockwise in uv, without repeating a node id or tangling a
/// seam. Works from a list of triangles to revisit. Returns the number of swaps.
int swapEdgesForQuality(FaceTriangulation& mesh);

} // namespace afm
