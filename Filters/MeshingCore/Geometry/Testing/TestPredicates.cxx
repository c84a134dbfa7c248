#include "ExactArithmetic.h"
#include "Predicates.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using afm::orient2d;
using afm::orient2dExact;
using afm::orient3d;
using afm::orient3dExact;
using Eigen::Vector2d;
using Eigen::Vector3d;

TEST(Expansion, SumsAndProductsAreExact)
{
  // 1e16 + 1 - 1e16 loses the 1 in doubles; expansions keep it.
  const afm::Expansion big(1e16), one(1.0);
  EXPECT_EQ(((big + one) - big).sign(), 1);
  EXPECT_DOUBLE_EQ(((big + one) - big).estimate(), 1.0);
  // (1 + 2^-52)^2 - 1 - 2^-51 = 2^-104 exactly.
  const double x = 1.0 + std::ldexp(1.0, -52);
  const afm::Expansion square = afm::Expansion(x) * afm::Expansion(x);
  const afm::Expansion rest = square - afm::Expansion(1.0) - afm::Expansion(std::ldexp(1.0, -51));
  EXPECT_EQ(rest.estimate(), std::ldexp(1.0, -104));
  EXPECT_EQ((afm::Expansion(3.0) - afm::Expansion(3.0)).sign(), 0);
  EXPECT_EQ(afm::Expansion::difference(0.1, 0.3).sign(), -1);
}

TEST(Orient2d, SimpleSigns)
{
  EXPECT_EQ(orient2d(Vector2d(0, 0), Vector2d(1, 0), Vector2d(0, 1)), 1);
  EXPECT_EQ(orient2d(Vector2d(0, 0), Vector2d(0, 1), Vector2d(1, 0)), -1);
  EXPECT_EQ(orient2d(Vector2d(0, 0), Vector2d(1, 1), Vector2d(3, 3)), 0);
}

TEST(Orient2d, OneUlpPerturbationsNearALine)
{
  // a = (0.5 + i u, 0.5 + j u), b = (12,12), c = (24,24): the exact determinant is 12 u (j - i).
  const double u = std::ldexp(1.0, -53);
  int naiveWrong = 0;
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j)
    {
      const Vector2d a(0.5 + i * u, 0.5 + j * u), b(12, 12), c(24, 24);
      const int expected = (j > i) - (j < i);
      ASSERT_EQ(orient2d(a, b, c), expected) << i << " " << j;
      ASSERT_EQ(orient2dExact(a, b, c), expected);
      const double naive = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
      naiveWrong += ((naive > 0) - (naive < 0)) != expected;
    }
  EXPECT_GT(naiveWrong, 0) << "the test should contain cases plain doubles get wrong";
}

TEST(Orient3d, SignConventionAndPermutations)
{
  const Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0), d(0, 0, 1);
  EXPECT_EQ(orient3d(a, b, c, d), 1); // positive VTK tetrahedron
  EXPECT_EQ(orient3d(b, a, c, d), -1);
  EXPECT_EQ(orient3d(a, c, d, b), 1); // even permutation
  EXPECT_EQ(orient3d(a, b, c, Vector3d(0.3, 0.4, 0)), 0);
}

TEST(Orient3d, OneUlpOffThePlane)
{
  // Plane x + y + z = 3 through integer points; d = (0.5 + k u, 0.5, 2) is k ulps off it.
  const Vector3d a(1, 1, 1), b(2, 0, 1), c(1, 2, 0);
  const double u = std::ldexp(1.0, -53);
  const int planeSign = orient3d(a, b, c, Vector3d(2, 2, 2)); // a point with x+y+z > 3
  ASSERT_NE(planeSign, 0);
  for (int k = -8; k <= 8; ++k)
  {
    const Vector3d d(0.5 + k * u, 0.5, 2.0);
    const int expected = planeSign * ((k > 0) - (k < 0));
    EXPECT_EQ(orient3d(a, b, c, d), expected) << k;
    EXPECT_EQ(orient3dExact(a, b, c, d), expected) << k;
  }
}

TEST(Orient3d, AgreesWithExactOnNearlyCoplanarRandomPoints)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  int zeros = 0;
  for (int trial = 0; trial < 20000; ++trial)
  {
    const Vector3d a(uniform(rng), uniform(rng), uniform(rng));
    const Vector3d b(uniform(rng), uniform(rng), uniform(rng));
    const Vector3d c(uniform(rng), uniform(rng), uniform(rng));
    const double s = uniform(rng), t = uniform(rng);
    Vector3d d = a + s * (b - a) + t * (c - a); // on the plane up to rounding
    if (trial % 3 == 1)
      d.x() = std::nextafter(d.x(), 10.0);
    const int filtered = orient3d(a, b, c, d);
    ASSERT_EQ(filtered, orient3dExact(a, b, c, d));
    // Swapping two points flips the sign exactly, also near degeneracy.
    ASSERT_EQ(orient3d(b, a, c, d), -filtered);
    ASSERT_EQ(orient3d(a, b, d, c), -filtered);
    zeros += filtered == 0;
  }
  // Exactly-coplanar points: a lattice plane.
  EXPECT_EQ(
    orient3d(Vector3d(0, 0, 0), Vector3d(1e-300, 0, 0), Vector3d(0, 1e300, 0), Vector3d(7, 5, 0)),
    0);
  (void)zeros;
}
