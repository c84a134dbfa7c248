#include "MeshValidation.h"
#include "SyntheticSurfaces.h"

#include <gtest/gtest.h>

#include <chrono>
#include <iostream>

using namespace afm;
using namespace afm::testing;

namespace
{
struct Outcome
{
  TetrahedralizeResult result;
  MeshReport report;
};

Outcome meshAndCheck(const std::string& name,
                     const SurfaceTriangulation& surface,
                     TetrahedralizeOptions options = {})
{
  const auto start = std::chrono::steady_clock::now();
  Outcome outcome{ tetrahedralize(surface, options), {} };
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  outcome.report = checkMesh(surface, outcome.result);
  std::cout << "[" << name << "] " << outcome.result.message << "; " << outcome.report.summary()
            << "; " << seconds << " s (" << outcome.report.tets / std::max(seconds, 1e-9)
            << " tets/s)" << std::endl;
  EXPECT_EQ(outcome.result.status, TetrahedralizeResult::Status::Success) << outcome.result.message;
  EXPECT_TRUE(outcome.report.valid()) << outcome.report.summary();
  EXPECT_EQ(outcome.result.tets.size(), outcome.result.tetOperator.size());
  EXPECT_TRUE(outcome.result.remainingFront.empty());
  for (size_t i = 0; i < surface.points.size(); ++i)
    EXPECT_EQ(outcome.result.points[i], surface.points[i]);
  return outcome;
}

int count(const Outcome& o, Operator op)
{
  return o.report.operatorCounts[static_cast<int>(op)];
}
} // namespace

TEST(Surfaces, SubdividedCube)
{
  const auto o = meshAndCheck("cube", subdividedCube(4));
  EXPECT_GT(o.report.meanQuality, 0.5);
}

TEST(Surfaces, Icosphere)
{
  const auto o = meshAndCheck("icosphere", icosphere(3));
  EXPECT_GT(o.report.meanQuality, 0.5);
}

TEST(Surfaces, Torus)
{
  // The ring must be cut for the region to become simply connected: splitting does it here.
  const auto o = meshAndCheck("torus", torus(2.0, 0.7, 32, 12));
  EXPECT_GT(count(o, Operator::Splitting), 0);
}

TEST(Surfaces, BoxWithOneHole)
{
  meshAndCheck("box-1-hole", boxWithHoles(1));
}

TEST(Surfaces, BoxWithThreeHoles)
{
  const auto o = meshAndCheck("box-3-holes", boxWithHoles(3));
  EXPECT_GT(count(o, Operator::Splitting), 0);
}

TEST(Surfaces, HollowSphere)
{
  const auto o = meshAndCheck("hollow-sphere", hollowSphere(2));
  EXPECT_NEAR(o.report.volume, 4.0 / 3.0 * M_PI * (1 - 0.125), 0.2);
}

TEST(Surfaces, CubeWithTinyCavity)
{
  // Sizes differ by 50x between the shells; the cavity must stay empty.
  SurfaceTriangulation s = subdividedCube(4);
  const SurfaceTriangulation cavity = reversed(icosphere(1, 0.02, Eigen::Vector3d(0.5, 0.5, 0.5)));
  const int offset = static_cast<int>(s.points.size());
  s.points.insert(s.points.end(), cavity.points.begin(), cavity.points.end());
  for (auto t : cavity.triangles)
    s.triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
  meshAndCheck("cube-tiny-cavity", s);
}

TEST(Surfaces, SchonhardtPrism)
{
  const auto o = meshAndCheck("schonhardt", twistedPrism(30));
  EXPECT_EQ(count(o, Operator::Octahedral), 8);
  EXPECT_EQ(o.result.points.size(), 7u);
}

TEST(Surfaces, TwistedOctahedron)
{
  const auto o =
    meshAndCheck("twisted-octahedron", twistedPrism(40, 0.8, Eigen::Vector3d(0.1, -0.05, 0)));
  EXPECT_EQ(count(o, Operator::Octahedral), 8);
}

TEST(Surfaces, TwistedSquarePrismNeedsASteinerPoint)
{
  // The four-sided analogue of Schonhardt's polyhedron: no corner tetrahedron fits and it is no
  // octahedron, so the front closes only through the Steiner-point recovery.
  const auto o =
    meshAndCheck("twisted-square-prism", twistedPrism(10, 1.0, Eigen::Vector3d::Zero(), 4));
  EXPECT_EQ(count(o, Operator::Recovery), 12); // one tetrahedron per face around one node
  EXPECT_EQ(o.result.points.size(), 9u);
}

TEST(Surfaces, ThinPlate)
{
  meshAndCheck("thin-plate", thinPlate());
}

TEST(Surfaces, PoorTriangles)
{
  meshAndCheck("poor-triangles", cubeWithPoorTriangles());
}
