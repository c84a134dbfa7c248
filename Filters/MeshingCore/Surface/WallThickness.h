#pragma once
// How thick the material is under each node of a closed triangle surface: the distance along
// the inward normal to where the ray leaves the solid. The surface mesher uses it so that a thin
// wall gets at least a given number of elements across (proximity sizing; Netgen and gmsh size
// by the distance between faces in the same spirit).
#include <Eigen/Core>

#include <array>
#include <functional>
#include <limits>
#include <vector>

namespace afm
{

/// For each node of the closed, outward-oriented triangles: the distance along its inward
/// normal (the area-weighted mean of its triangles' normals, reversed) to the nearest triangle
/// not incident to the node that the ray meets from inside (where it leaves the solid), if
/// that is at most searchDistance(node); +infinity otherwise (and for nodes of no triangle).
/// Floating-point ray casting: a sizing measure, not a validity test.
std::vector<double> wallThicknessAtNodes(const std::vector<Eigen::Vector3d>& points,
                                         const std::vector<std::array<int, 3>>& triangles,
                                         const std::function<double(int)>& searchDistance);

constexpr double NoWall = std::numeric_limits<double>::infinity();

} // namespace afm
