#include "EdgeFaceSwaps.h"
#include "MeshChecks.h"
#include "TetMeshOptimizer.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace afm;
using namespace afm::testing;

namespace
{

// Equilateral triangle of circumradius 1 in z = 0 (nodes 0,1,2), apexes (0,0,+h) and (0,0,-h)
// (nodes 3,4).
Points bipyramid(double h, double apexShift = 0)
{
  const double s = std::sqrt(3.0) / 2;
  return {
    { 1, 0, 0 }, { -0.5, s, 0 }, { -0.5, -s, 0 }, { apexShift, 0, h }, { apexShift, 0, -h }
  };
}

void orientAll(const Points& p, Tets& tets)
{
  for (auto& t : tets)
    if (orient3d(p[static_cast<std::size_t>(t[0])],
                 p[static_cast<std::size_t>(t[1])],
                 p[static_cast<std::size_t>(t[2])],
                 p[static_cast<std::size_t>(t[3])]) < 0)
      std::swap(t[0], t[1]);
}

double minS(const Points& p, const Tets& tets)
{
  return stats(p, tets).minS;
}

} // namespace

TEST(EdgeFaceSwaps, TwoThreeOnFlatPair)
{
  // Two flat tets sharing the triangle: S 0.23 each; the three around edge 3-4 have S 0.51.
  const Points p = bipyramid(0.3);
  Tets tets{ { 0, 1, 2, 3 }, { 0, 1, 2, 4 } };
  orientAll(p, tets);
  const Tets before = tets;
  std::vector<int> origin{ 0, 1 };
  SwapCounts c = swapTetMeshSweep(p, tets, origin);
  EXPECT_EQ(c.twoThree, 1);
  EXPECT_EQ(c.threeTwo, 0);
  ASSERT_EQ(tets.size(), 3u);
  EXPECT_EQ(origin, (std::vector<int>{ -1, -1, -1 }));
  EXPECT_TRUE(allPositive(p, tets));
  EXPECT_EQ(boundaryFaces(before), boundaryFaces(tets));
  EXPECT_NEAR(totalVolume(p, tets), totalVolume(p, before), 1e-14);
  EXPECT_GT(minS(p, tets), minS(p, before) + 0.2);
  for (const auto& t : tets) // every new tet holds the new edge 3-4
    EXPECT_TRUE(std::count(t.begin(), t.end(), 3) == 1 && std::count(t.begin(), t.end(), 4) == 1);
  // Nothing left to improve: a second sweep must not undo it with a 3-2.
  c = swapTetMeshSweep(p, tets, origin);
  EXPECT_EQ(c.twoThree + c.threeTwo, 0);
}

TEST(EdgeFaceSwaps, TwoThreeRejectedWhenWorse)
{
  // Well-shaped pair (h = 1, S 0.93); the three tets around 3-4 would be worse (S 0.66).
  const Points p = bipyramid(1.0);
  Tets tets{ { 0, 1, 2, 3 }, { 0, 1, 2, 4 } };
  orientAll(p, tets);
  const Tets before = tets;
  std::vector<int> origin{ 0, 1 };
  SwapCounts c = swapTetMeshSweep(p, tets, origin);
  EXPECT_EQ(c.twoThree + c.threeTwo, 0);
  EXPECT_EQ(tets, before);
}

TEST(EdgeFaceSwaps, TwoThreeRejectedWhenSegmentMissesFace)
{
  // Flat pair, but the apexes are shifted so segment 3-4 passes outside the triangle: the three
  // new tets would not all be positive.
  const Points p = bipyramid(0.3, 1.5);
  Tets tets{ { 0, 1, 2, 3 }, { 0, 1, 2, 4 } };
  orientAll(p, tets);
  ASSERT_TRUE(allPositive(p, tets));
  const Tets before = tets;
  std::vector<int> origin{ 0, 1 };
  SwapCounts c = swapTetMeshSweep(p, tets, origin);
  EXPECT_EQ(c.twoThree, 0);
  EXPECT_EQ(tets, before);
}

