#include "CurvedMeshFixtures.h"
#include "CurvedMeshRepair.h"
#include "QuadraticTetJacobian.h"
#include "Quality.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <utility>
#include <vector>

using afm::testing::CurvedMesh;
using Eigen::Vector3d;

namespace
{

afm::QuadraticTetNodes nodesOf(const CurvedMesh& mesh, int t)
{
  afm::QuadraticTetNodes x;
  for (int k = 0; k < 10; ++k)
    x[k] = mesh.points[mesh.tets[t][k]];
  return x;
}

std::vector<double> cornerDihedrals(const CurvedMesh& mesh)
{
  std::vector<double> angles;
  for (const auto& tet : mesh.tets)
    angles.push_back(afm::minDihedralAngle(
      mesh.points[tet[0]], mesh.points[tet[1]], mesh.points[tet[2]], mesh.points[tet[3]]));
  return angles;
}

std::vector<bool> validity(const CurvedMesh& mesh)
{
  std::vector<bool> valid;
  for (int t = 0; t < int(mesh.tets.size()); ++t)
    valid.push_back(afm::isValidEverywhere(nodesOf(mesh, t)));
  return valid;
}

// Repairs the mesh and checks what must hold whatever the case: the report matches an independent
// recount, no valid element became invalid, no corner tetrahedron got a dihedral angle below both
// its own smallest one and 10 degrees, and only straightened boundary mid-nodes moved, onto their
// straight midpoints.
afm::CurvedRepairReport repairAndCheck(CurvedMesh& mesh, bool allowStraightening = true)
{
  const std::vector<Vector3d> before = mesh.points;
  const std::vector<bool> validBefore = validity(mesh);
  const std::vector<double> anglesBefore = cornerDihedrals(mesh);
  const afm::CurvedRepairReport report =
    afm::repairCurvedTets(mesh.points, mesh.tets, mesh.fixed, allowStraightening);
  EXPECT_EQ(report.invalidBefore, int(std::count(validBefore.begin(), validBefore.end(), false)));
  const std::vector<bool> validAfter = validity(mesh);
  EXPECT_EQ(report.invalidAfter, int(std::count(validAfter.begin(), validAfter.end(), false)));
  for (size_t t = 0; t < validBefore.size(); ++t)
  {
    if (validBefore[t])
    {
      EXPECT_TRUE(validAfter[t]) << "tet " << t << " made invalid";
    }
  }
  const std::vector<double> anglesAfter = cornerDihedrals(mesh);
  for (size_t t = 0; t < anglesBefore.size(); ++t)
    EXPECT_GE(anglesAfter[t], std::min(anglesBefore[t], 10.0) - 1e-9)
      << "tet " << t << " made a sliver: " << anglesBefore[t] << " degrees before";
  int movedFixed = 0;
  for (const auto& tet : mesh.tets)
    for (int k = 0; k < 10; ++k)
    {
      const int n = tet[k];
      if (!mesh.fixed[n] || mesh.points[n] == before[n])
        continue;
      EXPECT_GE(k, 4) << "fixed corner " << n << " moved";
      if (k < 4)
        continue;
      const int ends[6][2] = { { 0, 1 }, { 1, 2 }, { 2, 0 }, { 0, 3 }, { 1, 3 }, { 2, 3 } };
      const Vector3d mid =
        0.5 * (mesh.points[tet[ends[k - 4][0]]] + mesh.points[tet[ends[k - 4][1]]]);
      EXPECT_LT((mesh.points[n] - mid).norm(), 1e-15);
      ++movedFixed;
    }
  // Each moved fixed mid-node is counted once per tet around its edge; compare distinct nodes.
  int distinct = 0;
  for (size_t n = 0; n < before.size(); ++n)
    distinct += mesh.fixed[n] && mesh.points[n] != before[n] ? 1 : 0;
  EXPECT_EQ(distinct, report.straightenedEdges);
  EXPECT_TRUE(movedFixed >= distinct);
  return report;
}

} // namespace

