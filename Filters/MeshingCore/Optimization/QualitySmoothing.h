// Quality-driven smoothing: each free node moves to raise the worst S of its incident tets.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <vector>

namespace afm
{

/// One Gauss-Seidel sweep over the free nodes in index order. A move is accepted only when every
/// incident tet stays positively oriented (exact) and the incident worst S strictly rises.
/// Sets moved[v] = true for each node moved; returns the number of accepted moves.
int smoothTetMeshSweep(std::vector<Eigen::Vector3d>& points,
                       const std::vector<std::array<int, 4>>& tets,
                       const std::vector<bool>& fixed,
                       std::vector<bool>& moved);

} // namespace afm
