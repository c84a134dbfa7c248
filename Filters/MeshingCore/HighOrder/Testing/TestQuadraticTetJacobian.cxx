#include "QuadraticTetJacobian.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

using afm::QuadraticTetNodes;
using Eigen::Vector3d;

namespace
{

const int kEdges[6][2] = { { 0, 1 }, { 1, 2 }, { 2, 0 }, { 0, 3 }, { 1, 3 }, { 2, 3 } };

QuadraticTetNodes straight(const Vector3d& a,
                           const Vector3d& b,
                           const Vector3d& c,
                           const Vector3d& d)
{
  QuadraticTetNodes x{ a, b, c, d };
  for (int e = 0; e < 6; ++e)
    x[4 + e] = 0.5 * (x[kEdges[e][0]] + x[kEdges[e][1]]);
  return x;
}

// Independent det J: the derivatives of the VTK quadratic shape functions (as in meshcheck.py).
double bruteDetJ(const QuadraticTetNodes& x, double r, double s, double t)
{
  const double u = 1 - r - s - t;
  const double g[10][3] = { { 1 - 4 * u, 1 - 4 * u, 1 - 4 * u },
                            { 4 * r - 1, 0, 0 },
                            { 0, 4 * s - 1, 0 },
                            { 0, 0, 4 * t - 1 },
                            { 4 * (u - r), -4 * r, -4 * r },
                            { 4 * s, 4 * r, 0 },
                            { -4 * s, 4 * (u - s), -4 * s },
                            { -4 * t, -4 * t, 4 * (u - t) },
                            { 4 * t, 0, 4 * r },
                            { 0, 4 * t, 4 * s } };
  Eigen::Matrix3d j = Eigen::Matrix3d::Zero();
  for (int i = 0; i < 10; ++i)
    for (int k = 0; k < 3; ++k)
      j.col(k) += g[i][k] * x[i];
  return j.determinant();
}

// Minimum of det J over the barycentric lattice with n intervals per edge.
double sampledMin(const QuadraticTetNodes& x, int n)
{
  double m = 1e300;
  for (int a = 0; a <= n; ++a)
    for (int b = 0; a + b <= n; ++b)
      for (int c = 0; a + b + c <= n; ++c)
        m = std::min(m, bruteDetJ(x, double(a) / n, double(b) / n, double(c) / n));
  return m;
}

// Near-exact minimum: the lattice minimum refined by zooming grid searches around it.
double zoomedMin(const QuadraticTetNodes& x)
{
  const int n = 40;
  double best = 1e300, br = 0, bs = 0, bt = 0;
  for (int a = 0; a <= n; ++a)
    for (int b = 0; a + b <= n; ++b)
      for (int c = 0; a + b + c <= n; ++c)
      {
        const double v = bruteDetJ(x, double(a) / n, double(b) / n, double(c) / n);
        if (v < best)
          best = v, br = double(a) / n, bs = double(b) / n, bt = double(c) / n;
      }
  for (double h = 1.0 / n; h > 1e-9; h *= 0.5)
  {
    const double cr = br, cs = bs, ct = bt;
    for (int i = -2; i <= 2; ++i)
      for (int j = -2; j <= 2; ++j)
        for (int k = -2; k <= 2; ++k)
        {
          const double r = cr + i * h / 2, s = cs + j * h / 2, t = ct + k * h / 2;
          if (r < 0 || s < 0 || t < 0 || r + s + t > 1)
            continue;
          const double v = bruteDetJ(x, r, s, t);
          if (v < best)
            best = v, br = r, bs = s, bt = t;
        }
  }
  return best;
}

// Reference right tet with five mid-nodes pushed (found by a random search): det J > 0.2 at the
// ten nodes and the centroid, but -0.063 near barycentrics (0.17, 0.125, 0.58, 0.125), strictly
// inside. One pushed mid-node cannot do this: det J is then affine in the barycentrics.
QuadraticTetNodes interiorInversion()
{
  return { Vector3d(0, 0, 0),           Vector3d(1, 0, 0),           Vector3d(0, 1, 0),
           Vector3d(0, 0, 1),           Vector3d(0.54, -0.1, -0.27), Vector3d(0.5, 0.5, 0),
           Vector3d(0.37, 0.57, -0.02), Vector3d(0.09, 0.17, 0.5),   Vector3d(0.13, -0.26, 0.33),
           Vector3d(0.55, 0.16, 0.12) };
}

} // namespace