TEST(EdgeFaceSwaps, ThreeTwoOnNeedleRing)
{
  // Three needles around the long edge 3-4 (S 0.35) -> two near-regular tets on the triangle
  // (S 0.998).
  const Points p = bipyramid(1.5);
  Tets tets{ { 0, 1, 3, 4 }, { 1, 2, 3, 4 }, { 2, 0, 3, 4 } };
  orientAll(p, tets);
  const Tets before = tets;
  std::vector<int> origin{ 5, 6, 7 };
  SwapCounts c = swapTetMeshSweep(p, tets, origin);
  EXPECT_EQ(c.threeTwo, 1);
  EXPECT_EQ(c.twoThree, 0);
  ASSERT_EQ(tets.size(), 2u);
  EXPECT_EQ(origin, (std::vector<int>{ -1, -1 }));
  EXPECT_TRUE(allPositive(p, tets));
  EXPECT_EQ(boundaryFaces(before), boundaryFaces(tets));
  EXPECT_NEAR(totalVolume(p, tets), totalVolume(p, before), 1e-14);
  EXPECT_GT(minS(p, tets), 0.99);
  EXPECT_LT(minS(p, before), 0.4);

  // The same through the public entry point, every node fixed.
  Points q = p;
  Tets t2 = before;
  std::vector<int> o2{ 0, 1, 2 };
  TetOptimizationReport r =
    optimizeTetMesh(q, t2, o2, std::vector<bool>(q.size(), true), testOptimizationOptions());
  EXPECT_EQ(r.swaps, 1);
  EXPECT_EQ(r.nodesMoved, 0);
  EXPECT_EQ(t2.size(), 2u);
  EXPECT_GT(r.minSAfter, r.minSBefore);
}

TEST(EdgeFaceSwaps, ThreeTwoNotOnOpenRing)
{
  // Three needles around edge 4-5 that do not close the ring (a boundary edge): no 3-2.
  const Points p{ { 1, 0, 0 },  { 0, 1, 0 },   { -1, 0, 0 },
                  { 0, -1, 0 }, { 0, 0, 1.5 }, { 0, 0, -1.5 } };
  Tets tets{ { 0, 1, 4, 5 }, { 1, 2, 4, 5 }, { 2, 3, 4, 5 } };
  orientAll(p, tets);
  const Tets before = tets;
  std::vector<int> origin{ 0, 1, 2 };
  SwapCounts c = swapTetMeshSweep(p, tets, origin, false, true);
  EXPECT_EQ(c.threeTwo, 0);
  EXPECT_EQ(tets, before);
}

TEST(EdgeFaceSwaps, FourFourOnNeedleOctahedron)
{
  // Four needles around the long axis 4-5 of an octahedron with a unit square ring: the edge is
  // removed and the ring split along a diagonal (a 4-4 swap), four tets again.
  const Points p{ { 1, 0, 0 },  { 0, 1, 0 },   { -1, 0, 0 },
                  { 0, -1, 0 }, { 0, 0, 1.6 }, { 0, 0, -1.6 } };
  Tets tets{ { 0, 1, 4, 5 }, { 1, 2, 4, 5 }, { 2, 3, 4, 5 }, { 3, 0, 4, 5 } };
  orientAll(p, tets);
  const Tets before = tets;
  std::vector<int> origin{ 0, 1, 2, 3 };
  SwapCounts c = swapTetMeshSweep(p, tets, origin);
  EXPECT_EQ(c.edgeRemoval, 1);
  EXPECT_EQ(c.threeTwo + c.twoThree, 0);
  ASSERT_EQ(tets.size(), 4u);
  EXPECT_EQ(origin, (std::vector<int>{ -1, -1, -1, -1 }));
  EXPECT_TRUE(allPositive(p, tets));
  EXPECT_EQ(boundaryFaces(before), boundaryFaces(tets));
  EXPECT_NEAR(totalVolume(p, tets), totalVolume(p, before), 1e-14);
  EXPECT_GT(minS(p, tets), minS(p, before));
  for (const auto& t : tets) // edge 4-5 is gone
    EXPECT_FALSE(std::count(t.begin(), t.end(), 4) == 1 && std::count(t.begin(), t.end(), 5) == 1);
}

