// Node removal by edge collapse: a free interior node a is merged into a neighbour b (the tets of
// edge ab disappear, a is replaced by b in the others of a's star) when that raises the worst S
// of a's star; and the compaction of the points array once nodes are gone.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <vector>

namespace afm
{

/// One sweep over the free interior nodes whose star has a tet with S < `qualityCutoff`, worst
/// star first (ties by index). Node a (fixed[a] == false, every face of its star through a shared
/// by two tets, so it is on no boundary face) is collapsed onto the neighbour b whose new tets
/// have the highest worst S, when every new tet is positively oriented (exact orient3d: then the
/// new tets tile a's star exactly), their worst S is strictly above the worst S of a's star, and,
/// with k tets fewer, the sum of S over the star drops by at most k * referenceMeanS and the
/// number of tets with S >= 0.8 by at most k * referenceFraction: to first order, a mesh with that
/// mean S and fraction >= 0.8 would lower neither (references 1: no condition on the mean, and no
/// more tets below 0.8 than before). The references are parameters, not the current mesh's, so
/// whether a node collapses depends only on its star (which the active flags rely on). b
/// may be any node (fixed or not); it does not move. Each tet takes part in at most one collapse
/// per sweep, so the result depends on nothing but the input. Removed tets are dropped, new ones
/// appended with origin -1; removed[a] is set to 1 for each node removed (the points are not
/// touched: a removed node is simply no longer used, see compactNodes). With `activeNodes` (one
/// flag per point), only flagged nodes are tried, and on return the flags mark the nodes of the
/// new tets: with the points unchanged, only those can have become collapsible. Returns the
/// number of nodes removed. The candidates are evaluated on `threads` threads; the result does
/// not depend on their number.
int collapseNodesSweep(const std::vector<Eigen::Vector3d>& points,
                       std::vector<std::array<int, 4>>& tets,
                       std::vector<int>& origin,
                       const std::vector<bool>& fixed,
                       std::vector<char>& removed,
                       std::vector<char>* activeNodes = nullptr,
                       double qualityCutoff = 1.0,
                       double referenceMeanS = 1.0,
                       double referenceFraction = 1.0,
                       int threads = 1);

/// Drops the points with removed[i] != 0 (surviving points keep their relative order, so points
/// before the first removed one keep their indices) and renumbers `tets`. Returns, for each
/// remaining point, its index before.
std::vector<int> compactNodes(std::vector<Eigen::Vector3d>& points,
                              std::vector<std::array<int, 4>>& tets,
                              const std::vector<char>& removed);

} // namespace afm
