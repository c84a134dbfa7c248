// Interior node removal on a face triangulation: a fan that swaps and smoothing cannot undo.
#include "ConstrainedDelaunay2D.h"
#include "EdgeSwap2D.h"
#include "NodeRemoval2D.h"
#include "SizeFunction.h"
#include "SurfaceMetric.h"
#include "TestSurfaces.h"

#include <gtest/gtest.h>

namespace afm::test
{
namespace
{

using V2 = Eigen::Vector2d;

double worstQuality(const FaceTriangulation& mesh, int& alive, double& area)
{
  double worst = 1;
  alive = 0;
  area = 0;
  for (int t = 0; t < mesh.tri.triangleCount(); ++t)
    if (mesh.tri.triangle(t).alive)
    {
      ++alive;
      area += 0.5 * mesh.tri.orientation(t);
      EXPECT_GT(mesh.tri.orientation(t), 0);
      if (!mesh.collapsed(t))
        worst = std::min(worst, mesh.quality(t));
    }
  return worst;
}

} // namespace

// A narrow face tapering to a point (as the corner faces of fillets in occt__bug33398.step, 0.4
// wide and 2 long), parametrized on the unit square with its tip a degenerate edge u = 1, and
// meshed as a fan from one interior node: the triangles to the far boundary nodes are needles
// and caps that edge swaps cannot undo, since the triangle on the degenerate edge is never
// swapped. Without the node, the boundary nodes make a strip.
class TaperedPatch : public ParametricSurface
{
public:
  Eigen::Vector3d point(double u, double v) const override
  {
    return { 2 * u, 0.2 * (1 - u) * (2 * v - 1), 0 };
  }
  SurfaceDerivatives derivatives(double u, double v) const override
  {
    return { Eigen::Vector3d(2, -0.2 * (2 * v - 1), 0), Eigen::Vector3d(0, 0.4 * (1 - u), 0) };
  }
  double uMin() const override { return 0; }
  double uMax() const override { return 1; }
  double vMin() const override { return 0; }
  double vMax() const override { return 1; }
};

TEST(NodeRemoval2D, FanInANarrowTaperingFaceBecomesAStrip)
{
  // Counter-clockwise: v = 0 (ids 0..7), the tip u = 1 (three copies of id 8), v = 1, u = 0.
  std::vector<V2> uv;
  std::vector<int> ids;
  for (int i = 0; i < 8; ++i)
  {
    uv.emplace_back(i / 8.0, 0.0);
    ids.push_back(i);
  }
  for (double v : { 0.0, 0.5, 1.0 })
  {
    uv.emplace_back(1.0, v);
    ids.push_back(8);
  }
  for (int i = 7; i >= 0; --i)
  {
    uv.emplace_back(i / 8.0, 1.0);
    ids.push_back(16 - i);
  }
  uv.emplace_back(0.0, 0.5);
  ids.push_back(17);
  const int n = static_cast<int>(uv.size());
  std::vector<std::array<int, 2>> segments;
  for (int i = 0; i < n; ++i)
    segments.push_back({ i, (i + 1) % n });

  TaperedPatch patch;
  UniformSizeField size(0.25);
  const SurfaceMetric metric(patch, size);
  FaceTriangulation mesh;
  mesh.surface = &patch;
  std::string message;
  ASSERT_TRUE(buildConstrainedDelaunay(uv, segments, mesh.tri, message)) << message;
  for (int v = 0; v < mesh.tri.pointCount(); ++v)
  {
    const bool input = v >= 3; // after the bounding triangle
    mesh.xyz.push_back(input ? metric.point(mesh.tri.point(v)) : Eigen::Vector3d::Zero());
    mesh.key.push_back(input ? ids[static_cast<std::size_t>(v - 3)] : -1 - v);
    mesh.movable.push_back(false);
    mesh.sharedKey.push_back(false);
  }
  mesh.markSharedKeys();
  // One interior node whose cavity is the whole face: the fan.
  const V2 p(0.4, 0.5);
  int start = 0;
  while (!mesh.tri.triangle(start).alive)
    ++start;
  const int containing = mesh.tri.locate(p, start, 1000);
  ASSERT_GE(containing, 0);
  Triangulation2D::Insertion insertion;
  ASSERT_TRUE(mesh.tri.insert(
    p, containing, [](int) { return true; }, insertion));
  mesh.registerVertex(insertion.vertex, metric);
  swapEdgesForQuality(mesh);

  int before = 0, after = 0;
  double areaBefore = 0, areaAfter = 0;
  const double worstBefore = worstQuality(mesh, before, areaBefore);
  ASSERT_LT(worstBefore, 0.3);
  EXPECT_EQ(removeInteriorNodesForQuality(mesh, 0.3), 1);
  const double worstAfter = worstQuality(mesh, after, areaAfter);
  EXPECT_EQ(after, n - 2); // boundary nodes only (two triangles on the tip, collapsed)
  EXPECT_NEAR(areaAfter, areaBefore, 1e-12);
  EXPECT_GT(worstAfter, worstBefore + 0.1);
  mesh.countKeyEdges();
  for (int t = 0; t < mesh.tri.triangleCount(); ++t)
  {
    const Triangulation2D::Triangle& tr = mesh.tri.triangle(t);
    if (tr.alive && !mesh.collapsed(t))
    {
      EXPECT_FALSE(mesh.tangled(tr.v[0], tr.v[1], tr.v[2]));
    }
  }
  // Off: nothing changes.
  EXPECT_EQ(removeInteriorNodesForQuality(mesh, 0), 0);
}

} // namespace afm::test
