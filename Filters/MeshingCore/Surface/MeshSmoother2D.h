#pragma once
// Smoothing of the interior nodes of a face triangulation, judged by 3D quality.
#include "FaceTriangulation.h"
#include "SurfaceMetric.h"

namespace afm
{

/// Moves each interior node towards the average of the ideal positions its ring suggests (the
/// apex of the metric-equilateral triangle on each opposite edge), or towards the uv centroid of
/// its neighbours, when that keeps every ring triangle strictly counter-clockwise in uv and
/// improves the ring's 3D quality (higher minimum, or equal minimum and higher mean).
/// Returns the number of moves over at most `passes` sweeps.
int smoothInteriorNodes(FaceTriangulation& mesh, const SurfaceMetric& metric, int passes = 3);

} // namespace afm
