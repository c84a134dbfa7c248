// orient2dDeterminant must give the exact sign where plain floating point fails.
#include "Predicates2D.h"

#include <gtest/gtest.h>

namespace afm
{
namespace
{
int sign(double x)
{
  return x > 0 ? 1 : (x < 0 ? -1 : 0);
}

TEST(Predicates2D, Orient2dIsExactNearCollinearPoints)
{
  // Shewchuk's classic: points near the line y = x, a few ulps apart, against (12, 12), (24, 24).
  const double ulp = std::ldexp(1.0, -53);
  const Eigen::Vector2d b(12, 12), c(24, 24);
  int naiveWrong = 0;
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j)
    {
      const Eigen::Vector2d a(0.5 + i * ulp, 0.5 + j * ulp);
      // Exactly: orient2dDeterminant = (ax - 24)(-12) - (ay - 24)(-12) = 12 (ay - ax), the sign of
      // j - i.
      const int exact = sign(static_cast<double>(j - i));
      EXPECT_EQ(sign(orient2dDeterminant(a, b, c)), exact) << i << " " << j;
      const double naive = (a.x() - c.x()) * (b.y() - c.y()) - (a.y() - c.y()) * (b.x() - c.x());
      naiveWrong += sign(naive) != exact ? 1 : 0;
    }
  // The test is only meaningful if plain evaluation really fails here.
  EXPECT_GT(naiveWrong, 0);
}

TEST(Predicates2D, Orient2dSignsAndMagnitude)
{
  EXPECT_DOUBLE_EQ(orient2dDeterminant({ 0, 0 }, { 1, 0 }, { 0, 1 }), 1.0);
  EXPECT_DOUBLE_EQ(orient2dDeterminant({ 0, 0 }, { 0, 1 }, { 1, 0 }), -1.0);
  EXPECT_EQ(orient2dDeterminant({ 0, 0 }, { 1, 1 }, { 2, 2 }), 0.0);
}

TEST(Predicates2D, Incircle)
{
  const Eigen::Vector2d a(0, 0), b(1, 0), c(0, 1);
  EXPECT_GT(incircle(a, b, c, { 0.5, 0.5 }), 0);
  EXPECT_LT(incircle(a, b, c, { 2, 2 }), 0);
  EXPECT_NEAR(incircle(a, b, c, { 1, 1 }), 0, 1e-15);
}

} // namespace
} // namespace afm
