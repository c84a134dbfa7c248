#include "BatchedRadiusRatios.h"
#include "Quality.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <vector>

using Eigen::Vector3d;

namespace
{
const Vector3d r0(1, 1, 1), r1(1, -1, -1), r2(-1, 1, -1), r3(-1, -1, 1); // regular
}

TEST(Quality, RegularTetrahedron)
{
  // (r0,r1,r2,r3) as listed is negatively oriented; swap two to make it positive.
  EXPECT_LT(afm::tetVolume(r0, r1, r2, r3), 0);
  EXPECT_NEAR(afm::tetVolume(r1, r0, r2, r3), 8.0 / 3.0, 1e-12);
  EXPECT_NEAR(afm::tetRadiusRatio(r1, r0, r2, r3), 1.0, 1e-12);
  EXPECT_EQ(afm::tetRadiusRatio(r0, r1, r2, r3), 0.0); // inverted
  const auto angles = afm::dihedralAngles(r1, r0, r2, r3);
  EXPECT_NEAR(angles.minDegrees, std::acos(1.0 / 3.0) * 180 / M_PI, 1e-9);
  EXPECT_NEAR(angles.maxDegrees, std::acos(1.0 / 3.0) * 180 / M_PI, 1e-9);
}

TEST(Quality, RightCornerAndSliver)
{
  const Vector3d o(0, 0, 0), x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  const double s = afm::tetRadiusRatio(o, x, y, z);
  // r = 1/(3+sqrt3), R = sqrt3/2.
  EXPECT_NEAR(s, 3.0 * (1.0 / (3.0 + std::sqrt(3.0))) / (std::sqrt(3.0) / 2.0), 1e-12);
  const auto angles = afm::dihedralAngles(o, x, y, z);
  EXPECT_NEAR(angles.minDegrees, std::acos(1.0 / std::sqrt(3.0)) * 180 / M_PI, 1e-9);
  EXPECT_NEAR(angles.maxDegrees, 90.0, 1e-9);
  // A sliver: four nearly coplanar points on a square.
  const double sliver = afm::tetRadiusRatio(
    Vector3d(1, 0, 0), Vector3d(0, 0, 0), Vector3d(0, 1, 1e-3), Vector3d(1, 1, 0));
  EXPECT_GT(sliver, 0.0);
  EXPECT_LT(sliver, 0.01);
  EXPECT_EQ(afm::tetRadiusRatio(o, x, y, Vector3d(1, 1, 0)), 0.0); // flat
}

TEST(Quality, TetRadiusRatioOnFaceIsBitwiseTetRadiusRatio)
{
  // Digging ranks its candidates by these values: they must be tetRadiusRatio's, bit for bit,
  // for good, flat, inverted and badly scaled tetrahedra.
  std::mt19937_64 random(20021);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int i = 0; i < 200000; ++i)
  {
    const double scale = std::pow(10.0, 6 * unit(random));
    const Vector3d offset(1e3 * unit(random), 0, 0);
    Vector3d p[4];
    for (Vector3d& q : p)
      q = scale * Vector3d(unit(random), unit(random), unit(random)) + offset;
    if (i % 3 == 0)
      p[3] = p[0] + 1e-9 * (p[1] - p[0]) + 0.5 * (p[2] - p[0]);
    const double expected = afm::tetRadiusRatio(p[0], p[1], p[2], p[3]);
    const double actual = afm::TetRadiusRatioOnFace(p[0], p[1], p[2])(p[3]);
    ASSERT_EQ(std::memcmp(&expected, &actual, sizeof(double)), 0)
      << i << ": " << expected << " vs " << actual;
  }
}

