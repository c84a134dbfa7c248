// Curve discretization, size fields, triangle quality and mid-side nodes.
#include "CurveDiscretizer.h"
#include "MidsideNode.h"
#include "SizeFunction.h"
#include "TestSurfaces.h"
#include "TriangleQuality.h"

#include <gtest/gtest.h>

#include <random>
#include <utility>
#include <vector>

namespace afm
{
namespace
{
std::vector<double> spacings(const CurveDiscretization& d)
{
  std::vector<double> result;
  for (std::size_t i = 1; i < d.points.size(); ++i)
    result.push_back((d.points[i] - d.points[i - 1]).norm());
  return result;
}

TEST(CurveDiscretizer, StraightLineUniformSize)
{
  UniformSizeField size(0.1);
  const auto line = [](double t) { return Eigen::Vector3d(2 * t, 0, 0); };
  const CurveDiscretization d = discretizeCurve(line, 0.0, 0.5, size);
  ASSERT_EQ(d.parameters.size(), 11u);
  EXPECT_EQ(d.parameters.front(), 0.0);
  EXPECT_EQ(d.parameters.back(), 0.5);
  for (double s : spacings(d))
    EXPECT_NEAR(s, 0.1, 1e-9);
}

TEST(CurveDiscretizer, CircleByArcLengthUnderNonUniformParameter)
{
  // A circle traversed with angle t^2 * 2 pi: nodes must still be equally spaced on the circle.
  UniformSizeField size(0.2);
  const auto circle = [](double t)
  {
    const double a = 2 * M_PI * t * t;
    return Eigen::Vector3d(std::cos(a), std::sin(a), 0);
  };
  CurveDiscretizationOptions options;
  options.minSegments = 3;
  const CurveDiscretization d = discretizeCurve(circle, 0.0, 1.0, size, options);
  const int n = static_cast<int>(d.parameters.size()) - 1;
  EXPECT_EQ(n, static_cast<int>(std::lround(2 * M_PI / 0.2)));
  const double chord = 2 * std::sin(M_PI / n);
  for (double s : spacings(d))
    EXPECT_NEAR(s, chord, 2e-3 * chord);
}

TEST(CurveDiscretizer, ShortAndDegenerateCurvesGiveOneSegment)
{
  UniformSizeField size(1.0);
  const auto shortLine = [](double t) { return Eigen::Vector3d(1e-3 * t, 0, 0); };
  EXPECT_EQ(discretizeCurve(shortLine, 0.0, 1.0, size).parameters.size(), 2u);
  const auto point = [](double) { return Eigen::Vector3d(1, 2, 3); };
  const CurveDiscretization d = discretizeCurve(point, 0.0, 1.0, size);
  ASSERT_EQ(d.parameters.size(), 2u);
  EXPECT_EQ(d.points[0], d.points[1]);
}

TEST(CurveDiscretizer, SpacingFollowsAGradedField)
{
  SizeParameters parameters;
  parameters.elementSize = 0.5;
  parameters.growthRate = 1.2;
  GradedSizeField size(parameters);
  size.addSizeSource(Eigen::Vector3d(0, 0, 0), 0.02);
  const auto line = [](double t) { return Eigen::Vector3d(t, 0, 0); };
  const CurveDiscretization d = discretizeCurve(line, 0.0, 5.0, size);
  const std::vector<double> s = spacings(d);
  EXPECT_NEAR(s.front(), 0.02, 0.01);
  EXPECT_NEAR(s.back(), 0.5, 0.05);
  for (std::size_t i = 1; i < s.size(); ++i)
  {
    EXPECT_LT(s[i] / s[i - 1], 1.3) << i;
    EXPECT_GT(s[i] / s[i - 1], 0.95) << i;
  }
  // Each segment within 25% of the size at its midpoint.
  for (std::size_t i = 1; i < d.points.size(); ++i)
  {
    const double h = size.size(0.5 * (d.points[i] + d.points[i - 1]));
    EXPECT_NEAR(s[i - 1] / h, 1.0, 0.25) << i;
  }
}

TEST(SizeFunction, ManySourcesGiveTheBruteForceMinimum)
{
  // Sources arrive between queries, as the surface mesher adds them: every query must see all
  // of them (indexed in blocks or still in the tail).
  SizeParameters parameters;
  parameters.elementSize = 10;
  parameters.minElementSize = 0.01;
  parameters.growthRate = 1.3;
  GradedSizeField size(parameters);
  std::vector<std::pair<Eigen::Vector3d, double>> added;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < 5000; ++i)
  {
    const Eigen::Vector3d x(100 * unit(random), 100 * unit(random), 10 * unit(random));
    const double h = 0.01 + 5 * unit(random) * unit(random);
    size.addSizeSource(x, h);
    added.push_back({ x, h });
    if (i % 37 == 0)
    {
      const Eigen::Vector3d q(100 * unit(random), 100 * unit(random), 10 * unit(random));
      double expected = parameters.elementSize;
      for (const auto& [p, hp] : added)
        expected = std::min(expected, hp + 0.3 * (q - p).norm());
      EXPECT_DOUBLE_EQ(size.size(q), std::max(expected, 0.01)) << i;
    }
  }
}

TEST(CurveDiscretizer, EveryLoopGetsAtLeastThreeNodes)
{
  // Edges: 0 a closed circle, 1 and 2 two half circles, 3 a seam, 4 a pole, 5 a plain line
  // (both ends on one spot: a closed edge written with two vertices), 6 and 7 the two edges
  // of a lens face, 8 a line bounding a face with a pole (a sector of a cone whose arc is 8).
  std::vector<EdgeLoopRole> edges(9);
  edges[0].endsMeet = true;
  edges[4].collapsed = true;
  edges[5].endsMeet = true;
  const std::vector<std::vector<int>> loops{
    { 0 },          // a disc bounded by one closed edge
    { 1, 2 },       // a disc bounded by two half circles
    { 0, 3, 4, 3 }, // a cone: circle, seam up, apex, seam down
    { 5 },          // a face bounded by one edge whose ends coincide
    { 6, 7 },       // a lens
    { 8, 4 },       // one edge and a pole
  };
  const std::vector<int> segments = minimumEdgeSegments(edges, loops);
  ASSERT_EQ(segments.size(), edges.size());
  EXPECT_EQ(segments[0], 3);
  EXPECT_EQ(segments[4], 1) << "a pole is never subdivided";
  EXPECT_EQ(segments[5], 3);
  EXPECT_EQ(segments[3], 1) << "the cone's loop already has six nodes";
  for (const std::vector<int>& loop : loops)
  {
    int nodes = 0;
    for (int e : loop)
      nodes +=
        edges[static_cast<std::size_t>(e)].collapsed ? 1 : segments[static_cast<std::size_t>(e)];
    EXPECT_GE(nodes, 3);
  }
  EXPECT_GE(segments[1], 2);
  EXPECT_GE(segments[2], 2);
  EXPECT_GE(segments[8], 2);
  // A loop of collapsed edges only (no curve to subdivide) is left alone; bad indices ignored.
  EXPECT_EQ(minimumEdgeSegments({ EdgeLoopRole{ true, false } }, { { 0, 0 }, { -1, 7 } }),
            std::vector<int>{ 1 });
}

TEST(SizeFunction, CurvatureGrowthAndBounds)
{
  SizeParameters parameters;
  parameters.elementSize = 1.0;
  parameters.minElementSize = 0.05;
  parameters.curvatureElements = 20;
  parameters.growthRate = 1.25;
  GradedSizeField size(parameters);
  test::Sphere sphere(0.5);
  size.addSurfaceCurvature(sphere, 0, 2 * M_PI, -M_PI / 2, M_PI / 2, 24);
  // On the sphere: h <= 2 pi rho / N (rho = 0.5), up to the growth between samples.
  const double limit = 2 * M_PI * 0.5 / 20;
  for (int i = 0; i < 50; ++i)
  {
    const double u = 0.37 * i, v = -1.5 + 3.0 * i / 49;
    const double h = size.size(sphere.point(u, v));
    EXPECT_LE(h, 1.15 * limit) << u << " " << v;
    EXPECT_GE(h, parameters.minElementSize);
  }
  // Far away the size grows back to elementSize, never faster than the growth rate allows.
  EXPECT_DOUBLE_EQ(size.size(Eigen::Vector3d(20, 0, 0)), 1.0);
  for (int i = 0; i < 100; ++i)
  {
    const Eigen::Vector3d x(0.01 * i, 0.3, 0.1), y(0.01 * (i + 1), 0.3, 0.1);
    EXPECT_LE(std::abs(size.size(x) - size.size(y)), 0.25 * 0.01 + 1e-12);
  }
  // A curvature demand below minElementSize is clamped.
  GradedSizeField tight(parameters);
  tight.addCurvatureSample(Eigen::Vector3d::Zero(), 1000.0);
  EXPECT_DOUBLE_EQ(tight.size(Eigen::Vector3d::Zero()), 0.05);
}

TEST(SizeFunction, LongThinTubeIsSampledAlongItsLength)
{
  // A tube of radius 1 and length 500 (a pipe, a long fillet): 24 samples along its length are
  // 21 apart, so between them the size grew to 3.5 times what the curvature asks for, coarser
  // than a third of the circumference, and the seam's edge got segments no face mesh can use.
  SizeParameters parameters;
  parameters.elementSize = 100.0;
  parameters.minElementSize = 0.01;
  parameters.curvatureElements = 12;
  parameters.growthRate = 1.3;
  GradedSizeField size(parameters);
  test::Cylinder tube(1.0);
  size.addSurfaceCurvature(tube, 0, 2 * M_PI, 0, 500, 24);
  const double curvatureSize = 2 * M_PI / 12;
  double worst = 0;
  for (int i = 0; i <= 1000; ++i)
    worst = std::max(worst, size.size(tube.point(0.3, 0.5 * i)));
  EXPECT_LE(worst, 1.5 * curvatureSize);
  EXPECT_LE(size.sourceCount(), 40000u);
}

TEST(SizeFunction, CurvatureOffMeansElementSize)
{
  SizeParameters parameters;
  parameters.elementSize = 0.3;
  GradedSizeField size(parameters);
  test::Sphere sphere(0.1);
  size.addSurfaceCurvature(sphere, 0, 2 * M_PI, -M_PI / 2, M_PI / 2);
  EXPECT_EQ(size.sourceCount(), 0u);
  EXPECT_DOUBLE_EQ(size.size(Eigen::Vector3d::Zero()), 0.3);
}

TEST(ParametricSurface, CurvatureByFiniteDifferences)
{
  test::Sphere sphere(2.0);
  EXPECT_NEAR(sphere.maxAbsCurvature(0.3, 0.4), 0.5, 1e-4);
  test::Cylinder cylinder(0.25);
  EXPECT_NEAR(cylinder.maxAbsCurvature(1.0, 0.0), 4.0, 1e-3);
  test::Torus torus(2.0, 0.5);
  EXPECT_NEAR(torus.maxAbsCurvature(0.0, 0.0), 2.0, 1e-3);
  test::Plane plane;
  EXPECT_NEAR(plane.maxAbsCurvature(0.1, 0.2), 0.0, 1e-9);
}

TEST(TriangleQuality, KnownTriangles)
{
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0.5, std::sqrt(3.0) / 2, 0);
  EXPECT_NEAR(triangleRadiusRatio(a, b, c), 1.0, 1e-12);
  EXPECT_NEAR(minimumAngleDegrees(a, b, c), 60.0, 1e-9);
  // Right isosceles: r = (2 - sqrt 2) / 2, R = sqrt 2 / 2.
  const Eigen::Vector3d d(0, 1, 0);
  EXPECT_NEAR(
    triangleRadiusRatio(a, b, d), 2 * (2 - std::sqrt(2.0)) / 2 / (std::sqrt(2.0) / 2), 1e-12);
  EXPECT_NEAR(minimumAngleDegrees(a, b, d), 45.0, 1e-9);
  EXPECT_EQ(triangleRadiusRatio(a, b, Eigen::Vector3d(2, 0, 0)), 0.0);
  EXPECT_NEAR(minimumAngleDegrees(a, b, Eigen::Vector3d(2, 0, 0)), 0.0, 1e-12);
  EXPECT_EQ(minimumAngleDegrees(a, a, b), 0.0);
}

