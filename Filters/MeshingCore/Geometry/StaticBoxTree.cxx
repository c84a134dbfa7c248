#include "StaticBoxTree.h"

#include <algorithm>
#include <numeric>

namespace afm
{
namespace
{
constexpr int kLeafSize = 4;
}

StaticBoxTree::StaticBoxTree(const std::vector<Box>& boxes)
{
  std::vector<int> order(boxes.size());
  std::iota(order.begin(), order.end(), 0);
  Nodes.reserve(boxes.size() / 2 + 1);
  Items.reserve(boxes.size());
  ItemBoxes.reserve(boxes.size());
  if (!boxes.empty())
    build(order, 0, static_cast<int>(boxes.size()), boxes);
}

int StaticBoxTree::build(std::vector<int>& order, int begin, int end, const std::vector<Box>& boxes)
{
  const int index = static_cast<int>(Nodes.size());
  Nodes.emplace_back();
  Box bounds = boxes[static_cast<std::size_t>(order[static_cast<std::size_t>(begin)])];
  Box centres{ bounds.min + bounds.max, bounds.min + bounds.max };
  for (int i = begin + 1; i < end; ++i)
  {
    const Box& b = boxes[static_cast<std::size_t>(order[static_cast<std::size_t>(i)])];
    bounds = bounds.merged(b);
    const Eigen::Vector3d centre = b.min + b.max;
    centres = centres.merged({ centre, centre });
  }
  Nodes[static_cast<std::size_t>(index)].box = bounds;
  if (end - begin <= kLeafSize)
  {
    Node& leaf = Nodes[static_cast<std::size_t>(index)];
    leaf.first = static_cast<int>(Items.size());
    leaf.count = end - begin;
    for (int i = begin; i < end; ++i)
    {
      const int item = order[static_cast<std::size_t>(i)];
      Items.push_back(item);
      ItemBoxes.push_back(boxes[static_cast<std::size_t>(item)]);
    }
    return index;
  }
  // Split at the median centre along the longest side of the centres' box (ties by index, so the
  // tree does not depend on the library's nth_element).
  const Eigen::Vector3d extent = centres.max - centres.min;
  int axis = 0;
  if (extent[1] > extent[axis])
    axis = 1;
  if (extent[2] > extent[axis])
    axis = 2;
  const int middle = begin + (end - begin) / 2;
  std::nth_element(order.begin() + begin,
                   order.begin() + middle,
                   order.begin() + end,
                   [&](int a, int b)
                   {
                     const double ca = boxes[static_cast<std::size_t>(a)].min[axis] +
                                       boxes[static_cast<std::size_t>(a)].max[axis];
                     const double cb = boxes[static_cast<std::size_t>(b)].min[axis] +
                                       boxes[static_cast<std::size_t>(b)].max[axis];
                     return ca < cb || (ca == cb && a < b);
                   });
  build(order, begin, middle, boxes);
  const int right = build(order, middle, end, boxes);
  Nodes[static_cast<std::size_t>(index)].right = right;
  return index;
}

void StaticBoxTree::query(const Box& box, std::vector<int>& out, std::vector<int>& stack) const
{
  if (Nodes.empty())
    return;
  stack.clear();
  stack.push_back(0);
  while (!stack.empty())
  {
    const int index = stack.back();
    stack.pop_back();
    const Node& node = Nodes[static_cast<std::size_t>(index)];
    if (!node.box.overlaps(box))
      continue;
    if (node.count > 0)
    {
      for (int i = node.first; i < node.first + node.count; ++i)
        if (ItemBoxes[static_cast<std::size_t>(i)].overlaps(box))
          out.push_back(Items[static_cast<std::size_t>(i)]);
      continue;
    }
    stack.push_back(node.right);
    stack.push_back(index + 1);
  }
}

} // namespace afm
