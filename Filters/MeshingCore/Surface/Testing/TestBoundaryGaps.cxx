// Gaps across a face between its boundary curves (BoundaryGaps.h): found between a hole and the
// outer boundary, never between curves that meet at a vertex, nor across what is outside the
// face.
#include "BoundaryGaps.h"

#include <Eigen/Geometry>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{

using afm::FaceBoundaryCurve;

// A straight curve from a to b in the plane z = 0 with the face on its left.
FaceBoundaryCurve line(const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b,
                       int segments,
                       int from,
                       int to)
{
  FaceBoundaryCurve c;
  const Eigen::Vector3d left = Eigen::Vector3d::UnitZ().cross(b - a).normalized();
  for (int k = 0; k <= segments; ++k)
    c.points.push_back(a + (b - a) * k / segments);
  c.inward.assign(static_cast<size_t>(segments), left);
  c.ends = { from, to };
  return c;
}

// A circle (a hole: the face outside it) of radius r around `centre`, one closed curve.
FaceBoundaryCurve hole(const Eigen::Vector3d& centre, double r, int segments, int vertex)
{
  FaceBoundaryCurve c;
  for (int k = 0; k <= segments; ++k)
  {
    const double a = 2 * M_PI * k / segments;
    c.points.push_back(centre + r * Eigen::Vector3d(std::cos(a), std::sin(a), 0));
  }
  for (int k = 0; k < segments; ++k)
    c.inward.push_back((0.5 * (c.points[k] + c.points[k + 1]) - centre).normalized());
  c.ends = { vertex, vertex };
  return c;
}

// The 10 x 10 square's four sides (vertices 0-3), counter-clockwise.
std::vector<FaceBoundaryCurve> square()
{
  const Eigen::Vector3d p[4] = { { 0, 0, 0 }, { 10, 0, 0 }, { 10, 10, 0 }, { 0, 10, 0 } };
  std::vector<FaceBoundaryCurve> curves;
  for (int k = 0; k < 4; ++k)
    curves.push_back(line(p[k], p[(k + 1) % 4], 20, k, (k + 1) % 4));
  return curves;
}

double narrowest(const std::vector<afm::BoundaryGap>& gaps)
{
  double w = std::numeric_limits<double>::infinity();
  for (const afm::BoundaryGap& g : gaps)
    w = std::min(w, g.width);
  return w;
}

TEST(BoundaryGaps, HoleBesideTheOuterBoundary)
{
  std::vector<FaceBoundaryCurve> curves = square();
  curves.push_back(hole({ 5, 2.1, 0 }, 2, 64, 4));
  const auto gaps = afm::gapsAcrossFace(curves, [](const Eigen::Vector3d&) { return 1.0; });
  ASSERT_FALSE(gaps.empty());
  EXPECT_NEAR(narrowest(gaps), 0.1, 0.01);
  for (const afm::BoundaryGap& g : gaps)
  {
    // Only around the ligament, on the hole or the bottom side: the corners of the square,
    // where neighbouring sides meet, are no gap.
    EXPECT_LT(std::abs(g.at.x() - 5), 2.5) << g.at.transpose();
    EXPECT_LT(g.at.y(), 1.0) << g.at.transpose();
  }
  // Nothing is looked for beyond the reach.
  EXPECT_TRUE(afm::gapsAcrossFace(curves, [](const Eigen::Vector3d&) { return 0.05; }).empty());
}

TEST(BoundaryGaps, NoGapAcrossWhatIsOutsideTheFace)
{
  // Two parallel curves 0.1 apart, not meeting: a strip of the face between them is a gap; the
  // face on their far sides (a slit between them) is none.
  std::vector<FaceBoundaryCurve> curves;
  curves.push_back(line({ 0, 0, 0 }, { 10, 0, 0 }, 20, 0, 1));     // the face above it (y > 0)
  curves.push_back(line({ 10, 0.1, 0 }, { 0, 0.1, 0 }, 20, 2, 3)); // the face below it
  // As written both face into the strip between them: a gap of 0.1.
  EXPECT_NEAR(
    narrowest(afm::gapsAcrossFace(curves, [](const Eigen::Vector3d&) { return 1.0; })), 0.1, 1e-9);
  // Reversed, the face lies outside the strip on both sides: the strip is a slit, no gap.
  for (FaceBoundaryCurve& c : curves)
    for (Eigen::Vector3d& n : c.inward)
      n = -n;
  EXPECT_TRUE(afm::gapsAcrossFace(curves, [](const Eigen::Vector3d&) { return 1.0; }).empty());
}

TEST(BoundaryGaps, CurvesMeetingAtASharpCornerAreNoGap)
{
  // A wedge of 10 degrees: its two long sides come within 0.2 of each other near the tip, but
  // they meet there (the tip is the surface mesher's zero-angle corner handling, not a gap).
  const double a = 10 * M_PI / 180;
  const Eigen::Vector3d tip(0, 0, 0), bottom(10, 0, 0), top(10 * std::cos(a), 10 * std::sin(a), 0);
  const std::vector<FaceBoundaryCurve> wedge = { line(tip, bottom, 20, 0, 1),
                                                 line(bottom, top, 4, 1, 2),
                                                 line(top, tip, 20, 2, 0) };
  EXPECT_TRUE(afm::gapsAcrossFace(wedge, [](const Eigen::Vector3d&) { return 2.0; }).empty());
}

} // namespace