TEST(MidsideNode, EquidistantPointOnTheSurface)
{
  // On the stretched patch the uv midpoint is far from the 3D midpoint; the node is not.
  test::WarpedPatch patch;
  const Eigen::Vector2d a(0.3, 0.2), b(0.9, 0.5);
  const MidsideNode m = surfaceMidsideNode(patch, a, b);
  const Eigen::Vector3d pa = patch.point(a.x(), a.y()), pb = patch.point(b.x(), b.y());
  EXPECT_NEAR((m.point - pa).norm(), (m.point - pb).norm(), 1e-12);
  EXPECT_LT((patch.point(m.uv.x(), m.uv.y()) - m.point).norm(), 1e-15);
  const Eigen::Vector2d uvMid = 0.5 * (a + b);
  EXPECT_GT((m.uv - uvMid).norm(), 0.05); // the metric matters here
  // The projected node is on the surface, nearer the chord midpoint, and nearly equidistant.
  const MidsideNode p = projectedMidsideNode(patch, a, b);
  EXPECT_LT((patch.point(p.uv.x(), p.uv.y()) - p.point).norm(), 1e-15);
  EXPECT_LE((p.point - 0.5 * (pa + pb)).norm(), (m.point - 0.5 * (pa + pb)).norm());
  EXPECT_NEAR((p.point - pa).norm(), (p.point - pb).norm(), 0.01 * (pa - pb).norm());
  // On a cylinder: on the circle, halfway in angle.
  test::Cylinder cylinder(3.0);
  const MidsideNode c = surfaceMidsideNode(cylinder, { 0.2, 0.0 }, { 1.0, 1.0 });
  EXPECT_NEAR(std::hypot(c.point.x(), c.point.y()), 3.0, 1e-12);
  EXPECT_NEAR(c.uv.x(), 0.6, 1e-9);
}

