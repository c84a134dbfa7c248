// The three checks (overlap, node-face distance, edge distance) and the exactness of the first.
#include "EdgeDistanceCheck.h"
#include "FrontFixtures.h"
#include "NodeFaceDistanceCheck.h"
#include "OverlapCheck.h"
#include "SyntheticSurfaces.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace afm;
using namespace afm::testing;
using Eigen::Vector3d;

namespace
{
int nodeAt(const MeshState& state, const Vector3d& p)
{
  for (int i = 0; i < static_cast<int>(state.points.size()); ++i)
    if (state.points[i] == p)
      return i;
  return -1;
}

// The front face holding the directed edge a->b.
Face faceWith(const MeshState& state, int a, int b)
{
  std::vector<int> faces;
  state.front.facesWithDirectedEdge(a, b, faces);
  return state.front.face(faces.at(0));
}
} // namespace

TEST(OverlapCheck, AcceptsInsideRejectsOutsideAndCrossing)
{
  auto state = stateWithFront(subdividedCube(2, 2.0));
  const int a = nodeAt(*state, Vector3d(0, 0, 0)), b = nodeAt(*state, Vector3d(1, 0, 0));
  const Face f = faceWith(*state, a, b); // on the cube's boundary, outward
  auto tetOn = [&](const Vector3d& apex)
  {
    const int id = state->addPoint(apex);
    return Tet{ f[1], f[0], f[2], id };
  };
  const Face& g = f;
  const Vector3d centre = (state->points[g[0]] + state->points[g[1]] + state->points[g[2]]) / 3.0;
  const Vector3d inward = -(state->points[g[1]] - state->points[g[0]])
                             .cross(state->points[g[2]] - state->points[g[0]])
                             .normalized();
  EXPECT_TRUE(passesOverlapCheck(*state, tetOn(centre + 0.5 * inward)));
  // Through the opposite side of the cube.
  EXPECT_FALSE(passesOverlapCheck(*state, tetOn(centre + 2.5 * inward)));
  // Touching the opposite side exactly (the apex on a front face) is a conflict too.
  const Vector3d opposite = centre + 2.0 * inward;
  EXPECT_FALSE(passesOverlapCheck(*state, tetOn(opposite)));
  // An apex that leaves the cube sideways through a neighbouring face.
  EXPECT_FALSE(passesOverlapCheck(
    *state, tetOn(centre + 0.5 * inward + Vector3d(0, 0, 0) - 3.0 * Vector3d::UnitX())));
}

TEST(OverlapCheck, RejectsAFrontNodeInsideTheNewTetrahedron)
{
  // A candidate tetrahedron on a face of a cube, and a small cavity shell around its centroid:
  // no front face crosses the tetrahedron's faces, but the cavity's nodes are inside it.
  const SurfaceTriangulation cube = subdividedCube(1, 4.0);
  auto probe = stateWithFront(cube);
  const int a = nodeAt(*probe, Vector3d(0, 0, 0)), b = nodeAt(*probe, Vector3d(4, 0, 0));
  const Face f = faceWith(*probe, a, b);
  const auto& P = probe->points;
  const Vector3d centre = (P[f[0]] + P[f[1]] + P[f[2]]) / 3.0;
  const Vector3d inward = -(P[f[1]] - P[f[0]]).cross(P[f[2]] - P[f[0]]).normalized();
  const Vector3d apex = centre + 2.0 * inward;
  const Vector3d tetCentroid = (P[f[0]] + P[f[1]] + P[f[2]] + apex) / 4.0;

  SurfaceTriangulation s = cube;
  const SurfaceTriangulation cavity = reversed(icosphere(0, 0.05, tetCentroid));
  const int offset = static_cast<int>(s.points.size());
  s.points.insert(s.points.end(), cavity.points.begin(), cavity.points.end());
  for (auto t : cavity.triangles)
    s.triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
  auto state = stateWithFront(s);
  const int id = state->addPoint(apex);
  EXPECT_FALSE(passesOverlapCheck(*state, Tet{ f[1], f[0], f[2], id }));
  // Without the cavity the same tetrahedron is fine.
  const int probeId = probe->addPoint(apex);
  EXPECT_TRUE(passesOverlapCheck(*probe, Tet{ f[1], f[0], f[2], probeId }));
}