TEST(QuadraticTetJacobian, StraightTetsHaveConstantDetJ)
{
  const Vector3d a(0.1, 0.2, 0.3), b(1.3, 0.1, 0.2), c(0.4, 1.1, -0.2), d(0.3, 0.5, 0.9);
  const QuadraticTetNodes x = straight(a, b, c, d);
  const double sixV = (b - a).dot((c - a).cross(d - a));
  ASSERT_GT(sixV, 0);
  for (double coefficient : afm::detJBezierCoefficients(x))
    EXPECT_NEAR(coefficient, sixV, 1e-12);
  EXPECT_NEAR(afm::minDetJLowerBound(x), sixV, 1e-12);
  EXPECT_TRUE(afm::isValidEverywhere(x));
  EXPECT_FALSE(afm::isValidEverywhere(straight(b, a, c, d))); // inverted
  EXPECT_LT(afm::minDetJLowerBound(straight(b, a, c, d)), 0);
  const double expected =
    std::sqrt(2.0) * sixV / ((b - a).norm() * (c - a).norm() * (d - a).norm());
  EXPECT_NEAR(afm::scaledJacobian(x), expected, 1e-12);
  // The regular tetrahedron scores 1.
  const QuadraticTetNodes regular =
    straight(Vector3d(1, -1, -1), Vector3d(1, 1, 1), Vector3d(-1, 1, -1), Vector3d(-1, -1, 1));
  EXPECT_NEAR(afm::scaledJacobian(regular), 1.0, 1e-12);
}

namespace
{
// scaledJacobian as it was written before its sample points were evaluated in one vectorized
// loop: the column forms of the Bernstein control points, each point's columns, norms, cross and
// dot through Eigen, the minimum in lattice order. The repair's meshes depend on every bit.
std::array<std::array<Vector3d, 4>, 3> eigenColumnForms(const QuadraticTetNodes& x)
{
  const int node[4][4] = { { 0, 4, 6, 7 }, { 4, 1, 5, 8 }, { 6, 5, 2, 9 }, { 7, 8, 9, 3 } };
  std::array<std::array<Vector3d, 4>, 4> control;
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      control[i][j] = i == j ? x[i] : Vector3d(2.0 * x[node[i][j]] - 0.5 * (x[i] + x[j]));
  std::array<std::array<Vector3d, 4>, 3> f;
  for (int k = 0; k < 3; ++k)
    for (int m = 0; m < 4; ++m)
      f[k][m] = 2.0 * (control[m][k + 1] - control[m][0]);
  return f;
}

double eigenScaledJacobian(const QuadraticTetNodes& x, int n)
{
  const auto f = eigenColumnForms(x);
  double worst = std::numeric_limits<double>::infinity();
  for (int a = 0; a <= n; ++a)
    for (int b = 0; a + b <= n; ++b)
      for (int c = 0; a + b + c <= n; ++c)
      {
        const double l[4] = {
          double(n - a - b - c) / n, double(a) / n, double(b) / n, double(c) / n
        };
        Vector3d col[3];
        for (int k = 0; k < 3; ++k)
          col[k] = l[0] * f[k][0] + l[1] * f[k][1] + l[2] * f[k][2] + l[3] * f[k][3];
        const double norms = col[0].norm() * col[1].norm() * col[2].norm();
        const double value = norms > 0 ? col[0].dot(col[1].cross(col[2])) / norms : 0.0;
        worst = std::min(worst, value);
      }
  return worst * std::sqrt(2.0);
}

// detJBezierCoefficients as it was written before its determinants were vectorized: each bin the
// mean of det(f0[i], f1[j], f2[k]) over its ordered triples, summed in the order (j, k, i).
std::array<double, 20> eigenBezierCoefficients(const QuadraticTetNodes& x)
{
  const auto f = eigenColumnForms(x);
  auto binOf = [](int i, int j, int k)
  {
    std::array<int, 4> a{ 0, 0, 0, 0 };
    ++a[i];
    ++a[j];
    ++a[k];
    for (int b = 0;; ++b)
      if (afm::bezierMultiIndex(b) == a)
        return b;
  };
  std::array<double, 20> c{};
  std::array<int, 20> count{};
  for (int j = 0; j < 4; ++j)
    for (int k = 0; k < 4; ++k)
    {
      const Vector3d cross = f[1][j].cross(f[2][k]);
      for (int i = 0; i < 4; ++i)
      {
        c[binOf(i, j, k)] += f[0][i].dot(cross);
        ++count[binOf(i, j, k)];
      }
    }
  for (int b = 0; b < 20; ++b)
    c[b] *= 1.0 / count[b];
  return c;
}
} // namespace