TEST(CurvedMeshRepair, ValidBallIsLeftAlone)
{
  CurvedMesh mesh = afm::testing::sphereBall(1);
  ASSERT_EQ(mesh.tets.size(), 80u);
  const std::vector<Vector3d> before = mesh.points;
  const afm::CurvedRepairReport report = repairAndCheck(mesh);
  EXPECT_EQ(report.invalidBefore, 0); // a convex boundary bulges away from the elements
  EXPECT_EQ(report.invalidAfter, 0);
  EXPECT_EQ(mesh.points, before);
}

TEST(CurvedMeshRepair, ThinLayerOverCavityIsRepairedByInteriorMoves)
{
  // The hole's faces bulge into the first layer; thin layers invert it. Measured: subdivisions 1,
  // thickness 0.1: 160 of 480 invalid; subdivisions 2, thickness 0.02: 640 of 1920.
  for (const auto& [subdivisions, thickness] : { std::pair{ 1, 0.1 }, std::pair{ 2, 0.02 } })
  {
    CurvedMesh mesh = afm::testing::sphereCavity(subdivisions, thickness, 1.5);
    const afm::CurvedRepairReport report = repairAndCheck(mesh);
    EXPECT_GT(report.invalidBefore, int(mesh.tets.size()) / 5);
    EXPECT_EQ(report.invalidAfter, 0);
    EXPECT_EQ(report.repairedByInteriorMoves, report.invalidBefore);
    EXPECT_EQ(report.straightenedEdges, 0);
    double worst = 1e300;
    for (int t = 0; t < int(mesh.tets.size()); ++t)
      worst = std::min(worst, afm::scaledJacobian(nodesOf(mesh, t)));
    EXPECT_GT(worst, 0.0);
  }
}

TEST(CurvedMeshRepair, CornerMovesMakeNoSlivers)
{
  // The first layer 0.05 thick under an outer sphere of radius 1.2: all 160 inverted elements are
  // repaired by interior moves. Moving corners without the dihedral floor took the smallest
  // dihedral angle from 4.83 to 0.01 degrees (124 corner tets below min(their own, 10 degrees));
  // repairAndCheck() fails on that.
  CurvedMesh mesh = afm::testing::sphereCavity(1, 0.05, 1.2);
  const afm::CurvedRepairReport report = repairAndCheck(mesh);
  EXPECT_EQ(report.invalidBefore, 160);
  EXPECT_EQ(report.invalidAfter, 0);
  EXPECT_EQ(report.straightenedEdges, 0);
}

TEST(CurvedMeshRepair, InteriorInversionNeedsFreeMidNodesOnly)
{
  // One tet, corners and the mid-nodes of edges (0,1),(0,2),(0,3) fixed; the free ones are
  // pushed so that det J < 0 only inside (positive at all ten nodes and the centroid).
  CurvedMesh mesh;
  mesh.points = { Vector3d(0, 0, 0),           Vector3d(1, 0, 0),
                  Vector3d(0, 1, 0),           Vector3d(0, 0, 1),
                  Vector3d(0.54, -0.1, -0.27), Vector3d(0.5, 0.5, 0),
                  Vector3d(0.37, 0.57, -0.02), Vector3d(0.09, 0.17, 0.5),
                  Vector3d(0.13, -0.26, 0.33), Vector3d(0.55, 0.16, 0.12) };
  mesh.tets = { { 0, 1, 2, 3, 4, 5, 6, 7, 8, 9 } };
  mesh.fixed = { true, true, true, true, true, false, true, true, false, false };
  const afm::CurvedRepairReport report = repairAndCheck(mesh);
  EXPECT_EQ(report.invalidBefore, 1);
  EXPECT_EQ(report.repairedByInteriorMoves, 1);
  EXPECT_EQ(report.straightenedEdges, 0);
  EXPECT_EQ(report.invalidAfter, 0);
}

