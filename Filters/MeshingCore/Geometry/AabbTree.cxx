#include "AabbTree.h"

#include <algorithm>
#include <cassert>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace afm
{

int AabbTree::allocateNode()
{
  if (!FreeList.empty())
  {
    const int node = FreeList.back();
    FreeList.pop_back();
    Nodes[node] = Node();
    return node;
  }
  Nodes.emplace_back();
  return static_cast<int>(Nodes.size()) - 1;
}

void AabbTree::freeNode(int node)
{
  Nodes[node].height = -1;
  FreeList.push_back(node);
}

int AabbTree::insert(const Box& box, int payload)
{
  const int leaf = allocateNode();
  Nodes[leaf].box = box;
  Nodes[leaf].right = payload;
  insertLeaf(leaf);
  ++Count;
  return leaf;
}

void AabbTree::remove(int handle)
{
  assert(handle >= 0 && handle < static_cast<int>(Nodes.size()) && Nodes[handle].isLeaf());
  removeLeaf(handle);
  freeNode(handle);
  --Count;
}

void AabbTree::refit(int node)
{
  while (node >= 0)
  {
    node = balance(node);
    Node& n = Nodes[node];
    n.box = Nodes[n.left].box.merged(Nodes[n.right].box);
    n.height = 1 + std::max(Nodes[n.left].height, Nodes[n.right].height);
    node = n.parent;
  }
}

void AabbTree::insertLeaf(int leaf)
{
  if (Root < 0)
  {
    Root = leaf;
    Nodes[leaf].parent = -1;
    return;
  }
  // Descend towards the sibling that increases the surface area least (surface area heuristic).
  // A child's areas (its own, merged with the leaf) are the next level's: computed once.
  const Box leafBox = Nodes[leaf].box;
  int index = Root;
  double area = Nodes[Root].box.surfaceArea();
  double combinedArea = Nodes[Root].box.merged(leafBox).surfaceArea();
  struct ChildCost
  {
    double mergedArea, ownArea, cost;
  };
  while (!Nodes[index].isLeaf())
  {
    const Node& n = Nodes[index];
    const double cost = 2.0 * combinedArea;
    const double inheritance = 2.0 * (combinedArea - area);
    auto childCost = [&](int child) -> ChildCost
    {
      const double mergedArea = leafBox.merged(Nodes[child].box).surfaceArea();
      if (Nodes[child].isLeaf())
        return { mergedArea, 0.0, mergedArea + inheritance };
      const double ownArea = Nodes[child].box.surfaceArea();
      return { mergedArea, ownArea, mergedArea - ownArea + inheritance };
    };
    const ChildCost left = childCost(n.left);
    const ChildCost right = childCost(n.right);
    if (cost < left.cost && cost < right.cost)
      break;
    const bool goLeft = left.cost < right.cost;
    index = goLeft ? n.left : n.right;
    area = goLeft ? left.ownArea : right.ownArea;
    combinedArea = goLeft ? left.mergedArea : right.mergedArea;
  }
  const int sibling = index;
  const int oldParent = Nodes[sibling].parent;
  const int newParent = allocateNode();
  Nodes[newParent].parent = oldParent;
  Nodes[newParent].box = leafBox.merged(Nodes[sibling].box);
  Nodes[newParent].height = Nodes[sibling].height + 1;
  Nodes[newParent].left = sibling;
  Nodes[newParent].right = leaf;
  Nodes[sibling].parent = newParent;
  Nodes[leaf].parent = newParent;
  if (oldParent < 0)
    Root = newParent;
  else if (Nodes[oldParent].left == sibling)
    Nodes[oldParent].left = newParent;
  else
    Nodes[oldParent].right = newParent;
  refit(Nodes[leaf].parent);
}

void AabbTree::removeLeaf(int leaf)
{
  if (leaf == Root)
  {
    Root = -1;
    return;
  }
  const int parent = Nodes[leaf].parent;
  const int grandParent = Nodes[parent].parent;
  const int sibling = Nodes[parent].left == leaf ? Nodes[parent].right : Nodes[parent].left;
  if (grandParent < 0)
  {
    Root = sibling;
    Nodes[sibling].parent = -1;
    freeNode(parent);
    return;
  }
  if (Nodes[grandParent].left == parent)
    Nodes[grandParent].left = sibling;
  else
    Nodes[grandParent].right = sibling;
  Nodes[sibling].parent = grandParent;
  freeNode(parent);
  refit(grandParent);
}

// Rotates node a up or down when its subtrees' heights differ by more than one; returns the
// node now at a's place.
int AabbTree::balance(int iA)
{
  Node& a = Nodes[iA];
  if (a.isLeaf() || a.height < 2)
    return iA;
  const int iB = a.left, iC = a.right;
  const int diff = Nodes[iC].height - Nodes[iB].height;
  auto rotateUp = [&](int iUp, int iOther)
  {
    // iUp (a child of a) becomes a's parent; its taller child stays, the shorter goes to a.
    Node& up = Nodes[iUp];
    const int iF = up.left, iG = up.right;
    up.left = iA;
    up.parent = Nodes[iA].parent;
    Nodes[iA].parent = iUp;
    if (up.parent >= 0)
    {
      if (Nodes[up.parent].left == iA)
        Nodes[up.parent].left = iUp;
      else
        Nodes[up.parent].right = iUp;
    }
    else
      Root = iUp;
    const bool fTaller = Nodes[iF].height > Nodes[iG].height;
    const int iKeep = fTaller ? iF : iG, iMove = fTaller ? iG : iF;
    up.right = iKeep;
    if (Nodes[iA].left == iUp)
      Nodes[iA].left = iMove;
    else
      Nodes[iA].right = iMove;
    Nodes[iMove].parent = iA;
    Node& na = Nodes[iA];
    na.box = Nodes[iOther].box.merged(Nodes[iMove].box);
    na.height = 1 + std::max(Nodes[iOther].height, Nodes[iMove].height);
    up.box = na.box.merged(Nodes[iKeep].box);
    up.height = 1 + std::max(na.height, Nodes[iKeep].height);
    return iUp;
  };
  if (diff > 1)
    return rotateUp(iC, iB);
  if (diff < -1)
    return rotateUp(iB, iC);
  return iA;
}

namespace
{
// The query box, laid out for Box::overlaps against stored boxes two coordinates at a time (the
// same six comparisons).
class QueryBox
{
public:
  explicit QueryBox(const Box& box)
    : Original(box)
  {
#if defined(__SSE2__)
    MinXY = _mm_loadu_pd(box.min.data());
    MaxXY = _mm_loadu_pd(box.max.data());
#endif
  }
  bool overlaps(const Box& stored) const
  {
#if defined(__SSE2__)
    const __m128d below = _mm_cmple_pd(_mm_loadu_pd(stored.min.data()), MaxXY);
    const __m128d above = _mm_cmple_pd(MinXY, _mm_loadu_pd(stored.max.data()));
    return (_mm_movemask_pd(_mm_and_pd(below, above)) == 3) & (stored.min.z() <= Original.max.z()) &
           (Original.min.z() <= stored.max.z());
#else
    return stored.overlaps(Original);
#endif
  }

private:
  const Box& Original;
#if defined(__SSE2__)
  __m128d MinXY, MaxXY;
#endif
};
} // namespace

void AabbTree::query(const Box& box, std::vector<int>& out) const
{
  // Children are tested before they are pushed; the nodes visited, and the order of `out`, are
  // those of a depth-first walk pushing left, then right. The stack holds at most one pending
  // node per level and two at the deepest.
  const QueryBox query(box);
  if (Root < 0 || !query.overlaps(Nodes[Root].box))
    return;
  if (Stack.size() < static_cast<std::size_t>(Nodes[Root].height) + 2)
    Stack.resize(Nodes[Root].height + 2);
  int* stack = Stack.data();
  int top = 0;
  stack[top++] = Root;
  while (top > 0)
  {
    const Node& n = Nodes[stack[--top]];
    if (n.isLeaf())
    {
      out.push_back(n.right);
      continue;
    }
    assert(top + 2 <= static_cast<int>(Stack.size()));
    if (query.overlaps(Nodes[n.left].box))
      stack[top++] = n.left;
    if (query.overlaps(Nodes[n.right].box))
      stack[top++] = n.right;
  }
}

int AabbTree::height() const
{
  return Root < 0 ? 0 : Nodes[Root].height + 1;
}

} // namespace afm