TEST(QuadraticTetJacobian, ScaledJacobianAndCoefficientsAreTheEigenFormulasBitForBit)
{
  // Curved, inverted, flat and badly scaled elements, lattices of 1 to 20 intervals (the cached
  // ones and beyond), a vanishing column (all nodes at one point) included; the Bezier
  // coefficients of det J of the same elements.
  std::mt19937_64 random(99);
  std::uniform_real_distribution<double> unit(-1, 1);
  for (int trial = 0; trial < 3000; ++trial)
  {
    const double scale = std::pow(10.0, 3 * unit(random));
    QuadraticTetNodes x = straight(scale * Vector3d(unit(random), unit(random), unit(random)),
                                   scale * Vector3d(unit(random), unit(random), unit(random)),
                                   scale * Vector3d(unit(random), unit(random), unit(random)),
                                   scale * Vector3d(unit(random), unit(random), unit(random)));
    const double bend = trial % 3 == 0 ? 0.0 : 0.3 * unit(random);
    for (int m = 4; m < 10; ++m)
      x[m] += bend * scale * Vector3d(unit(random), unit(random), unit(random));
    if (trial == 0)
      x.fill(Vector3d(1, 2, 3));
    const int n = 1 + trial % 20;
    const double expected = eigenScaledJacobian(x, n), actual = afm::scaledJacobian(x, n);
    ASSERT_EQ(std::memcmp(&expected, &actual, sizeof(double)), 0)
      << trial << " n " << n << ": " << expected << " vs " << actual;
    const std::array<double, 20> coefficients = afm::detJBezierCoefficients(x),
                                 reference = eigenBezierCoefficients(x);
    ASSERT_EQ(std::memcmp(coefficients.data(), reference.data(), sizeof(coefficients)), 0) << trial;
  }
}

TEST(QuadraticTetJacobian, BezierCoefficientsReproduceDetJ)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.3, 0.3), w(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial)
  {
    QuadraticTetNodes x =
      straight(Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(0, 0, 1));
    for (auto& p : x)
      p += Vector3d(u(rng), u(rng), u(rng));
    const std::array<double, 20> c = afm::detJBezierCoefficients(x);
    for (int sample = 0; sample < 10; ++sample)
    {
      double l[4] = { w(rng), w(rng), w(rng), w(rng) };
      const double sum = l[0] + l[1] + l[2] + l[3];
      for (double& v : l)
        v /= sum;
      double bernstein = 0.0;
      for (int i = 0; i < 20; ++i)
      {
        const std::array<int, 4> a = afm::bezierMultiIndex(i);
        double term = 6.0 * c[i];
        for (int m = 0; m < 4; ++m)
          term *= std::pow(l[m], a[m]) / std::tgamma(a[m] + 1.0);
        bernstein += term;
      }
      const double brute = bruteDetJ(x, l[1], l[2], l[3]);
      EXPECT_NEAR(bernstein, brute, 1e-12);
      EXPECT_NEAR(afm::quadraticTetDetJ(x, l[1], l[2], l[3]), brute, 1e-12);
    }
  }
}

TEST(QuadraticTetJacobian, OneMovedMidNodeGivesAffineDetJ)
{
  // det(J0 + d g^T) = det J0 (1 + g^T J0^-1 d) with g linear: the coefficients are the linear
  // interpolation of the corner values and the minimum sits at a corner.
  QuadraticTetNodes x =
    straight(Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(0, 0, 1));
  x[8] += Vector3d(-0.2, 0.35, 0.1);
  const std::array<double, 20> c = afm::detJBezierCoefficients(x);
  const double corner[4] = {
    bruteDetJ(x, 0, 0, 0), bruteDetJ(x, 1, 0, 0), bruteDetJ(x, 0, 1, 0), bruteDetJ(x, 0, 0, 1)
  };
  for (int i = 0; i < 20; ++i)
  {
    const std::array<int, 4> a = afm::bezierMultiIndex(i);
    EXPECT_NEAR(
      c[i], (a[0] * corner[0] + a[1] * corner[1] + a[2] * corner[2] + a[3] * corner[3]) / 3, 1e-12);
  }
  EXPECT_NEAR(afm::minDetJLowerBound(x), *std::min_element(corner, corner + 4), 1e-12);
}

TEST(QuadraticTetJacobian, InversionOnlyInsideIsCaught)
{
  const QuadraticTetNodes x = interiorInversion();
  // Positive at the ten nodes and the centroid: what node sampling (and meshcheck) sees.
  const double nodes[11][3] = { { 0, 0, 0 },     { 1, 0, 0 },         { 0, 1, 0 },
                                { 0, 0, 1 },     { 0.5, 0, 0 },       { 0.5, 0.5, 0 },
                                { 0, 0.5, 0 },   { 0, 0, 0.5 },       { 0.5, 0, 0.5 },
                                { 0, 0.5, 0.5 }, { 0.25, 0.25, 0.25 } };
  for (const auto& p : nodes)
    EXPECT_GT(bruteDetJ(x, p[0], p[1], p[2]), 0.2);
  const double inside = bruteDetJ(x, 0.125, 0.5833333333333334, 0.125);
  EXPECT_LT(inside, -0.06);
  EXPECT_FALSE(afm::isValidEverywhere(x));
  const afm::DetJBounds b = afm::detJBounds(x);
  EXPECT_TRUE(b.certified);
  EXPECT_LE(b.lower, inside);
  EXPECT_LE(b.upper, 0.0); // a point with det J <= 0 was found by subdivision
  EXPECT_LT(afm::minDetJLowerBound(x), 0.0);
  EXPECT_LT(afm::scaledJacobian(x), 0.0); // the default lattice (9 per edge) sees it
}

