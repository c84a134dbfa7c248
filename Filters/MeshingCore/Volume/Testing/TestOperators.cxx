// Each operator on a front where it applies, with the paper's changes of the front's edge (E),
// face (F) and node (V) counts.
#include "FrontFixtures.h"
#include "Operators.h"
#include "SyntheticSurfaces.h"

#include <gtest/gtest.h>

using namespace afm;
using namespace afm::testing;
using Eigen::Vector3d;

namespace
{
const CheckTolerances strict = checkTolerances(0);
const CheckTolerances relaxed = checkTolerances(checkLevelCount - 1);

void expectDelta(const FrontCounts& before, const FrontCounts& after, int dE, int dF, int dV)
{
  EXPECT_EQ(after.edgeUses - before.edgeUses, dE);
  EXPECT_EQ(after.faces - before.faces, dF);
  EXPECT_EQ(after.nodes - before.nodes, dV);
}

// Regular octahedron: every edge is a wedging edge (c and d are opposite nodes).
SurfaceTriangulation octahedron()
{
  SurfaceTriangulation s;
  s.points = { Vector3d(1, 0, 0),  Vector3d(-1, 0, 0), Vector3d(0, 1, 0),
               Vector3d(0, -1, 0), Vector3d(0, 0, 1),  Vector3d(0, 0, -1) };
  s.triangles = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 },
                  { 2, 0, 5 }, { 1, 2, 5 }, { 3, 1, 5 }, { 0, 3, 5 } };
  return s;
}
} // namespace

TEST(Front, EdgeAnglesAndSurroundingEdges)
{
  auto state = stateWithFront(subdividedCube(1));
  // Every cube edge is convex at 90 degrees; a diagonal of a side is flat at 180.
  int convex = 0, flat = 0;
  for (int f : state->front.liveFaces())
  {
    const Face face = state->front.face(f);
    for (int i = 0; i < 3; ++i)
    {
      const auto edge = frontEdge(*state, face[i], face[(i + 1) % 3]);
      ASSERT_TRUE(edge);
      EXPECT_EQ(edge->leftFace, f);
      EXPECT_EQ(edge->el1.a, edge->b);
      EXPECT_EQ(edge->el1.b, edge->c);
      EXPECT_EQ(edge->er1.a, edge->a);
      EXPECT_EQ(edge->er1.b, edge->d);
      if (std::abs(edge->angle - M_PI / 2) < 1e-12)
        ++convex;
      else if (std::abs(edge->angle - M_PI) < 1e-12)
        ++flat;
    }
  }
  EXPECT_EQ(convex, 24); // 12 edges seen from both faces
  EXPECT_EQ(flat, 12);   // 6 diagonals seen from both faces
  const FrontCounts counts = state->front.counts();
  EXPECT_EQ(counts.faces, 12);
  EXPECT_EQ(counts.edges, 18);
  EXPECT_EQ(counts.nodes, 8);
}

TEST(Front, ReflexEdgeAngle)
{
  // An L-shaped solid of three voxels has one reflex edge of 270 degrees.
  auto state =
    stateWithFront(voxelSolid(2, 2, 1, [](int i, int j, int) { return i == 0 || j == 0; }));
  double largest = 0;
  for (int f : state->front.liveFaces())
  {
    const Face face = state->front.face(f);
    for (int i = 0; i < 3; ++i)
      largest = std::max(largest, frontEdge(*state, face[i], face[(i + 1) % 3])->angle);
  }
  EXPECT_NEAR(largest, 1.5 * M_PI, 1e-12);
}

TEST(Operators, TrimmingRemovesThreeEdgesTwoFacesOneNode)
{
  // Triangular bipyramid: the apexes have three edges each.
  const std::vector<Vector3d> P = { Vector3d(0, 0, 0),
                                    Vector3d(1, 0, 0),
                                    Vector3d(0.5, 0.9, 0),
                                    Vector3d(0.5, 0.3, 0.8),
                                    Vector3d(0.5, 0.3, -0.8) };
  auto state = stateWithFrontOfTets(P, { Tet{ 0, 1, 2, 3 }, Tet{ 1, 0, 2, 4 } });
  const auto edge = frontEdge(*state, 3, 0);
  ASSERT_TRUE(edge);
  EXPECT_FALSE(wedgingMove(*state, *edge));
  const auto move = trimmingMove(*state, *edge);
  ASSERT_TRUE(move);
  const FrontCounts before = state->front.counts();
  ASSERT_TRUE(executeMove(*state, *move, strict, 1.0));
  expectDelta(before, state->front.counts(), -3, -2, -1);
  EXPECT_EQ(state->tetOperator.back(), Operator::Trimming);
}