TEST(EdgeFaceSwaps, EdgeRemovalOnPentagonRing)
{
  // Five needles around a long edge with a regular pentagon ring -> six tets on a fan.
  Points p;
  for (int i = 0; i < 5; ++i)
    p.emplace_back(std::cos(2 * M_PI * i / 5), std::sin(2 * M_PI * i / 5), 0);
  p.emplace_back(0, 0, 1.5);
  p.emplace_back(0, 0, -1.5);
  Tets tets;
  for (int i = 0; i < 5; ++i)
    tets.push_back({ i, (i + 1) % 5, 5, 6 });
  orientAll(p, tets);
  const Tets before = tets;
  std::vector<int> origin{ 0, 1, 2, 3, 4 };
  SwapCounts c = swapTetMeshSweep(p, tets, origin);
  EXPECT_EQ(c.edgeRemoval, 1);
  ASSERT_EQ(tets.size(), 6u);
  EXPECT_TRUE(allPositive(p, tets));
  EXPECT_EQ(boundaryFaces(before), boundaryFaces(tets));
  EXPECT_NEAR(totalVolume(p, tets), totalVolume(p, before), 1e-14);
  EXPECT_GT(minS(p, tets), minS(p, before));
}

TEST(EdgeFaceSwaps, EdgeRemovalPicksTheBetterDiagonal)
{
  // A kite ring around a long axis 4-5: both diagonals give valid tets; the swap must take the
  // one whose worst S is higher.
  const Points p{ { 1, 0, 0 },  { 0, 1, 0 },   { -0.3, 0, 0 },
                  { 0, -1, 0 }, { 0, 0, 1.6 }, { 0, 0, -1.6 } };
  Tets tets{ { 0, 1, 4, 5 }, { 1, 2, 4, 5 }, { 2, 3, 4, 5 }, { 3, 0, 4, 5 } };
  orientAll(p, tets);
  ASSERT_TRUE(allPositive(p, tets));
  const Tets before = tets;
  Tets diag02{ { 0, 1, 2, 4 }, { 0, 1, 2, 5 }, { 0, 2, 3, 4 }, { 0, 2, 3, 5 } };
  Tets diag13{ { 1, 2, 3, 4 }, { 1, 2, 3, 5 }, { 1, 3, 0, 4 }, { 1, 3, 0, 5 } };
  orientAll(p, diag02);
  orientAll(p, diag13);
  ASSERT_NE(minS(p, diag02), minS(p, diag13));
  const bool expect02 = minS(p, diag02) > minS(p, diag13);
  std::vector<int> origin{ 0, 1, 2, 3 };
  SwapCounts c = swapTetMeshSweep(p, tets, origin, false, false, true);
  EXPECT_EQ(c.edgeRemoval, 1);
  ASSERT_EQ(tets.size(), 4u);
  EXPECT_TRUE(allPositive(p, tets));
  EXPECT_EQ(boundaryFaces(before), boundaryFaces(tets));
  EXPECT_NEAR(totalVolume(p, tets), totalVolume(p, before), 1e-14);
  EXPECT_DOUBLE_EQ(minS(p, tets), std::max(minS(p, diag02), minS(p, diag13)));
  const int u = expect02 ? 0 : 1, w = expect02 ? 2 : 3;
  for (const auto& t : tets) // every new tet holds the chosen diagonal
    EXPECT_TRUE(std::count(t.begin(), t.end(), u) == 1 && std::count(t.begin(), t.end(), w) == 1);
}