TEST(QuadraticTetJacobian, AgreesWithDenseSamplingOnRandomCurvedTets)
{
  std::mt19937 rng(2013);
  std::uniform_real_distribution<double> u(-1.0, 1.0), amplitude(0.0, 0.35);
  int conclusiveValid = 0, conclusiveInvalid = 0;
  for (int trial = 0; trial < 400; ++trial)
  {
    QuadraticTetNodes x;
    do
    {
      x = straight(Vector3d(u(rng), u(rng), u(rng)),
                   Vector3d(u(rng), u(rng), u(rng)),
                   Vector3d(u(rng), u(rng), u(rng)),
                   Vector3d(u(rng), u(rng), u(rng)));
    } while ((x[1] - x[0]).dot((x[2] - x[0]).cross(x[3] - x[0])) < 0.3);
    const double a = amplitude(rng);
    for (int k = 4; k < 10; ++k)
      x[k] += a * Vector3d(u(rng), u(rng), u(rng));
    const double sampled = sampledMin(x, 24);
    const afm::DetJBounds b = afm::detJBounds(x);
    EXPECT_LE(b.lower, sampled + 1e-12);
    EXPECT_GE(b.upper, b.lower);
    const bool valid = afm::isValidEverywhere(x);
    if (sampled < 0) // a point with det J < 0: conclusive
    {
      ++conclusiveInvalid;
      EXPECT_FALSE(valid) << trial;
      EXPECT_TRUE(b.certified);
      EXPECT_LT(afm::minDetJLowerBound(x), 0.0);
    }
    // Between lattice points a cubic can dip by a fraction of its range; with this margin the
    // sample proves positivity for these bounded shapes.
    else if (sampled > 0.05)
    {
      ++conclusiveValid;
      EXPECT_TRUE(valid) << trial;
      EXPECT_GT(afm::minDetJLowerBound(x), 0.0);
    }
  }
  EXPECT_GT(conclusiveValid, 50);
  EXPECT_GT(conclusiveInvalid, 50);
}

TEST(QuadraticTetJacobian, NearDegenerateCases)
{
  // A straight sliver of relative volume 1e-6 is valid, one flat to rounding is not.
  const Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_TRUE(afm::isValidEverywhere(straight(a, b, c, Vector3d(0.3, 0.3, 1e-6))));
  EXPECT_FALSE(afm::isValidEverywhere(straight(a, b, c, Vector3d(0.3, 0.3, 1e-17))));
  EXPECT_FALSE(afm::isValidEverywhere(straight(a, b, c, Vector3d(0.3, 0.3, 0))));

  // Scale the interior inversion's mid-node pushes to the threshold where min det J = 0 (found
  // by bisection on the independent, zoomed sampling); just below it the element is valid and
  // certified only by subdivision, just above it is not.
  const QuadraticTetNodes base =
    straight(Vector3d(0, 0, 0), Vector3d(1, 0, 0), Vector3d(0, 1, 0), Vector3d(0, 0, 1));
  const QuadraticTetNodes pushed = interiorInversion();
  auto scaled = [&](double s)
  {
    QuadraticTetNodes x = base;
    for (int k = 4; k < 10; ++k)
      x[k] = base[k] + s * (pushed[k] - base[k]);
    return x;
  };
  double lo = 0.0, hi = 1.0; // zoomedMin > 0 at lo, < 0 at hi
  for (int i = 0; i < 40; ++i)
  {
    const double mid = 0.5 * (lo + hi);
    (zoomedMin(scaled(mid)) > 0 ? lo : hi) = mid;
  }
  const QuadraticTetNodes below = scaled(lo * (1 - 1e-3)), above = scaled(hi * (1 + 1e-3));
  EXPECT_GT(zoomedMin(below), 0.0);
  EXPECT_LT(zoomedMin(above), 0.0);
  const afm::DetJBounds bounds = afm::detJBounds(below);
  EXPECT_TRUE(bounds.certified);
  EXPECT_GT(bounds.lower, 0.0);
  EXPECT_GT(bounds.subTetsVisited, 1); // the root coefficients alone are inconclusive
  EXPECT_LE(bounds.lower, zoomedMin(below));
  EXPECT_TRUE(afm::isValidEverywhere(below));
  EXPECT_FALSE(afm::isValidEverywhere(above));
}