TEST(Operators, WedgingKeepsTheCounts)
{
  auto state = stateWithFront(octahedron());
  const auto edge = frontEdge(*state, 0, 2);
  ASSERT_TRUE(edge);
  EXPECT_FALSE(trimmingMove(*state, *edge));
  EXPECT_FALSE(splittingMove(*state, *edge));
  const auto move = wedgingMove(*state, *edge);
  ASSERT_TRUE(move);
  const FrontCounts before = state->front.counts();
  ASSERT_TRUE(executeMove(*state, *move, relaxed, 1.0));
  expectDelta(before, state->front.counts(), 0, 0, 0);
  EXPECT_TRUE(state->front.hasEdge(edge->c, edge->d));  // the new edge
  EXPECT_FALSE(state->front.hasEdge(edge->a, edge->b)); // the cut edge
}

TEST(Operators, DiggingAddsThreeEdgesTwoFacesOneNode)
{
  auto state = stateWithFront(subdividedCube(2, 2.0));
  // An edge of the cube (90 degrees), between nodes (0,0,0) and (1,0,0).
  int a = -1, b = -1;
  for (int i = 0; i < static_cast<int>(state->points.size()); ++i)
  {
    if (state->points[i] == Vector3d(0, 0, 0))
      a = i;
    if (state->points[i] == Vector3d(1, 0, 0))
      b = i;
  }
  const auto edge = frontEdge(*state, a, b);
  ASSERT_TRUE(edge);
  EXPECT_NEAR(edge->angle, M_PI / 2, 1e-12);
  std::vector<Move> moves;
  diggingMoves(*state, *edge, 1.0, moves);
  ASSERT_FALSE(moves.empty());
  const Move& best = moves.front();
  EXPECT_TRUE(best.hasNewNode);
  EXPECT_EQ(best.tets.size(), 2u);
  EXPECT_GT(best.quality, 0.5);
  // The key node lies inside the cube, about one size away from the edge's ends.
  EXPECT_TRUE((best.newNode.array() > 0).all() && (best.newNode.array() < 2).all());
  EXPECT_NEAR((best.newNode - state->points[a]).norm(), 1.0, 0.3);
  const FrontCounts before = state->front.counts();
  ASSERT_TRUE(executeMove(*state, best, strict, 1.0));
  expectDelta(before, state->front.counts(), 3, 2, 1);
  EXPECT_EQ(state->tets.size(), 2u);
}

TEST(Operators, SplittingPinchesTheRegionIntoTwoDomains)
{
  // Three tetrahedra fanned around the axis c-d over 180 degrees: T in the middle, Q1 and Q2 on
  // either side. Cutting T with (c,d) already on the front leaves Q1 and Q2 touching along c-d.
  auto at = [](double degrees, double z)
  {
    const double r = degrees * M_PI / 180;
    return Vector3d(std::cos(r), std::sin(r), z);
  };
  const std::vector<Vector3d> P = { at(0, 0.5),        at(60, 0.5),  Vector3d(0, 0, 0),
                                    Vector3d(0, 0, 1), at(-60, 0.5), at(120, 0.5) };
  const int a = 0, b = 1, c = 2, d = 3, e1 = 4, e2 = 5;
  std::vector<Tet> tets = { Tet{ b, a, c, d }, Tet{ a, e1, c, d }, Tet{ e2, b, c, d } };
  for (Tet& t : tets)
    if ((P[t[1]] - P[t[0]]).dot((P[t[2]] - P[t[0]]).cross(P[t[3]] - P[t[0]])) < 0)
      std::swap(t[2], t[3]);
  auto state = stateWithFrontOfTets(P, tets);
  ASSERT_EQ(state->front.faceCount(), 8);
  ASSERT_TRUE(state->front.hasEdge(c, d));
  std::optional<FrontEdge> edge = frontEdge(*state, a, b);
  if (edge->c != c)
  {
    edge = frontEdge(*state, b, a);
  }
  ASSERT_TRUE(edge);
  EXPECT_FALSE(wedgingMove(*state, *edge));
  const auto move = splittingMove(*state, *edge);
  ASSERT_TRUE(move);
  const FrontCounts before = state->front.counts();
  ASSERT_TRUE(executeMove(*state, *move, relaxed, 1.0));
  const FrontCounts after = state->front.counts();
  expectDelta(before, after, 0, 0, 0);
  // The cut edge is gone and the new edge coincides with (c,d): one distinct node pair fewer.
  EXPECT_EQ(after.edges - before.edges, -1);
  std::vector<int> faces;
  state->front.facesWithDirectedEdge(c, d, faces);
  const int forward = static_cast<int>(faces.size());
  state->front.facesWithDirectedEdge(d, c, faces);
  EXPECT_EQ(forward + static_cast<int>(faces.size()), 4); // the pinch: four faces on (c,d)
  // Each remaining domain is a four-face pocket that local finishing closes.
  int finished = 0;
  for (int guard = 0; guard < 4 && state->front.faceCount() > 0; ++guard)
  {
    const Face f = state->front.face(state->front.liveFaces().front());
    const auto pocketEdge = frontEdge(*state, f[0], f[1]);
    const auto finishing = localFinishingMove(*state, *pocketEdge);
    ASSERT_TRUE(finishing);
    ASSERT_TRUE(executeMove(*state, *finishing, relaxed, 1.0));
    ++finished;
  }
  EXPECT_EQ(finished, 2);
  EXPECT_EQ(state->front.faceCount(), 0);
}

