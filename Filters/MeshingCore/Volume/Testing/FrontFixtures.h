// Fronts for the operator and check tests, built directly in a MeshState.
#pragma once

#include "MeshState.h"
#include "Tetrahedralizer.h"

#include <memory>
#include <optional>

namespace afm::testing
{

/// A mesh state whose front is the given closed, outward-oriented surface.
std::unique_ptr<MeshState> stateWithFront(const SurfaceTriangulation& surface);

/// A mesh state whose front is the boundary of the union of the given positive tetrahedra
/// (faces shared by two of them cancel).
std::unique_ptr<MeshState> stateWithFrontOfTets(const std::vector<Eigen::Vector3d>& points,
                                                const std::vector<Tet>& tets);

/// The front edge (a,b) seen with LF holding a->b, if (a,b) is a front edge.
std::optional<FrontEdge> frontEdge(const MeshState& state, int a, int b);

} // namespace afm::testing
