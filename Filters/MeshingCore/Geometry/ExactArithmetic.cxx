#include "ExactArithmetic.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace afm
{
namespace
{
// Error-free transformations. They rely on IEEE double arithmetic with round-to-nearest-even,
// which is what x86-64 (SSE2) and AArch64 provide.
inline void twoSum(double a, double b, double& sum, double& err)
{
  sum = a + b;
  const double bVirtual = sum - a;
  const double aVirtual = sum - bVirtual;
  err = (a - aVirtual) + (b - bVirtual);
}

inline void fastTwoSum(double a, double b, double& sum, double& err)
{
  sum = a + b;
  err = b - (sum - a);
}

inline void split(double a, double& hi, double& lo)
{
  constexpr double splitter = 134217729.0; // 2^27 + 1
  const double c = splitter * a;
  const double big = c - a;
  hi = c - big;
  lo = a - hi;
}

inline void twoProduct(double a, double b, double& product, double& err)
{
  product = a * b;
  double aHi, aLo, bHi, bLo;
  split(a, aHi, aLo);
  split(b, bHi, bLo);
  const double err1 = product - (aHi * bHi);
  const double err2 = err1 - (aLo * bHi);
  const double err3 = err2 - (aHi * bLo);
  err = (aLo * bLo) - err3;
}

// Shewchuk's FAST-EXPANSION-SUM-ZEROELIM: h = e + f; returns the length of h.
int sumImpl(const double* e, int elen, const double* f, int flen, double* h)
{
  if (elen == 0 || flen == 0)
  {
    const double* src = elen == 0 ? f : e;
    const int n = elen == 0 ? flen : elen;
    std::copy(src, src + n, h);
    return n;
  }
  int ei = 0, fi = 0, hi = 0;
  double enow = e[0], fnow = f[0];
  double q, qNew, hh;
  auto takeSmaller = [&]()
  {
    double v;
    if ((fnow > enow) == (fnow > -enow))
    {
      v = enow;
      ++ei;
      enow = ei < elen ? e[ei] : 0.0;
    }
    else
    {
      v = fnow;
      ++fi;
      fnow = fi < flen ? f[fi] : 0.0;
    }
    return v;
  };
  q = takeSmaller();
  if (ei < elen && fi < flen)
  {
    const double next = takeSmaller();
    fastTwoSum(next, q, qNew, hh);
    q = qNew;
    if (hh != 0.0)
      h[hi++] = hh;
    while (ei < elen && fi < flen)
    {
      const double v = takeSmaller();
      twoSum(q, v, qNew, hh);
      q = qNew;
      if (hh != 0.0)
        h[hi++] = hh;
    }
  }
  for (; ei < elen; ++ei)
  {
    twoSum(q, e[ei], qNew, hh);
    q = qNew;
    if (hh != 0.0)
      h[hi++] = hh;
  }
  for (; fi < flen; ++fi)
  {
    twoSum(q, f[fi], qNew, hh);
    q = qNew;
    if (hh != 0.0)
      h[hi++] = hh;
  }
  if (q != 0.0 || hi == 0)
    h[hi++] = q;
  if (hi == 1 && h[0] == 0.0)
    hi = 0;
  return hi;
}

// Shewchuk's SCALE-EXPANSION-ZEROELIM: h = e * b; returns the length of h.
int scaleImpl(const double* e, int elen, double b, double* h)
{
  if (elen == 0 || b == 0.0)
    return 0;
  int hi = 0;
  double q, hh;
  twoProduct(e[0], b, q, hh);
  if (hh != 0.0)
    h[hi++] = hh;
  for (int i = 1; i < elen; ++i)
  {
    double product1, product0, sum;
    twoProduct(e[i], b, product1, product0);
    twoSum(q, product0, sum, hh);
    if (hh != 0.0)
      h[hi++] = hh;
    fastTwoSum(product1, sum, q, hh);
    if (hh != 0.0)
      h[hi++] = hh;
  }
  if (q != 0.0 || hi == 0)
    h[hi++] = q;
  if (hi == 1 && h[0] == 0.0)
    hi = 0;
  return hi;
}

void requireCapacity(int n)
{
  if (n > Expansion::capacity)
    throw std::length_error("afm::Expansion: result needs more than " +
                            std::to_string(Expansion::capacity) + " components");
}
} // namespace

namespace expansion
{
int difference(double a, double b, double* h)
{
  double x, y;
  twoSum(a, -b, x, y);
  int n = 0;
  if (y != 0.0)
    h[n++] = y;
  if (x != 0.0)
    h[n++] = x;
  return n;
}

int sum(const double* e, int elen, const double* f, int flen, double* h)
{
  return sumImpl(e, elen, f, flen, h);
}

int scale(const double* e, int elen, double b, double* h)
{
  return scaleImpl(e, elen, b, h);
}

int product(const double* e, int elen, const double* f, int flen, double* h, double* scratch)
{
  // Accumulate e * f_i into alternating halves of the scratch space.
  double* term = scratch;
  double* accumulator = scratch + 2 * elen;
  int n = 0;
  for (int i = 0; i < flen; ++i)
  {
    const int termLength = scaleImpl(e, elen, f[i], term);
    n = sumImpl(accumulator, n, term, termLength, h);
    std::copy(h, h + n, accumulator);
  }
  return n;
}

void negate(double* e, int elen)
{
  for (int i = 0; i < elen; ++i)
    e[i] = -e[i];
}

int sign(const double* e, int elen)
{
  if (elen == 0)
    return 0;
  return e[elen - 1] > 0.0 ? 1 : (e[elen - 1] < 0.0 ? -1 : 0);
}
} // namespace expansion

Expansion::Expansion(const Expansion& other)
  : Count(other.Count)
{
  std::copy(other.Components.begin(), other.Components.begin() + Count, Components.begin());
}

Expansion& Expansion::operator=(const Expansion& other)
{
  Count = other.Count;
  std::copy(other.Components.begin(), other.Components.begin() + Count, Components.begin());
  return *this;
}

Expansion::Expansion(double value)
{
  if (value != 0.0)
    Components[Count++] = value;
}

Expansion Expansion::difference(double a, double b)
{
  Expansion result;
  double x, y;
  twoSum(a, -b, x, y);
  if (y != 0.0)
    result.Components[result.Count++] = y;
  if (x != 0.0)
    result.Components[result.Count++] = x;
  return result;
}

Expansion Expansion::operator+(const Expansion& other) const
{
  requireCapacity(Count + other.Count);
  Expansion result;
  result.Count = expansion::sum(
    Components.data(), Count, other.Components.data(), other.Count, result.Components.data());
  return result;
}

Expansion Expansion::negated() const
{
  Expansion result = *this;
  for (int i = 0; i < Count; ++i)
    result.Components[i] = -result.Components[i];
  return result;
}

Expansion Expansion::operator-(const Expansion& other) const
{
  return *this + other.negated();
}

Expansion Expansion::operator*(double factor) const
{
  requireCapacity(2 * Count);
  Expansion result;
  result.Count = expansion::scale(Components.data(), Count, factor, result.Components.data());
  return result;
}

Expansion Expansion::operator*(const Expansion& other) const
{
  Expansion result;
  for (int i = 0; i < other.Count; ++i)
    result = result + (*this * other.Components[i]);
  return result;
}

int Expansion::sign() const
{
  if (Count == 0)
    return 0;
  const double top = Components[Count - 1];
  return top > 0.0 ? 1 : (top < 0.0 ? -1 : 0);
}

double Expansion::estimate() const
{
  double sum = 0.0;
  for (int i = 0; i < Count; ++i)
    sum += Components[i];
  return sum;
}

} // namespace afm