TEST(Operators, LocalFinishingClosesAFourFaceSixEdgeDomain)
{
  const std::vector<Vector3d> P = {
    Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(0, 0, 1)
  };
  auto state = stateWithFrontOfTets(P, { Tet{ 0, 1, 2, 3 } });
  const FrontCounts before = state->front.counts();
  EXPECT_EQ(before.faces, 4);
  EXPECT_EQ(before.edges, 6);
  const auto edge = frontEdge(*state, 0, 1);
  ASSERT_TRUE(edge);
  EXPECT_FALSE(trimmingMove(*state, *edge));
  const auto move = localFinishingMove(*state, *edge);
  ASSERT_TRUE(move);
  ASSERT_TRUE(executeMove(*state, *move, strict, 1.0));
  EXPECT_EQ(state->front.faceCount(), 0);
  EXPECT_EQ(state->tetOperator.back(), Operator::LocalFinishing);
}

TEST(Operators, OctahedralMakesEightTetsAroundOneNode)
{
  for (const auto& surface :
       { twistedPrism(30), twistedPrism(40, 0.8, Vector3d(0.1, -0.05, 0)), octahedron() })
  {
    auto state = stateWithFront(surface);
    const size_t points = state->points.size();
    const Face f = state->front.face(0);
    const auto edge = frontEdge(*state, f[0], f[1]);
    ASSERT_TRUE(edge);
    const auto move = octahedralMove(*state, *edge);
    ASSERT_TRUE(move);
    ASSERT_TRUE(executeMove(*state, *move, relaxed, 1.0));
    EXPECT_EQ(state->tets.size(), 8u);
    EXPECT_EQ(state->points.size(), points + 1);
    EXPECT_EQ(state->front.faceCount(), 0);
  }
}

TEST(Operators, SchonhardtPrismHasNoCornerTetrahedron)
{
  // Every corner tetrahedron of the Schonhardt polyhedron is inverted or overlaps: that is why
  // the octahedral operator exists.
  auto state = stateWithFront(twistedPrism(30));
  for (int f : state->front.liveFaces())
  {
    const Face face = state->front.face(f);
    for (int i = 0; i < 3; ++i)
    {
      const auto edge = frontEdge(*state, face[i], face[(i + 1) % 3]);
      for (auto propose : { trimmingMove, wedgingMove, splittingMove, localFinishingMove })
      {
        if (const auto move = propose(*state, *edge))
        {
          EXPECT_FALSE(executeMove(*state, *move, relaxed, 1.0));
        }
      }
    }
  }
  EXPECT_EQ(state->tets.size(), 0u);
}

TEST(Operators, OctahedralRejectsOtherTopologies)
{
  auto state = stateWithFront(subdividedCube(1)); // 12 faces
  const Face f = state->front.face(0);
  EXPECT_FALSE(octahedralMove(*state, *frontEdge(*state, f[0], f[1])));
}
