// Input validation, orientation handling, progress and abort of tetrahedralize().
#include "MeshValidation.h"
#include "SyntheticSurfaces.h"

#include <gtest/gtest.h>

#include <limits>

using namespace afm;
using namespace afm::testing;
using Status = TetrahedralizeResult::Status;

namespace
{
TetrahedralizeResult run(const SurfaceTriangulation& s)
{
  return tetrahedralize(s, TetrahedralizeOptions{});
}

void expectInvalid(const SurfaceTriangulation& s, const std::string& fragment)
{
  const auto result = run(s);
  EXPECT_EQ(result.status, Status::InvalidInput);
  EXPECT_NE(result.message.find(fragment), std::string::npos) << result.message;
  EXPECT_TRUE(result.tets.empty());
}
} // namespace

// One test per kind of invalid input; each asserts InvalidInput and the words that name the
// problem, and that the message names the offending ids.

namespace
{
SurfaceTriangulation joined(SurfaceTriangulation a, const SurfaceTriangulation& b)
{
  const int offset = static_cast<int>(a.points.size());
  a.points.insert(a.points.end(), b.points.begin(), b.points.end());
  for (auto t : b.triangles)
    a.triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
  return a;
}
} // namespace

TEST(InputValidation, OpenSurfaceNamesTheEdge)
{
  SurfaceTriangulation s = subdividedCube(2);
  s.triangles.pop_back();
  expectInvalid(s, "not closed");
  expectInvalid(s, "edge (");
}

TEST(InputValidation, InconsistentOrientation)
{
  SurfaceTriangulation s = subdividedCube(2);
  std::swap(s.triangles[3][1], s.triangles[3][2]);
  expectInvalid(s, "consistently oriented");
  expectInvalid(s, "by triangles 0 and 3");
}

TEST(InputValidation, NonManifoldEdge)
{
  // Two cubes sharing one edge: that edge has four triangles.
  SurfaceTriangulation s = voxelSolid(2, 2, 1, [](int i, int j, int) { return i == j; });
  expectInvalid(s, "edge-manifold");
}

TEST(InputValidation, ThreeTrianglesOnAnEdge)
{
  // Two tetrahedra on the shared face (0,1,2), with that face kept: its edges have three
  // triangles each, every other edge two.
  SurfaceTriangulation s;
  s.points = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, { 0, 0, -1 } };
  s.triangles = { { 0, 2, 1 }, { 0, 1, 3 }, { 1, 2, 3 }, { 2, 0, 3 }, // tet above
                  { 2, 1, 4 }, { 0, 4, 1 }, { 0, 2, 4 } };            // tet below, open at 012
  expectInvalid(s, "not edge-manifold");
  expectInvalid(s, "belongs to 3 triangles");
}

TEST(InputValidation, SelfIntersection)
{
  SurfaceTriangulation s = subdividedCube(1);
  SurfaceTriangulation other =
    icosphere(1, 0.4, Eigen::Vector3d(1.0, 0.5, 0.5)); // pokes through x = 1
  expectInvalid(joined(s, other), "intersects itself");
}

TEST(InputValidation, InterpenetratingCubes)
{
  SurfaceTriangulation second = subdividedCube(2);
  for (auto& p : second.points)
    p += Eigen::Vector3d(0.5, 0.3, 0.2);
  const SurfaceTriangulation s = joined(subdividedCube(2), second);
  expectInvalid(s, "intersects itself");
  expectInvalid(s, "triangles ");
}

TEST(InputValidation, CoincidentShells)
{
  // The same sphere twice with its own copies of the points: duplicated points.
  const SurfaceTriangulation sphere = icosphere(1);
  expectInvalid(joined(sphere, sphere), "duplicates");
  expectInvalid(joined(sphere, sphere), "coincident shells");
  // The same sphere twice on the same points: duplicated triangles.
  SurfaceTriangulation shared = sphere;
  shared.triangles.insert(shared.triangles.end(), sphere.triangles.begin(), sphere.triangles.end());
  expectInvalid(shared, "triangles 0 and 80 are duplicates");
}

TEST(InputValidation, NaNCoordinate)
{
  SurfaceTriangulation nan = subdividedCube(1);
  nan.points[2].y() = std::numeric_limits<double>::quiet_NaN();
  expectInvalid(nan, "non-finite");
  expectInvalid(nan, "point 2 ");
}

