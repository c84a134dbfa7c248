#include "AabbTree.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

TEST(AabbTree, QueriesMatchBruteForceUnderInsertAndRemove)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> position(0.0, 100.0), extent(0.0, 3.0);
  afm::AabbTree tree;
  std::vector<afm::Box> boxes;
  std::vector<int> handles;
  std::vector<bool> alive;
  auto randomBox = [&]()
  {
    const Eigen::Vector3d lo(position(rng), position(rng), position(rng));
    const Eigen::Vector3d size(extent(rng), extent(rng), extent(rng));
    return afm::Box{ lo, lo + size };
  };
  for (int i = 0; i < 4000; ++i)
  {
    boxes.push_back(randomBox());
    handles.push_back(tree.insert(boxes.back(), i));
    alive.push_back(true);
  }
  for (int i = 0; i < 4000; i += 3)
  {
    tree.remove(handles[i]);
    alive[i] = false;
  }
  for (int i = 0; i < 500; ++i)
  {
    boxes.push_back(randomBox());
    handles.push_back(tree.insert(boxes.back(), static_cast<int>(boxes.size()) - 1));
    alive.push_back(true);
  }
  const int count = static_cast<int>(std::count(alive.begin(), alive.end(), true));
  EXPECT_EQ(tree.size(), count);
  EXPECT_LE(tree.height(), 2.5 * std::log2(count) + 2);
  for (int q = 0; q < 200; ++q)
  {
    const afm::Box query = randomBox().inflated(2.0);
    std::vector<int> found;
    tree.query(query, found);
    std::sort(found.begin(), found.end());
    std::vector<int> expected;
    for (int i = 0; i < static_cast<int>(boxes.size()); ++i)
      if (alive[i] && boxes[i].overlaps(query))
        expected.push_back(i);
    ASSERT_EQ(found, expected);
  }
  // Touching boxes count as overlapping (closed boxes).
  afm::AabbTree small;
  small.insert({ Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 1, 1) }, 42);
  std::vector<int> touching;
  small.query({ Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(2, 2, 2) }, touching);
  EXPECT_EQ(touching, std::vector<int>{ 42 });
}