TEST(MidsideNode, FewSurfaceEvaluations)
{
  // Every face-interior edge gets one: the root finding must not cost the fifty-odd evaluations
  // of a bisection to the last bit, on strongly and mildly non-uniform parametrizations alike.
  struct Counted : test::WarpedPatch
  {
    mutable int points = 0;
    Eigen::Vector3d point(double u, double v) const override
    {
      ++points;
      return test::WarpedPatch::point(u, v);
    }
  } patch;
  for (const auto& [a, b] :
       { std::pair<Eigen::Vector2d, Eigen::Vector2d>{ { 0.3, 0.2 }, { 0.9, 0.5 } },
         { { 0.1, 0.1 }, { 1.2, 0.9 } },
         { { 0.7, 0.3 }, { 0.71, 0.31 } } })
  {
    patch.points = 0;
    const MidsideNode m = surfaceMidsideNode(patch, a, b);
    const Eigen::Vector3d pa = patch.WarpedPatch::point(a.x(), a.y());
    const Eigen::Vector3d pb = patch.WarpedPatch::point(b.x(), b.y());
    EXPECT_NEAR((m.point - pa).norm(), (m.point - pb).norm(), 1e-11 * (pa - pb).norm());
    EXPECT_LE(patch.points, 14);
  }
}

} // namespace
} // namespace afm