TEST(CurvedMeshRepair, OnlyStraighteningFixesAFixedInversion)
{
  // Two tets sharing face (1,2,3). det J at corner 0 of the first depends on nodes 0..3 and the
  // mid-nodes of (0,1),(0,2),(0,3) only, all fixed; the curved mid-node of (0,1) folds it there.
  // The benign curved mid-nodes of (0,2) and (0,3) must stay.
  CurvedMesh mesh;
  mesh.points = {
    Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(0, 0, 1), Vector3d(1, 1, 1)
  };
  mesh.fixed.assign(5, true);
  auto midNode = [&](int a, int b, const Vector3d& offset, bool fixed)
  {
    mesh.points.push_back(0.5 * (mesh.points[a] + mesh.points[b]) + offset);
    mesh.fixed.push_back(fixed);
    return int(mesh.points.size()) - 1;
  };
  const int m01 = midNode(0, 1, Vector3d(0.35, 0, 0), true); // past 3/4 of the edge
  const int m12 = midNode(1, 2, Vector3d::Zero(), false),
            m20 = midNode(2, 0, Vector3d(-0.05, 0, 0), true);
  const int m03 = midNode(0, 3, Vector3d(-0.05, -0.02, 0), true),
            m13 = midNode(1, 3, Vector3d::Zero(), false);
  const int m23 = midNode(2, 3, Vector3d::Zero(), false);
  const int m14 = midNode(1, 4, Vector3d::Zero(), false),
            m24 = midNode(2, 4, Vector3d::Zero(), false);
  const int m34 = midNode(3, 4, Vector3d::Zero(), false);
  mesh.tets = { { 0, 1, 2, 3, m01, m12, m20, m03, m13, m23 },
                { 1, 2, 3, 4, m12, m23, m13, m14, m24, m34 } };
  ASSERT_FALSE(afm::isValidEverywhere(nodesOf(mesh, 0)));
  ASSERT_TRUE(afm::isValidEverywhere(nodesOf(mesh, 1)));

  CurvedMesh kept = mesh;
  const afm::CurvedRepairReport refused = repairAndCheck(kept, false);
  EXPECT_EQ(refused.invalidBefore, 1);
  EXPECT_EQ(refused.straightenedEdges, 0);
  EXPECT_EQ(refused.invalidAfter, 1);

  const afm::CurvedRepairReport report = repairAndCheck(mesh);
  EXPECT_EQ(report.invalidBefore, 1);
  EXPECT_EQ(report.repairedByInteriorMoves, 0);
  EXPECT_EQ(report.straightenedEdges, 1);
  EXPECT_EQ(report.invalidAfter, 0);
  EXPECT_LT((mesh.points[m01] - Vector3d(0.5, 0, 0)).norm(), 1e-15);
  EXPECT_NE(mesh.points[m20], Vector3d(0, 0.5, 0));
  EXPECT_NE(mesh.points[m03], Vector3d(0, 0, 0.5));
}

TEST(CurvedMeshRepair, IsDeterministic)
{
  CurvedMesh a = afm::testing::sphereCavity(1, 0.1, 1.5), b = a;
  afm::repairCurvedTets(a.points, a.tets, a.fixed);
  afm::repairCurvedTets(b.points, b.tets, b.fixed);
  EXPECT_EQ(a.points, b.points);
}

TEST(CurvedMeshRepair, SameResultOnOneTwoAndThreeThreads)
{
  const CurvedMesh input = afm::testing::sphereCavity(3, 0.002, 1.5);
  ASSERT_GT(input.tets.size(), 3u * 2048u); // enough elements for three threads to share
  CurvedMesh one = input;
  const afm::CurvedRepairReport expected =
    afm::repairCurvedTets(one.points, one.tets, one.fixed, true, 1);
  ASSERT_GT(expected.invalidBefore, 0);
  for (const int threads : { 2, 3 })
  {
    CurvedMesh many = input;
    const afm::CurvedRepairReport report =
      afm::repairCurvedTets(many.points, many.tets, many.fixed, true, threads);
    EXPECT_EQ(many.points, one.points) << threads;
    EXPECT_EQ(report.invalidBefore, expected.invalidBefore);
    EXPECT_EQ(report.repairedByInteriorMoves, expected.repairedByInteriorMoves);
    EXPECT_EQ(report.straightenedEdges, expected.straightenedEdges);
    EXPECT_EQ(report.invalidAfter, expected.invalidAfter);
  }
}

