#pragma once
// Pairs of triangles of a surface mesh that cross or touch away from their shared nodes: the
// surface mesher's check in 3D before it hands a surface on (faces meshed one by one in their
// parameter planes can cut each other where two faces come close), and the tetrahedralizer's
// check of its input.
#include <Eigen/Core>

#include <array>
#include <utility>
#include <vector>

namespace afm
{

/// Every pair (t, s), t < s, of triangles that meet anywhere other than in the simplex of their
/// shared nodes (exact predicates; equal node ids are the same point), at most `maxPairs` of them,
/// in increasing order of t then s, the same for any number of `threads`.
std::vector<std::pair<int, int>> intersectingTriangles(
  const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 3>>& triangles,
  std::size_t maxPairs = 1000,
  int threads = 1);

} // namespace afm
