#include "Predicates2D.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace afm
{
namespace
{
// Error-free transformations (Dekker, Knuth): the rounded result plus the exact rounding error.
void twoSum(double a, double b, double& sum, double& err)
{
  sum = a + b;
  const double bVirtual = sum - a;
  const double aVirtual = sum - bVirtual;
  err = (a - aVirtual) + (b - bVirtual);
}

void twoProduct(double a, double b, double& prod, double& err)
{
  prod = a * b;
  err = std::fma(a, b, -prod);
}

// Sign of the exact sum of the terms (Shewchuk's grow-expansion: adds each term to a
// non-overlapping expansion; the sign is that of its largest nonzero component).
template<std::size_t N>
double exactSumSign(const std::array<double, N>& terms)
{
  std::array<double, N> expansion{};
  std::size_t length = 0;
  for (double term : terms)
  {
    double q = term;
    std::size_t kept = 0;
    for (std::size_t i = 0; i < length; ++i)
    {
      double sum, err;
      twoSum(q, expansion[i], sum, err);
      q = sum;
      if (err != 0.0)
        expansion[kept++] = err;
    }
    expansion[kept++] = q;
    length = kept;
  }
  for (std::size_t i = length; i-- > 0;)
    if (expansion[i] != 0.0)
      return expansion[i] > 0.0 ? 1.0 : -1.0;
  return 0.0;
}
} // namespace

double orient2dDeterminant(const Eigen::Vector2d& a,
                           const Eigen::Vector2d& b,
                           const Eigen::Vector2d& c)
{
  const double detLeft = (a.x() - c.x()) * (b.y() - c.y());
  const double detRight = (a.y() - c.y()) * (b.x() - c.x());
  const double det = detLeft - detRight;
  // Shewchuk's error bound for the floating-point evaluation above.
  const double errBound = 3.3306690738754716e-16 * (std::abs(detLeft) + std::abs(detRight));
  if (std::abs(det) > errBound)
    return det;

  // Exact: expand into products of the input coordinates, each split into value and error.
  const double products[6][2] = { { a.x(), b.y() },  { -a.x(), c.y() }, { -c.x(), b.y() },
                                  { -a.y(), b.x() }, { a.y(), c.x() },  { c.y(), b.x() } };
  std::array<double, 12> terms{};
  for (int i = 0; i < 6; ++i)
    twoProduct(products[i][0], products[i][1], terms[2 * i], terms[2 * i + 1]);
  // The c.x*c.y terms of the full expansion cancel exactly, so they are omitted.
  const double sign = exactSumSign(terms);
  // Keep the magnitude meaningful for callers that compare areas, with the exact sign.
  const double magnitude = std::max(std::abs(det), 1e-300);
  return sign * magnitude;
}

double incircle(const Eigen::Vector2d& a,
                const Eigen::Vector2d& b,
                const Eigen::Vector2d& c,
                const Eigen::Vector2d& d)
{
  const double adx = a.x() - d.x(), ady = a.y() - d.y();
  const double bdx = b.x() - d.x(), bdy = b.y() - d.y();
  const double cdx = c.x() - d.x(), cdy = c.y() - d.y();
  const double alift = adx * adx + ady * ady;
  const double blift = bdx * bdx + bdy * bdy;
  const double clift = cdx * cdx + cdy * cdy;
  return alift * (bdx * cdy - bdy * cdx) + blift * (cdx * ady - cdy * adx) +
         clift * (adx * bdy - ady * bdx);
}

} // namespace afm
