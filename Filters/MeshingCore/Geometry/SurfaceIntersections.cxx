#include "SurfaceIntersections.h"

#include "Intersections.h"
#include "ParallelFor.h"
#include "StaticBoxTree.h"

#include <algorithm>

namespace afm
{

std::vector<std::pair<int, int>> intersectingTriangles(
  const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 3>>& triangles,
  std::size_t maxPairs,
  int threads)
{
  std::vector<Box> boxes(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t)
  {
    const Eigen::Vector3d &a = points[triangles[t][0]], &b = points[triangles[t][1]],
                          &c = points[triangles[t][2]];
    boxes[t] = { a.cwiseMin(b).cwiseMin(c), a.cwiseMax(b).cwiseMax(c) };
  }
  const StaticBoxTree tree(boxes);

  // Blocks of triangles, each with its own pairs, joined in block order: the same pairs, in the
  // same order, for any number of threads.
  constexpr std::size_t kBlock = 2048;
  const std::size_t numBlocks = (triangles.size() + kBlock - 1) / kBlock;
  std::vector<std::vector<std::pair<int, int>>> blockPairs(numBlocks);
  auto work = [&](std::size_t firstBlock, std::size_t lastBlock)
  {
    std::vector<int> nearby, stack;
    for (std::size_t block = firstBlock; block < lastBlock; ++block)
    {
      std::vector<std::pair<int, int>>& pairs = blockPairs[block];
      const std::size_t end = std::min(triangles.size(), (block + 1) * kBlock);
      for (std::size_t t = block * kBlock; t < end && pairs.size() < maxPairs; ++t)
      {
        nearby.clear();
        tree.query(boxes[t], nearby, stack);
        std::sort(nearby.begin(), nearby.end());
        const Triangle t1{ points[triangles[t][0]],
                           points[triangles[t][1]],
                           points[triangles[t][2]] };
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
    }
  };
  parallelFor(numBlocks, std::max(1, threads), 1, work);

  std::vector<std::pair<int, int>> pairs;
  for (const auto& block : blockPairs)
    for (const auto& pair : block)
      if (pairs.size() < maxPairs)
        pairs.push_back(pair);
  return pairs;
}

} // namespace afm