TEST(InputValidation, InfiniteCoordinate)
{
  SurfaceTriangulation inf = subdividedCube(1);
  inf.points[5].z() = -std::numeric_limits<double>::infinity();
  expectInvalid(inf, "non-finite");
  expectInvalid(inf, "point 5 ");
}

TEST(InputValidation, DuplicatedPoints)
{
  // Two points with identical coordinates, used by different triangles.
  SurfaceTriangulation duplicated = subdividedCube(1);
  duplicated.points.push_back(duplicated.points[0]);
  duplicated.triangles[0][0] = static_cast<int>(duplicated.points.size()) - 1;
  expectInvalid(duplicated, "duplicates");
  expectInvalid(duplicated, "points 0 and 8");
}

TEST(InputValidation, ZeroAreaTriangle)
{
  // A closed, consistently oriented surface with one triangle of three distinct collinear
  // points: triangle (a,b,c) is split at the midpoint m of its edge (a,b) and (a,b,m) closes it.
  SurfaceTriangulation s = subdividedCube(1);
  const auto t = s.triangles[0];
  s.points.push_back(0.5 * (s.points[t[0]] + s.points[t[1]]));
  const int m = static_cast<int>(s.points.size()) - 1;
  s.triangles[0] = { t[0], m, t[2] };
  s.triangles.push_back({ m, t[1], t[2] });
  s.triangles.push_back({ t[0], t[1], m });
  expectInvalid(s, "zero area");
  expectInvalid(s, "collinear");
  expectInvalid(s, "triangle " + std::to_string(s.triangles.size() - 1));
}

TEST(InputValidation, RepeatedIndex)
{
  SurfaceTriangulation flat = subdividedCube(1);
  flat.triangles.push_back({ 0, 0, 1 });
  expectInvalid(flat, "repeats a point");
  expectInvalid(flat, "triangle 12 (0, 0, 1)");
}

TEST(InputValidation, IndexOutOfRange)
{
  SurfaceTriangulation badIndex = subdividedCube(1);
  badIndex.triangles[0][1] = 99;
  expectInvalid(badIndex, "does not exist");
  expectInvalid(badIndex, "triangle 0 refers to point 99");
  SurfaceTriangulation negative = subdividedCube(1);
  negative.triangles[4][2] = -1;
  expectInvalid(negative, "triangle 4 refers to point -1");
}

TEST(InputValidation, EmptyInput)
{
  expectInvalid(SurfaceTriangulation{}, "empty input");
  SurfaceTriangulation pointsOnly = subdividedCube(1);
  pointsOnly.triangles.clear();
  expectInvalid(pointsOnly, "no triangles");
}

TEST(Orientation, InwardSurfaceIsDetectedAndMeshed)
{
  const SurfaceTriangulation inward = reversed(icosphere(1));
  const auto result = run(inward);
  ASSERT_EQ(result.status, Status::Success) << result.message;
  const MeshReport report = checkMesh(inward, result);
  EXPECT_TRUE(report.valid()) << report.summary();
}

TEST(Orientation, CavityGivenWithOutwardNormalsIsACavity)
{
  const SurfaceTriangulation s = hollowSphere(1, /*cavityOrientedOutward=*/true);
  const auto result = run(s);
  ASSERT_EQ(result.status, Status::Success) << result.message;
  const MeshReport report = checkMesh(hollowSphere(1, false), result);
  EXPECT_TRUE(report.valid()) << report.summary();
  // The tets fill the shell between the spheres, not the cavity.
  EXPECT_LT(report.volume,
            enclosedVolume(icosphere(1, 1.0)) - 0.9 * enclosedVolume(icosphere(1, 0.5)));
}

TEST(Orientation, TwoSeparateSolids)
{
  SurfaceTriangulation s = icosphere(1, 1.0);
  const SurfaceTriangulation other = icosphere(1, 1.0, Eigen::Vector3d(3, 0, 0));
  const int offset = static_cast<int>(s.points.size());
  s.points.insert(s.points.end(), other.points.begin(), other.points.end());
  for (auto t : other.triangles)
    s.triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
  const auto result = run(s);
  ASSERT_EQ(result.status, Status::Success) << result.message;
  EXPECT_TRUE(checkMesh(s, result).valid());
}

