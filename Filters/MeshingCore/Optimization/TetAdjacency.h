// Node -> incident tets in compressed (CSR) form, shared by smoothing and swaps.
#pragma once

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

} // namespace afm
