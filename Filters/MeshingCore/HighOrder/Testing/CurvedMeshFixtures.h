// Synthetic 10-node meshes on the unit sphere for the repair tests, built in code: boundary
// corners and mid-nodes on the sphere (fixed), interior mid-nodes at straight edge midpoints, as
// the tetrahedralizer leaves them.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <vector>

namespace afm::testing
{

struct CurvedMesh
{
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 10>> tets;
  std::vector<bool> fixed;
};

/// A ball: one node at the centre joined to each triangle of an icosahedron subdivided
/// `subdivisions` times on the unit sphere.
CurvedMesh sphereBall(int subdivisions);

/// A spherical cavity (the hole, radius 1, is the boundary that matters) in a ball of radius
/// outerRadius, meshed as two prism layers (each prism cut into three tets): from the hole to a
/// free layer of nodes at radius 1 + layerThickness, and from there to the outer sphere. The hole's
/// curved faces bulge into the thin first layer and invert elements when it is thin enough.
CurvedMesh sphereCavity(int subdivisions, double layerThickness, double outerRadius);

} // namespace afm::testing
