#include "StaticBoxTree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

TEST(StaticBoxTree, QueriesMatchBruteForce)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> position(0.0, 100.0), extent(0.0, 3.0);
  auto randomBox = [&]()
  {
    const Eigen::Vector3d lo(position(rng), position(rng), position(rng));
    const Eigen::Vector3d size(extent(rng), extent(rng), extent(rng));
    return afm::Box{ lo, lo + size };
  };
  // Sizes around the leaf size, and many boxes with equal centres (all on one spot).
  for (const int n : { 0, 1, 3, 4, 5, 9, 5000 })
  {
    std::vector<afm::Box> boxes;
    for (int i = 0; i < n; ++i)
      boxes.push_back(i % 7 == 0
                        ? afm::Box{ Eigen::Vector3d(50, 50, 50), Eigen::Vector3d(51, 51, 51) }
                        : randomBox());
    const afm::StaticBoxTree tree(boxes);
    std::vector<int> found, stack;
    for (int q = 0; q < 300; ++q)
    {
      const afm::Box query =
        q == 0 ? afm::Box{ Eigen::Vector3d(51, 51, 51), Eigen::Vector3d(52, 52, 52) } // touching
               : randomBox().inflated(2.0);
      found.clear();
      tree.query(query, found, stack);
      std::sort(found.begin(), found.end());
      std::vector<int> expected;
      for (int i = 0; i < n; ++i)
        if (boxes[static_cast<std::size_t>(i)].overlaps(query))
          expected.push_back(i);
      ASSERT_EQ(found, expected) << n << " boxes, query " << q;
    }
  }
}
