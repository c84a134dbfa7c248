#pragma once
// Checks and normalizes the boundary loops of a face before it is meshed.
#include "FaceMesher.h"

#include <string>
#include <vector>

namespace afm
{

/// Twice the signed uv area of a loop (> 0 counter-clockwise).
double loopArea(const BoundaryLoop& loop);

/// Drops a closing repeat of the first node, rejects loops of fewer than three nodes and
/// non-finite coordinates, and orients the loops: the one with the largest |area| becomes the
/// counter-clockwise outer loop (moved to the front), the others clockwise holes.
bool normalizeLoops(std::vector<BoundaryLoop>& loops, std::string& message);

/// Fails when two segments of any loops intersect or touch (other than consecutive segments at
/// their shared node), a segment has zero uv length, or a hole is not inside the outer loop.
bool validateLoops(const std::vector<BoundaryLoop>& loops, std::string& message);

} // namespace afm
