// A point strictly inside the kernel of a small closed front component (a point that sees every
// face from its inner side), so that joining every face to it makes positive tetrahedra. Used by
// the octahedral operator and by the Steiner-point recovery.
#pragma once

#include "Front.h"

#include <optional>
#include <vector>

namespace afm
{

/// Faces are oriented with normals out of the component's region. Returns a point whose
/// tetrahedra with all faces are positive (verified exactly), or nothing.
std::optional<Eigen::Vector3d> findKernelPoint(const std::vector<Eigen::Vector3d>& points,
                                               const std::vector<Face>& faces);

} // namespace afm
