// Which solids of a multi-solid surface may share a node. Two solids share a node only through
// a face they both bound from opposite sides there (a glued interface). Solids that touch along
// an edge or at a point only, or that overlap (the same triangle on the same side of both), get
// separate copies of the node: otherwise the tetrahedra of the two would have a boundary edge
// used by four faces, or a face with tets of both on the same side. A solid overlapping an
// earlier one shares no node with any other solid.
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace afm
{

struct SolidContact
{
  int solidA = 0, solidB = 0; // indices into the solids given, solidA < solidB
  int splitNodes = 0;         // nodes of both that each keeps a copy of
  int sameSideTriangles = 0;  // triangles both bound from the same side: they overlap
};

struct NodeCopies
{
  // The copy of `node` solid `solid` uses: 0, or 1, 2, ... for the second, third, ... group of
  // solids joined by faces at that node (groups numbered by their lowest solid index).
  int copyOf(size_t solid, std::int64_t node) const;

  size_t solidCount = 0;
  std::unordered_map<std::uint64_t, int> nonZero; // node * solidCount + solid -> copy
  std::vector<SolidContact> contacts;             // pairs with split nodes, by (solidA, solidB)
};

// `solids[s]`: the triangles of solid s, corners as node ids into `points`. A solid whose
// triangles enclose a negative volume is taken as oriented inwards (its sides are flipped).
NodeCopies assignNodeCopies(const std::vector<std::vector<std::array<std::int64_t, 3>>>& solids,
                            const std::vector<Eigen::Vector3d>& points);

} // namespace afm
