#include "Predicates2D.h"

#include "Predicates.h"

#include <algorithm>
#include <cmath>

namespace afm
{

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

  // The filter cannot decide: the exact sign from the geometry kernel's orient2d (Predicates.h),
  // with the magnitude kept meaningful for callers that compare areas.
  const double magnitude = std::max(std::abs(det), 1e-300);
  return orient2d(a, b, c) * magnitude;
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
