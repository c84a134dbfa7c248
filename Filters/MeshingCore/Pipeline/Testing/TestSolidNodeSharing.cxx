// Which solids may share a node (SolidNodeSharing): glued interfaces share, solids touching
// along an edge or overlapping do not.
#include "SolidNodeSharing.h"
#include "SyntheticSurfaces.h"

#include <gtest/gtest.h>

#include <map>
#include <set>
#include <tuple>

using namespace afm;
using namespace afm::testing;

namespace
{
using Triangles = std::vector<std::array<std::int64_t, 3>>;

// Unit cubes at the given offsets with nodes merged by position, as the VTK layer merges them.
struct Assembly
{
  std::vector<Eigen::Vector3d> points;
  std::vector<Triangles> solids;

  std::int64_t node(const Eigen::Vector3d& p)
  {
    const auto key = std::make_tuple(p.x(), p.y(), p.z());
    const auto [it, added] = ids.emplace(key, static_cast<std::int64_t>(points.size()));
    if (added)
    {
      points.push_back(p);
    }
    return it->second;
  }

  void addCube(const Eigen::Vector3d& offset, bool inward = false)
  {
    const SurfaceTriangulation cube = subdividedCube(1);
    Triangles& triangles = solids.emplace_back();
    for (const auto& t : cube.triangles)
    {
      std::array<std::int64_t, 3> ids3;
      for (int k = 0; k < 3; ++k)
      {
        ids3[k] = node(cube.points[t[k]] + offset);
      }
      if (inward)
      {
        std::swap(ids3[1], ids3[2]);
      }
      triangles.push_back(ids3);
    }
  }

  std::map<std::tuple<double, double, double>, std::int64_t> ids;
};

int copiedNodes(const NodeCopies& copies, size_t solid, const Triangles& triangles)
{
  std::set<std::int64_t> nodes;
  for (const auto& t : triangles)
  {
    for (const auto n : t)
    {
      if (copies.copyOf(solid, n) != 0)
      {
        nodes.insert(n);
      }
    }
  }
  return static_cast<int>(nodes.size());
}
} // namespace

TEST(SolidNodeSharing, CubesGluedAlongAFaceShareItsNodes)
{
  Assembly a;
  a.addCube({ 0, 0, 0 });
  a.addCube({ 1, 0, 0 });
  const NodeCopies copies = assignNodeCopies(a.solids, a.points);
  EXPECT_TRUE(copies.contacts.empty());
  EXPECT_EQ(copiedNodes(copies, 1, a.solids[1]), 0);
}

TEST(SolidNodeSharing, AnInwardOrientedNeighbourIsStillGlued)
{
  Assembly a;
  a.addCube({ 0, 0, 0 });
  a.addCube({ 1, 0, 0 }, true);
  const NodeCopies copies = assignNodeCopies(a.solids, a.points);
  EXPECT_TRUE(copies.contacts.empty());
}

TEST(SolidNodeSharing, CubesTouchingAlongAnEdgeGetTheirOwnEdgeNodes)
{
  Assembly a;
  a.addCube({ 0, 0, 0 });
  a.addCube({ 1, 1, 0 });
  const NodeCopies copies = assignNodeCopies(a.solids, a.points);
  ASSERT_EQ(copies.contacts.size(), 1u);
  EXPECT_EQ(copies.contacts[0].splitNodes, 2);
  EXPECT_EQ(copies.contacts[0].sameSideTriangles, 0);
  EXPECT_EQ(copiedNodes(copies, 0, a.solids[0]), 0); // the lower solid keeps copy 0
  EXPECT_EQ(copiedNodes(copies, 1, a.solids[1]), 2);
}

TEST(SolidNodeSharing, CoincidentCubesOverlapAndShareNothing)
{
  Assembly a;
  a.addCube({ 0, 0, 0 });
  a.addCube({ 0, 0, 0 });
  a.addCube({ 1, 0, 0 }); // touches the right face of both
  const NodeCopies copies = assignNodeCopies(a.solids, a.points);
  ASSERT_EQ(copies.contacts.size(), 2u);
  EXPECT_EQ(copies.contacts[0].solidA, 0);
  EXPECT_EQ(copies.contacts[0].solidB, 1);
  EXPECT_EQ(copies.contacts[0].sameSideTriangles, 12);
  EXPECT_EQ(copies.contacts[0].splitNodes, 8);
  // The overlapping cube is joined to nobody; the first and the third stay glued.
  EXPECT_EQ(copies.contacts[1].solidA, 1);
  EXPECT_EQ(copies.contacts[1].solidB, 2);
  EXPECT_EQ(copies.contacts[1].splitNodes, 4);
  EXPECT_EQ(copiedNodes(copies, 1, a.solids[1]), 8);
  EXPECT_EQ(copiedNodes(copies, 2, a.solids[2]), 0);
}
