// Bounding-volume hierarchy of a fixed set of boxes, built once top-down by median splits: for
// many queries against boxes that do not move (the surface's crossing check), where AabbTree's
// one-by-one inserts cost more than the queries. Queries are const and use the caller's stack,
// so several threads may query one tree at once.
#pragma once

#include "AabbTree.h"

#include <vector>

namespace afm
{

class StaticBoxTree
{
public:
  explicit StaticBoxTree(const std::vector<Box>& boxes);
  /// Appends the index (in the constructor's vector) of every box that overlaps `box` (closed
  /// boxes) to `out`, in no particular order; `stack` is scratch space.
  void query(const Box& box, std::vector<int>& out, std::vector<int>& stack) const;

private:
  // Depth-first order: an inner node's left child follows it.
  struct Node
  {
    Box box;
    int right = -1; // inner: the right child
    int first = 0;  // leaf: its items are [first, first + count) of Items
    int count = 0;  // 0 for an inner node
  };
  int build(std::vector<int>& order, int begin, int end, const std::vector<Box>& boxes);

  std::vector<Node> Nodes;
  std::vector<int> Items;     // box indices, leaf by leaf
  std::vector<Box> ItemBoxes; // their boxes, in the same order
};

} // namespace afm