TEST(OverlapCheck, ClosingTetrahedronMustNotSwallowACavity)
{
  // A four-face front (a tetrahedral pocket) around a small cavity shell: the local-finishing
  // tetrahedron consumes all four faces and creates none, yet it would cover the cavity.
  SurfaceTriangulation s;
  s.points = { Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(0, 0, 1) };
  s.triangles = { { 1, 2, 3 }, { 0, 3, 2 }, { 0, 1, 3 }, { 0, 2, 1 } };
  const SurfaceTriangulation cavity = reversed(icosphere(0, 0.02, Vector3d(0.2, 0.2, 0.2)));
  s.points.insert(s.points.end(), cavity.points.begin(), cavity.points.end());
  for (auto t : cavity.triangles)
    s.triangles.push_back({ t[0] + 4, t[1] + 4, t[2] + 4 });
  auto state = stateWithFront(s);
  EXPECT_FALSE(passesOverlapCheck(*state, Tet{ 0, 1, 2, 3 }));
  auto empty = stateWithFront(SurfaceTriangulation{
    std::vector<Vector3d>(s.points.begin(), s.points.begin() + 4),
    std::vector<std::array<int, 3>>(s.triangles.begin(), s.triangles.begin() + 4) });
  EXPECT_TRUE(passesOverlapCheck(*empty, Tet{ 0, 1, 2, 3 }));
}

TEST(OverlapCheck, ExactForAnApexOneUlpBeyondAFrontFace)
{
  // A flat front face at z = 1 above the base; an apex exactly on it conflicts, one ulp below
  // it does not.
  auto state = stateWithFront(subdividedCube(1, 1.0));
  const int a = nodeAt(*state, Vector3d(0, 0, 0)), b = nodeAt(*state, Vector3d(1, 0, 0));
  const Face f = faceWith(*state, a, b); // z = 0 face or y = 0 face
  const Vector3d n =
    (state->points[f[1]] - state->points[f[0]]).cross(state->points[f[2]] - state->points[f[0]]);
  const int axis = std::abs(n.z()) > 0.5 ? 2 : 1;
  Vector3d onOpposite(0.3, 0.3, 0.3);
  onOpposite[axis] = 1.0;
  const int on = state->addPoint(onOpposite);
  EXPECT_FALSE(passesOverlapCheck(*state, Tet{ f[1], f[0], f[2], on }));
  Vector3d below = onOpposite;
  below[axis] = std::nextafter(1.0, 0.0);
  const int justBelow = state->addPoint(below);
  EXPECT_TRUE(passesOverlapCheck(*state, Tet{ f[1], f[0], f[2], justBelow }));
}

TEST(NodeFaceDistanceCheck, RejectsNodesCloseToTheFront)
{
  auto state = stateWithFront(subdividedCube(2, 2.0));
  EXPECT_TRUE(passesNodeFaceDistanceCheck(*state, Vector3d(1, 1, 1), 0.9));
  EXPECT_FALSE(passesNodeFaceDistanceCheck(*state, Vector3d(1, 1, 0.2), 0.3));
  EXPECT_TRUE(passesNodeFaceDistanceCheck(*state, Vector3d(1, 1, 0.2), 0.1));
  EXPECT_TRUE(passesNodeFaceDistanceCheck(*state, Vector3d(1, 1, 0.2), 0.0)); // relaxed away
}

TEST(EdgeDistanceCheck, RejectsNewEdgesPassingCloseToFrontEdges)
{
  auto state = stateWithFront(subdividedCube(2, 2.0));
  const int u = state->addPoint(Vector3d(0.5, 0.5, 0.1));
  const int v = state->addPoint(Vector3d(1.5, 0.5, 0.1));
  // Runs 0.1 above the front edges of the bottom face that cross x = 1.
  EXPECT_FALSE(passesEdgeDistanceCheck(*state, u, v, 0.2));
  EXPECT_TRUE(passesEdgeDistanceCheck(*state, u, v, 0.05));
  const int w = state->addPoint(Vector3d(0.5, 0.5, 1.0));
  const int x = state->addPoint(Vector3d(1.5, 1.5, 1.0));
  EXPECT_TRUE(passesEdgeDistanceCheck(*state, w, x, 0.5));
}
