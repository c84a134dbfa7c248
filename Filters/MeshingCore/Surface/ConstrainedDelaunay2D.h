#pragma once
// Constrained Delaunay triangulation of a polygonal domain with holes, in the uv plane.
#include "Triangulation2D.h"

#include <string>

namespace afm
{

/// Triangulates the region enclosed by `segments` (closed loops over `points`; a point is inside
/// when it is enclosed an odd number of times). Input point k becomes vertex k + 3 of `result`
/// (vertices 0..2 are the discarded bounding triangle). Only inside triangles stay alive; every
/// segment is an edge flagged as constrained. Returns false with a message when a point is
/// duplicated, lies on a segment, or a segment cannot be recovered.
bool buildConstrainedDelaunay(const std::vector<Eigen::Vector2d>& points,
                              const std::vector<std::array<int, 2>>& segments,
                              Triangulation2D& result,
                              std::string& message);

} // namespace afm