TEST(Quality, TetRadiusRatioOfMovingVertexIsTetRadiusRatio)
{
  // The smoother scores trial positions with it: the same S up to rounding, whichever vertex
  // moves, 0 where the moved tet is inverted, for good, poor and badly scaled tetrahedra.
  std::mt19937_64 random(20023);
  std::uniform_real_distribution<double> unit(-1, 1);
  int inverted = 0;
  for (int i = 0; i < 100000; ++i)
  {
    const double scale = std::pow(10.0, 6 * unit(random));
    const Vector3d offset(1e3 * unit(random), 0, 0);
    std::array<Vector3d, 4> p;
    for (Vector3d& q : p)
      q = scale * Vector3d(unit(random), unit(random), unit(random)) + offset;
    const int k = i % 4;
    const Vector3d q = scale * Vector3d(unit(random), unit(random), unit(random)) + offset;
    const afm::TetRadiusRatioOfMovingVertex s(p, k);
    std::array<Vector3d, 4> moved = p;
    moved[static_cast<std::size_t>(k)] = q;
    const double expected = afm::tetRadiusRatio(moved[0], moved[1], moved[2], moved[3]);
    const double actual = s(q);
    if (expected == 0)
    {
      ++inverted;
      // A nearly flat tet may round to either side; a clearly inverted one is 0.
      if (afm::tetVolume(moved[0], moved[1], moved[2], moved[3]) < -1e-6 * std::pow(scale, 3))
      {
        ASSERT_EQ(actual, 0.0) << i;
      }
    }
    else
      ASSERT_NEAR(actual, expected, 1e-9 + 1e-9 * expected) << i << " k " << k;
  }
  EXPECT_GT(inverted, 30000); // both sides covered
}

TEST(Quality, StarRadiusRatiosAreTetRadiusRatioOfMovingVertexBitForBit)
{
  // The smoother's star evaluation must give the same bits as one tet at a time (the same
  // meshes): stars of 1 to 40 tets (odd sizes leave a last tet outside the pairs), each tet
  // with its own moving vertex, at good, inverted and badly scaled positions.
  std::mt19937_64 random(4711);
  std::uniform_real_distribution<double> unit(-1, 1);
  afm::StarRadiusRatios star;
  std::vector<afm::TetRadiusRatioOfMovingVertex> single;
  std::vector<double> values;
  int zeros = 0, positives = 0;
  for (int trial = 0; trial < 2000; ++trial)
  {
    const std::size_t count = 1 + static_cast<std::size_t>(trial % 40);
    const double scale = std::pow(10.0, 4 * unit(random));
    star.resize(count);
    single.clear();
    for (std::size_t i = 0; i < count; ++i)
    {
      std::array<Vector3d, 4> p;
      for (Vector3d& q : p)
        q = scale * Vector3d(unit(random), unit(random), unit(random));
      const int moving = static_cast<int>((trial + i) % 4);
      star.set(i, p, moving);
      single.emplace_back(p, moving);
    }
    values.assign(count, -1);
    for (int position = 0; position < 5; ++position)
    {
      const Vector3d q = scale * Vector3d(unit(random), unit(random), unit(random));
      star.evaluate(q, values.data());
      for (std::size_t i = 0; i < count; ++i)
      {
        const double expected = single[i](q);
        ASSERT_EQ(std::memcmp(&expected, &values[i], sizeof(double)), 0)
          << trial << " tet " << i << ": " << expected << " vs " << values[i];
        const double alone = star(i, q);
        ASSERT_EQ(std::memcmp(&expected, &alone, sizeof(double)), 0) << trial << " tet " << i;
        (expected > 0 ? positives : zeros) += 1;
      }
    }
  }
  EXPECT_GT(zeros, 10000); // inverted positions covered
  EXPECT_GT(positives, 10000);
}

