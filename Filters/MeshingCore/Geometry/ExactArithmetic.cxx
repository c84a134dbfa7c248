#include "ExactArithmetic.h"

#include <cstddef>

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

// Shewchuk's FAST-EXPANSION-SUM-ZEROELIM.
std::vector<double> sumExpansions(const std::vector<double>& e, const std::vector<double>& f)
{
  if (e.empty())
    return f;
  if (f.empty())
    return e;
  std::vector<double> h;
  h.reserve(e.size() + f.size());
  std::size_t ei = 0, fi = 0;
  double enow = e[0], fnow = f[0];
  double q, qNew, hh;
  auto takeSmaller = [&]()
  {
    double v;
    if ((fnow > enow) == (fnow > -enow))
    {
      v = enow;
      ++ei;
      enow = ei < e.size() ? e[ei] : 0.0;
    }
    else
    {
      v = fnow;
      ++fi;
      fnow = fi < f.size() ? f[fi] : 0.0;
    }
    return v;
  };
  q = takeSmaller();
  if (ei < e.size() && fi < f.size())
  {
    const double next = takeSmaller();
    fastTwoSum(next, q, qNew, hh);
    q = qNew;
    if (hh != 0.0)
      h.push_back(hh);
    while (ei < e.size() && fi < f.size())
    {
      const double v = takeSmaller();
      twoSum(q, v, qNew, hh);
      q = qNew;
      if (hh != 0.0)
        h.push_back(hh);
    }
  }
  while (ei < e.size())
  {
    twoSum(q, enow, qNew, hh);
    q = qNew;
    if (hh != 0.0)
      h.push_back(hh);
    ++ei;
    enow = ei < e.size() ? e[ei] : 0.0;
  }
  while (fi < f.size())
  {
    twoSum(q, fnow, qNew, hh);
    q = qNew;
    if (hh != 0.0)
      h.push_back(hh);
    ++fi;
    fnow = fi < f.size() ? f[fi] : 0.0;
  }
  if (q != 0.0 || h.empty())
    h.push_back(q);
  if (h.size() == 1 && h[0] == 0.0)
    h.clear();
  return h;
}

// Shewchuk's SCALE-EXPANSION-ZEROELIM.
std::vector<double> scaleExpansion(const std::vector<double>& e, double b)
{
  std::vector<double> h;
  if (e.empty() || b == 0.0)
    return h;
  h.reserve(2 * e.size());
  double q, hh;
  twoProduct(e[0], b, q, hh);
  if (hh != 0.0)
    h.push_back(hh);
  for (std::size_t i = 1; i < e.size(); ++i)
  {
    double product1, product0, sum;
    twoProduct(e[i], b, product1, product0);
    twoSum(q, product0, sum, hh);
    if (hh != 0.0)
      h.push_back(hh);
    fastTwoSum(product1, sum, q, hh);
    if (hh != 0.0)
      h.push_back(hh);
  }
  if (q != 0.0 || h.empty())
    h.push_back(q);
  if (h.size() == 1 && h[0] == 0.0)
    h.clear();
  return h;
}
} // namespace

Expansion::Expansion(double value)
{
  if (value != 0.0)
    Components.push_back(value);
}

Expansion Expansion::difference(double a, double b)
{
  Expansion result;
  double x, y;
  twoSum(a, -b, x, y);
  if (y != 0.0)
    result.Components.push_back(y);
  if (x != 0.0)
    result.Components.push_back(x);
  return result;
}

Expansion Expansion::operator+(const Expansion& other) const
{
  Expansion result;
  result.Components = sumExpansions(Components, other.Components);
  return result;
}

Expansion Expansion::negated() const
{
  Expansion result = *this;
  for (double& c : result.Components)
    c = -c;
  return result;
}

Expansion Expansion::operator-(const Expansion& other) const
{
  return *this + other.negated();
}

Expansion Expansion::operator*(double factor) const
{
  Expansion result;
  result.Components = scaleExpansion(Components, factor);
  return result;
}

Expansion Expansion::operator*(const Expansion& other) const
{
  Expansion result;
  for (double c : other.Components)
    result = result + (*this * c);
  return result;
}

int Expansion::sign() const
{
  if (Components.empty())
    return 0;
  const double top = Components.back();
  return top > 0.0 ? 1 : (top < 0.0 ? -1 : 0);
}

double Expansion::estimate() const
{
  double sum = 0.0;
  for (double c : Components)
    sum += c;
  return sum;
}

} // namespace afm
