#pragma once
// Mid-side nodes of quadratic triangles on the true surface.
#include "ParametricSurface.h"

#include <Eigen/Core>

namespace afm
{

struct MidsideNode
{
  Eigen::Vector2d uv;
  Eigen::Vector3d point;
};

/// The point S(uv) on the uv segment from a to b whose 3D distances to S(a) and S(b) are equal
/// (false position on the segment parameter, to 1e-12 of the edge). For face-interior edges;
/// boundary edges take their mid-side node on the 3D curve instead.
MidsideNode surfaceMidsideNode(const ParametricSurface& surface,
                               const Eigen::Vector2d& a,
                               const Eigen::Vector2d& b);

/// The surface point closest to the chord midpoint of S(a) S(b): Gauss-Newton projection started
/// at surfaceMidsideNode(a, b). Where the uv segment is a poor image of the 3D edge (long steps in
/// u near a pole), this keeps the quadratic edge close to its chord; elsewhere the two agree to
/// second order. Falls back to the uv-segment node if the projection does not get closer.
MidsideNode projectedMidsideNode(const ParametricSurface& surface,
                                 const Eigen::Vector2d& a,
                                 const Eigen::Vector2d& b);

} // namespace afm