TEST(Quality, FaceRadiusRatiosAreTetRadiusRatioOnFaceBitForBit)
{
  // Digging scores its key nodes with it: the same bits as one apex at a time, for 1 to 40
  // apexes on good, flat and badly scaled faces, on both sides of the face.
  std::mt19937_64 random(1701);
  std::uniform_real_distribution<double> unit(-1, 1);
  std::vector<Vector3d> apexes;
  std::vector<double> values;
  int zeros = 0, positives = 0;
  for (int trial = 0; trial < 5000; ++trial)
  {
    const double scale = std::pow(10.0, 4 * unit(random));
    std::array<Vector3d, 3> face;
    for (Vector3d& q : face)
      q = scale * Vector3d(unit(random), unit(random), unit(random));
    if (trial % 5 == 0) // nearly flat
      face[2] = face[0] + 1e-7 * (face[1] - face[0]) + 0.5 * (face[1] - face[0]);
    apexes.resize(1 + static_cast<std::size_t>(trial % 40));
    for (Vector3d& q : apexes)
      q = scale * Vector3d(unit(random), unit(random), unit(random));
    values.assign(apexes.size(), -1);
    afm::FaceRadiusRatios(face[0], face[1], face[2])
      .evaluate(apexes.data(), apexes.size(), values.data());
    const afm::TetRadiusRatioOnFace single(face[0], face[1], face[2]);
    for (std::size_t i = 0; i < apexes.size(); ++i)
    {
      const double expected = single(apexes[i]);
      ASSERT_EQ(std::memcmp(&expected, &values[i], sizeof(double)), 0)
        << trial << " apex " << i << ": " << expected << " vs " << values[i];
      (expected > 0 ? positives : zeros) += 1;
    }
  }
  EXPECT_GT(zeros, 20000);
  EXPECT_GT(positives, 20000);
}

namespace
{
// The six dihedral angles each through acos (as dihedralAngles once took them), their extremes.
afm::DihedralRange sixAcosDihedralRange(const Vector3d (&p)[4])
{
  Vector3d normal[4];
  for (int k = 0; k < 4; ++k)
  {
    const Vector3d &u = p[(k + 1) % 4], &v = p[(k + 2) % 4], &w = p[(k + 3) % 4];
    Vector3d n = (v - u).cross(w - u);
    if (n.dot(u - p[k]) < 0)
      n = -n;
    const double len = n.norm();
    normal[k] = len > 0 ? Vector3d(n / len) : Vector3d::Zero();
  }
  afm::DihedralRange range{ 180.0, 0.0 };
  for (int k = 0; k < 4; ++k)
    for (int l = k + 1; l < 4; ++l)
    {
      const double angle = afm::degreesFromCosine(std::clamp(-normal[k].dot(normal[l]), -1.0, 1.0));
      range.minDegrees = std::min(range.minDegrees, angle);
      range.maxDegrees = std::max(range.maxDegrees, angle);
    }
  return range;
}
} // namespace

TEST(Quality, MinDihedralAngleIsBitwiseDihedralAnglesMin)
{
  // The sliver insertion's searches take one acos of the largest cosine, dihedralAngles two of
  // the extreme cosines, instead of six: the same angles bit for bit, for good, flat, inverted
  // and badly scaled tetrahedra.
  std::mt19937_64 random(20022);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int i = 0; i < 200000; ++i)
  {
    const double scale = std::pow(10.0, 6 * unit(random));
    Vector3d p[4];
    for (Vector3d& q : p)
      q = scale * Vector3d(unit(random), unit(random), unit(random));
    if (i % 3 == 0)
      p[3] = p[0] + 1e-9 * (p[1] - p[0]) + 0.5 * (p[2] - p[0]);
    if (i % 7 == 0)
      p[3] = p[2]; // a degenerate face
    const afm::DihedralRange reference = sixAcosDihedralRange(p);
    const afm::DihedralRange range = afm::dihedralAngles(p[0], p[1], p[2], p[3]);
    ASSERT_EQ(std::memcmp(&reference.minDegrees, &range.minDegrees, sizeof(double)), 0) << i;
    ASSERT_EQ(std::memcmp(&reference.maxDegrees, &range.maxDegrees, sizeof(double)), 0) << i;
    const double expected = reference.minDegrees;
    const double actual = afm::minDihedralAngle(p[0], p[1], p[2], p[3]);
    ASSERT_EQ(std::memcmp(&expected, &actual, sizeof(double)), 0)
      << i << ": " << expected << " vs " << actual;
    ASSERT_EQ(afm::degreesFromCosine(afm::maxDihedralCosine(p[0], p[1], p[2], p[3])),
              std::min(180.0, actual));
  }
}