TEST(CurvedMeshRepair, MidNodeSharedByTwoEdgesIsNeverMoved)
{
  // Broken input seen on a real sphere (a pole's mid-node index reused for the opposite pole's
  // edge): such a node fits neither edge, so it is left where it is, free or fixed.
  CurvedMesh mesh;
  mesh.points = {
    Vector3d(0, 0, 0),           Vector3d(1, 0, 0),           Vector3d(0, 1, 0),
    Vector3d(0, 0, 1),           Vector3d(0.54, -0.1, -0.27), Vector3d(0.5, 0.5, 0),
    Vector3d(0.37, 0.57, -0.02), Vector3d(0.09, 0.17, 0.5),   Vector3d(0.13, -0.26, 0.33),
    Vector3d(0.55, 0.16, 0.12),  Vector3d(2, 0, 0),           Vector3d(1, 1, 1),
    Vector3d(1.5, 0, 0),         Vector3d(1, 0.5, 0.5),       Vector3d(1.5, 0.5, 0.5)
  };
  // All free but the corners; node 9 is the mid-node of (2,3) in the first tet and of (1,10) in
  // the second.
  mesh.tets = { { 0, 1, 2, 3, 4, 5, 6, 7, 8, 9 }, { 1, 10, 11, 3, 9, 14, 13, 8, 12, 12 } };
  mesh.fixed.assign(mesh.points.size(), false);
  for (int c : { 0, 1, 2, 3, 10, 11 })
    mesh.fixed[c] = true;
  const Vector3d shared = mesh.points[9];
  const afm::CurvedRepairReport report = afm::repairCurvedTets(mesh.points, mesh.tets, mesh.fixed);
  EXPECT_GE(report.invalidBefore, 1);
  EXPECT_EQ(mesh.points[9], shared);
  EXPECT_EQ(report.straightenedEdges, 0);
}

TEST(CurvedMeshRepair, WhatNothingElseFixesIsMadeStraightSided)
{
  // A free mid-node three edge lengths outside its tet, beyond the reach of interior moves (half
  // the mean edge length); every other mid-node fixed and straight, so nothing can make up for
  // it and no curved boundary mid-node is there to straighten. The element is made
  // straight-sided; its valid neighbour, which shares that edge, stays valid.
  CurvedMesh mesh;
  mesh.points = {
    Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(0, 0, 1), Vector3d(1, 1, 1)
  };
  mesh.fixed.assign(5, true);
  auto midNode = [&](int a, int b, const Vector3d& offset)
  {
    mesh.points.push_back(0.5 * (mesh.points[a] + mesh.points[b]) + offset);
    mesh.fixed.push_back(offset == Vector3d::Zero());
    return int(mesh.points.size()) - 1;
  };
  const int m01 = midNode(0, 1, Vector3d::Zero()), m12 = midNode(1, 2, Vector3d::Zero());
  const int m20 = midNode(2, 0, Vector3d::Zero()), m03 = midNode(0, 3, Vector3d::Zero());
  const int m13 = midNode(1, 3, Vector3d(-3, -3, 0)), m23 = midNode(2, 3, Vector3d::Zero());
  const int m14 = midNode(1, 4, Vector3d::Zero()), m24 = midNode(2, 4, Vector3d::Zero());
  const int m34 = midNode(3, 4, Vector3d::Zero());
  mesh.tets = { { 0, 1, 2, 3, m01, m12, m20, m03, m13, m23 },
                { 1, 2, 3, 4, m12, m23, m13, m14, m24, m34 } };
  ASSERT_FALSE(afm::isValidEverywhere(nodesOf(mesh, 0)));

  CurvedMesh moved = mesh;
  const afm::CurvedRepairReport refused = repairAndCheck(moved, false);
  EXPECT_EQ(refused.invalidAfter, refused.invalidBefore); // interior moves alone cannot
  EXPECT_EQ(refused.straightenedElements, 0);

  const afm::CurvedRepairReport report = repairAndCheck(mesh);
  EXPECT_EQ(report.invalidAfter, 0);
  EXPECT_GE(report.straightenedElements, 1);
  EXPECT_EQ(report.straightenedEdges, 0); // no boundary (fixed) mid-node was moved
  EXPECT_LT((mesh.points[m13] - Vector3d(0.5, 0, 0.5)).norm(), 1e-15);
}
