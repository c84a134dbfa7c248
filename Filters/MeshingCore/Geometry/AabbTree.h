// Dynamic bounding-volume hierarchy of axis-aligned boxes with insert, remove and box query,
// kept balanced by AVL-style rotations (after Box2D's b2DynamicTree). O(log n) per operation.
#pragma once

#include <Eigen/Dense>

#include <vector>

namespace afm
{

struct Box
{
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  Eigen::Vector3d max = Eigen::Vector3d::Zero();

  bool overlaps(const Box& other) const
  {
    // Scalar and without early exits: the tree query runs this for every node it visits.
    return (min.x() <= other.max.x()) & (min.y() <= other.max.y()) & (min.z() <= other.max.z()) &
           (other.min.x() <= max.x()) & (other.min.y() <= max.y()) & (other.min.z() <= max.z());
  }
  bool contains(const Box& other) const
  {
    return (min.x() <= other.min.x()) & (min.y() <= other.min.y()) & (min.z() <= other.min.z()) &
           (other.max.x() <= max.x()) & (other.max.y() <= max.y()) & (other.max.z() <= max.z());
  }
  bool contains(const Eigen::Vector3d& p) const
  {
    return (min.x() <= p.x()) & (min.y() <= p.y()) & (min.z() <= p.z()) & (p.x() <= max.x()) &
           (p.y() <= max.y()) & (p.z() <= max.z());
  }
  Box merged(const Box& other) const
  {
    return { min.cwiseMin(other.min), max.cwiseMax(other.max) };
  }
  double surfaceArea() const
  {
    const Eigen::Vector3d d = max - min;
    return 2.0 * (d.x() * d.y() + d.y() * d.z() + d.z() * d.x());
  }
  Box inflated(double margin) const { return { min.array() - margin, max.array() + margin }; }
};

class AabbTree
{
public:
  /// Inserts a box carrying `payload`; returns a handle for remove().
  int insert(const Box& box, int payload);
  void remove(int handle);
  /// Appends the payload of every stored box that overlaps `box` (closed boxes) to `out`.
  void query(const Box& box, std::vector<int>& out) const;
  /// The box stored under a handle from insert().
  const Box& box(int handle) const { return Nodes[handle].box; }
  int size() const { return Count; }
  /// Height of the tree (0 when empty); for tests of the balancing.
  int height() const;

private:
  // One cache line per node, the box first: the query reads little else.
  struct alignas(64) Node
  {
    Box box;
    int left = -1;  // -1 for a leaf
    int right = -1; // a leaf's payload
    int parent = -1;
    int height = 0; // leaf = 0, free = -1
    bool isLeaf() const { return left < 0; }
  };
  int allocateNode();
  void freeNode(int node);
  void insertLeaf(int leaf);
  void removeLeaf(int leaf);
  int balance(int node);
  void refit(int node);

  std::vector<Node> Nodes;
  std::vector<int> FreeList;
  int Root = -1;
  int Count = 0;
  mutable std::vector<int> Stack;
};

} // namespace afm
