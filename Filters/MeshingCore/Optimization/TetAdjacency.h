// Node -> incident tets in compressed (CSR) form, shared by smoothing and swaps; every tet's S,
// which swaps and collapses rank and compare against; and the one way the local operations
// (swaps, collapses, sliver insertion) write their result back.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <vector>

namespace afm
{

struct NodeTets
{
  std::vector<int> offsets; ///< size nodes+1; tets of node v are ids[offsets[v] .. offsets[v+1])
  std::vector<int> ids;     ///< tet indices, ascending per node
};

NodeTets buildNodeTets(int numNodes, const std::vector<std::array<int, 4>>& tets);

/// tetRadiusRatio of every tet, computed on `threads` threads.
std::vector<double> tetRadiusRatios(const std::vector<Eigen::Vector3d>& points,
                                    const std::vector<std::array<int, 4>>& tets,
                                    int threads);

/// Keeps the tets not `touched`, in order, then appends `created` (origin -1: made by the
/// optimizer); `origin` follows `tets`.
void replaceTouchedTets(std::vector<std::array<int, 4>>& tets,
                        std::vector<int>& origin,
                        const std::vector<char>& touched,
                        const std::vector<std::array<int, 4>>& created);

} // namespace afm