TEST(Quality, DihedralAngleAtEdge)
{
  const Vector3d o(0, 0, 0), x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  EXPECT_NEAR(afm::dihedralAngleAtEdge(o, z, x, y), 90.0, 1e-12);
  EXPECT_NEAR(afm::dihedralAngleAtEdge(o, x, y, z), 90.0, 1e-12);
  // The corner tet's angle at edge xy: between faces (x, y, o) and (x, y, z).
  EXPECT_NEAR(
    afm::dihedralAngleAtEdge(x, y, o, z), std::acos(1.0 / std::sqrt(3.0)) * 180 / M_PI, 1e-12);
  // Eight tets around an axis sum to a full turn; the function ignores which side is which.
  double sum = 0;
  for (int k = 0; k < 8; ++k)
  {
    const double a = k * M_PI / 4, b = (k + 1) * M_PI / 4;
    sum += afm::dihedralAngleAtEdge(
      o, z, Vector3d(std::cos(a), std::sin(a), 0.3), Vector3d(std::cos(b), std::sin(b), -0.2));
  }
  EXPECT_NEAR(sum, 360.0, 1e-9);
  // Agrees with the six angles of a general tet.
  const Vector3d p(0.1, 0.2, 0.05), q(1.3, -0.1, 0.2), r(0.4, 0.9, -0.1), s(0.5, 0.4, 0.8);
  const auto range = afm::dihedralAngles(p, q, r, s);
  const double six[6] = {
    afm::dihedralAngleAtEdge(p, q, r, s), afm::dihedralAngleAtEdge(p, r, q, s),
    afm::dihedralAngleAtEdge(p, s, q, r), afm::dihedralAngleAtEdge(q, r, p, s),
    afm::dihedralAngleAtEdge(q, s, p, r), afm::dihedralAngleAtEdge(r, s, p, q)
  };
  EXPECT_NEAR(*std::min_element(six, six + 6), range.minDegrees, 1e-9);
  EXPECT_NEAR(*std::max_element(six, six + 6), range.maxDegrees, 1e-9);
}

TEST(Quality, QuadraticScaledJacobian)
{
  std::array<Vector3d, 10> nodes{ r1, r0, r2, r3 };
  const int edges[6][2] = { { 0, 1 }, { 1, 2 }, { 2, 0 }, { 0, 3 }, { 1, 3 }, { 2, 3 } };
  for (int e = 0; e < 6; ++e)
    nodes[4 + e] = 0.5 * (nodes[edges[e][0]] + nodes[edges[e][1]]);
  EXPECT_NEAR(afm::quadraticTetScaledJacobian(nodes), 1.0, 1e-12);
  // Push a mid-node across the element: the curved element inverts near that edge.
  std::array<Vector3d, 10> bent = nodes;
  const Vector3d centroid = 0.25 * (r0 + r1 + r2 + r3);
  bent[4] = nodes[4] + 2.5 * (centroid - nodes[4]);
  EXPECT_LT(afm::quadraticTetScaledJacobian(bent), 0.0);
  // A mild curvature keeps it valid but below 1.
  std::array<Vector3d, 10> mild = nodes;
  mild[4] = nodes[4] + 0.1 * (centroid - nodes[4]);
  const double value = afm::quadraticTetScaledJacobian(mild);
  EXPECT_GT(value, 0.0);
  EXPECT_LT(value, 1.0);
}