TEST(Interface, ProgressIsMonotoneAndEndsAtOne)
{
  std::vector<double> reported;
  TetrahedralizeOptions options;
  options.progress = [&](double f) { reported.push_back(f); };
  const auto result = tetrahedralize(icosphere(3), options);
  ASSERT_EQ(result.status, Status::Success);
  ASSERT_GE(reported.size(), 2u);
  for (size_t i = 1; i < reported.size(); ++i)
    EXPECT_GE(reported[i], reported[i - 1] - 1e-12);
  EXPECT_NEAR(reported.back(), 1.0, 1e-9);
}

TEST(Interface, AbortStopsTheRun)
{
  int polls = 0;
  TetrahedralizeOptions options;
  options.abortRequested = [&]() { return ++polls > 3; };
  const auto result = tetrahedralize(icosphere(3), options);
  EXPECT_EQ(result.status, Status::Aborted);
  EXPECT_GT(polls, 3);
  EXPECT_FALSE(result.remainingFront.empty());
  // What was built before the abort is still a valid partial mesh: positive tets.
  const MeshReport report = checkMesh(icosphere(3), result);
  EXPECT_EQ(report.nonPositive, 0);
  EXPECT_EQ(report.facesSharedByMoreThanTwo, 0);
  // Nothing of the aborted run lingers: the next run equals an uninterrupted one (the sanitizer
  // build runs this with LeakSanitizer, so the aborted run's memory is checked too).
  const auto again = tetrahedralize(icosphere(3), TetrahedralizeOptions());
  const auto uninterrupted = tetrahedralize(icosphere(3), TetrahedralizeOptions());
  ASSERT_EQ(again.status, Status::Success);
  EXPECT_EQ(again.tets, uninterrupted.tets);
  EXPECT_EQ(again.points, uninterrupted.points);
}

TEST(Interface, ElementSizeCapsTheInteriorSize)
{
  const SurfaceTriangulation cube = subdividedCube(8, 8.0); // surface edges of 1
  TetrahedralizeOptions coarse;
  coarse.elementSize = 3.0;
  coarse.growthRate = 1.3;
  TetrahedralizeOptions fine;
  fine.elementSize = 1.0;
  const auto a = tetrahedralize(cube, coarse);
  const auto b = tetrahedralize(cube, fine);
  ASSERT_EQ(a.status, Status::Success);
  ASSERT_EQ(b.status, Status::Success);
  EXPECT_TRUE(checkMesh(cube, a).valid());
  EXPECT_TRUE(checkMesh(cube, b).valid());
  EXPECT_LT(a.tets.size(), b.tets.size()); // growing into the interior makes fewer elements
}

TEST(Interface, TinyHugeAndFarOffModels)
{
  // Exact predicates and size-relative tolerances: the same surface meshes at any scale and far
  // from the origin.
  for (double scale : { 1e-6, 1e6 })
    for (double offset : { 0.0, 1e7 })
    {
      SurfaceTriangulation s = boxWithHoles(1);
      for (auto& p : s.points)
        p = p * scale + Eigen::Vector3d(offset, -offset, 2 * offset);
      const auto result = run(s);
      ASSERT_EQ(result.status, Status::Success) << scale << " " << offset << ": " << result.message;
      const MeshReport report = checkMesh(s, result);
      EXPECT_TRUE(report.valid()) << scale << " " << offset << ": " << report.summary();
      EXPECT_GT(report.meanQuality, 0.6);
    }
}

// Diagnostics go to the message callback, at the levels asked for, and nowhere else.
TEST(Interface, TraceMessagesGoToTheCallbackAtTheirLevel)
{
  std::vector<std::pair<int, std::string>> messages;
  TetrahedralizeOptions options;
  options.message = [&messages](int level, const std::string& text)
  { messages.emplace_back(level, text); };
  const SurfaceTriangulation cube = subdividedCube(2);
  ASSERT_EQ(tetrahedralize(cube, options).status, Status::Success);
  EXPECT_TRUE(messages.empty()); // verbosity 0
  options.verbosity = 1;
  ASSERT_EQ(tetrahedralize(cube, options).status, Status::Success);
  ASSERT_FALSE(messages.empty());
  for (const auto& [level, text] : messages)
  {
    EXPECT_EQ(level, 1);
    EXPECT_EQ(text.rfind("driver: ", 0), 0u) << text;
  }
}
