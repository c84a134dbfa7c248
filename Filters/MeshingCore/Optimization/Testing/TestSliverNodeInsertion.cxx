#include "MeshChecks.h"
#include "Quality.h"
#include "SliverNodeInsertion.h"
#include "TetMeshOptimizer.h"

#include <gtest/gtest.h>

using namespace afm;
using namespace afm::testing;
using Tet = std::array<int, 4>;

namespace
{

double minDihedral(const Points& p, const Tets& tets)
{
  double worst = 180;
  for (const Tet& t : tets)
    worst = std::min(worst, dihedralAngles(p[t[0]], p[t[1]], p[t[2]], p[t[3]]).minDegrees);
  return worst;
}

// A flat sliver (diagonals AC at z = 0 and BD at z = h) whose two upper faces are coned to P
// above and two lower faces to Q below: five tets, every node on the boundary, as a sliver
// against the surface has them. Points: A B C D P Q.
void sliverBetweenApexes(double h, Points& p, Tets& tets)
{
  p = { { 0, 0, 0 }, { 1, 0, h }, { 1, 1, 0 }, { 0, 1, h }, { 0.5, 0.5, 0.8 }, { 0.5, 0.5, -0.8 } };
  tets = { { 0, 1, 2, 3 } };
  if (tetVolume(p[0], p[1], p[2], p[3]) < 0)
    tets[0] = { 0, 2, 1, 3 };
  // Each face of the sliver joined to the apex on its outer side.
  const Tet s = tets[0];
  for (int k = 0; k < 4; ++k)
  {
    Tet t = s;
    for (int apex : { 4, 5 })
    {
      // The face seen from the far side: the sliver's node replaced by the apex, two others
      // swapped; positive when the apex is on the far side.
      t[static_cast<std::size_t>(k)] = apex;
      std::swap(t[static_cast<std::size_t>((k + 1) % 4)], t[static_cast<std::size_t>((k + 2) % 4)]);
      if (tetVolume(p[t[0]], p[t[1]], p[t[2]], p[t[3]]) > 0)
      {
        tets.push_back(t);
        break;
      }
      t = s;
    }
  }
}

} // namespace

TEST(SliverNodeInsertion, RemovesASliverOfFixedNodes)
{
  Points p;
  Tets tets;
  sliverBetweenApexes(0.05, p, tets);
  ASSERT_EQ(tets.size(), 5u);
  ASSERT_TRUE(allPositive(p, tets));
  const double before = minDihedral(p, tets);
  const auto boundary = boundaryFaces(tets);
  const double volume = totalVolume(p, tets);
  std::vector<int> origin{ 0, 1, 2, 3, 4 };
  const int inserted = insertNodesAtSlivers(p, tets, origin);
  EXPECT_EQ(inserted, 1);
  EXPECT_EQ(p.size(), 7u);
  EXPECT_TRUE(allPositive(p, tets));
  EXPECT_TRUE(facesUsedAtMostTwice(tets));
  EXPECT_EQ(boundaryFaces(tets), boundary);
  EXPECT_NEAR(totalVolume(p, tets), volume, 1e-12);
  EXPECT_GT(minDihedral(p, tets), before + 10);
  EXPECT_EQ(origin.size(), tets.size());
  EXPECT_TRUE(std::count(origin.begin(), origin.end(), -1) > 0);
}

TEST(SliverNodeInsertion, KeepsTheSFloorAndLeavesGoodMeshesAlone)
{
  Points p;
  Tets tets;
  sliverBetweenApexes(0.05, p, tets);
  std::vector<int> origin(tets.size(), 0);
  SliverInsertionOptions o;
  o.minRadiusRatio = 0.99; // no cone reaches it
  EXPECT_EQ(insertNodesAtSlivers(p, tets, origin, o), 0);
  EXPECT_EQ(tets.size(), 5u);
  // A regular tet has no dihedral angle below the cutoff.
  Points q{ { 1, 1, 1 }, { 1, -1, -1 }, { -1, 1, -1 }, { -1, -1, 1 } };
  Tets one{ { 0, 1, 2, 3 } };
  if (tetVolume(q[0], q[1], q[2], q[3]) < 0)
    one[0] = { 0, 2, 1, 3 };
  std::vector<int> origin1{ 0 };
  EXPECT_EQ(insertNodesAtSlivers(q, one, origin1), 0);
}

// The optimizer reaches the sliver only by insertion: every node is fixed and swaps are off.
TEST(SliverNodeInsertion, OptimizerRemovesSliverOfFixedNodes)
{
  Points p;
  Tets tets;
  sliverBetweenApexes(0.05, p, tets);
  std::vector<int> origin{ 0, 1, 2, 3, 4 };
  std::vector<bool> fixed(p.size(), true);
  const double minSBefore = stats(p, tets).minS;
  TetOptimizationOptions o = testOptimizationOptions();
  o.swaps = false;
  const TetOptimizationReport r = optimizeTetMesh(p, tets, origin, fixed, o);
  EXPECT_GE(r.sliverInsertions, 1);
  EXPECT_GT(minDihedral(p, tets), 15);
  EXPECT_GE(r.minSAfter, minSBefore);
  ASSERT_EQ(r.nodeOrigin.size(), p.size());
  EXPECT_EQ(r.nodeOrigin.back(), -1);
  for (int i = 0; i < 6; ++i)
    EXPECT_EQ(r.nodeOrigin[static_cast<std::size_t>(i)], i);
  EXPECT_TRUE(allPositive(p, tets));
}

// The ring of one edge of the worst tet of occt__bug31292.stp (9.79 deg): the needle surface
// triangle 2-3-4 (8.7 deg at 4) in the plane z = 30 beside the convex edge x = 125, z = 30, and
// the tet 5-4-2-3 over it to node 5 on the face x = 125. An apex with S >= the floor exists only
// close to the needle's short edge 2-3; the search from the ring's most interior point stalls
// below the floor and took no node before it restarted from the tets' centroids.
TEST(SliverNodeInsertion, FindsTheApexBesideANeedleAtAConvexEdge)
{
  Points p{ { 126.04129909141449, 84.177880795258844, 30 },
            { 126.90898084162892, 85.609325622275279, 30 },
            { 125.26127640575852, 86.028009967404216, 30 },
            { 125, 86.116560693205756, 30 },
            { 125, 84.314975392001074, 30 },
            { 125, 85.38315134108025, 27.978329106854066 },
            { 126.31256060890277, 86.598653674843632, 28.384412550276565 },
            { 125.3464496770797, 86.432844039178178, 29.31396134465378 } };
  Tets tets{ { 0, 4, 2, 5 }, { 5, 4, 2, 3 }, { 1, 0, 2, 5 },
             { 2, 6, 1, 5 }, { 2, 3, 7, 5 }, { 5, 7, 2, 6 } };
  ASSERT_TRUE(allPositive(p, tets));
  ASSERT_LT(minDihedral(p, tets), 10);
  const auto boundary = boundaryFaces(tets);
  const double volume = totalVolume(p, tets);
  std::vector<int> origin(tets.size(), 0);
  SliverInsertionOptions o;
  o.minRadiusRatio = 0.2651; // that solid's minimum S
  EXPECT_EQ(insertNodesAtSlivers(p, tets, origin, o), 1);
  EXPECT_TRUE(allPositive(p, tets));
  EXPECT_EQ(boundaryFaces(tets), boundary);
  EXPECT_NEAR(totalVolume(p, tets), volume, 1e-9 * volume);
  EXPECT_GT(minDihedral(p, tets), 14);
  EXPECT_GE(stats(p, tets).minS, o.minRadiusRatio);
}
