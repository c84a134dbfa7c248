#include "SurfaceIntersections.h"

#include "AabbTree.h"
#include "Intersections.h"

#include <algorithm>

namespace afm
{

std::vector<std::pair<int, int>> intersectingTriangles(
  const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 3>>& triangles,
  std::size_t maxPairs)
{
  AabbTree tree;
  std::vector<Box> boxes(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    const Eigen::Vector3d &a = points[triangles[t][0]], &b = points[triangles[t][1]],
                          &c = points[triangles[t][2]];
    boxes[t] = { a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c) };
    tree.insert(boxes[t], static_cast<int>(t));
  }
  std::vector<std::pair<int, int>> pairs;
  std::vector<int> nearby;
  for (std::size_t t = 0; t < triangles.size() && pairs.size() < maxPairs; ++t)
  {
    nearby.clear();
    tree.query(boxes[t], nearby);
    std::sort(nearby.begin(), nearby.end());
    const Triangle t1{ points[triangles[t][0]], points[triangles[t][1]], points[triangles[t][2]] };
    for (const int s : nearby)
    {
      if (s <= static_cast<int>(t))
        continue;
      const Triangle t2{ points[triangles[s][0]],
                         points[triangles[s][1]],
                         points[triangles[s][2]] };
      if (trianglesConflict(t1, triangles[t], t2, triangles[s]))
      {
        pairs.emplace_back(static_cast<int>(t), s);
        if (pairs.size() >= maxPairs)
          break;
      }
    }
  }
  return pairs;
}

} // namespace afm
