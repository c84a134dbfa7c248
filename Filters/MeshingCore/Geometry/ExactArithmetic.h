// Exact floating-point expansion arithmetic (Shewchuk 1997): a real number is held as a sum of
// non-overlapping doubles of increasing magnitude, so sums and products are exact.
#pragma once

#include <array>

namespace afm
{

/// Low-level expansion arithmetic on caller-provided arrays (components smallest first, zeros
/// eliminated). Each returns the length of its result h, which must not alias the inputs.
namespace expansion
{
/// h = a - b exactly (at most 2 components).
int difference(double a, double b, double* h);
/// h = e + f (at most elen + flen components).
int sum(const double* e, int elen, const double* f, int flen, double* h);
/// h = e * b (at most 2 elen components).
int scale(const double* e, int elen, double b, double* h);
/// h = e * f (at most 2 elen flen components); `scratch` holds 4 elen flen doubles.
int product(const double* e, int elen, const double* f, int flen, double* h, double* scratch);
/// e = -e in place.
void negate(double* e, int elen);
/// Sign of the value: that of its largest component.
int sign(const double* e, int elen);
} // namespace expansion

/// An exact value as a non-overlapping sum of doubles, smallest magnitude first, zeros removed.
/// Fixed capacity, no heap allocation (the exact fallback of the predicates runs often on
/// inputs with coplanar points).
class Expansion
{
public:
  Expansion() = default;
  Expansion(const Expansion& other);
  Expansion& operator=(const Expansion& other);
  explicit Expansion(double value);
  /// The exact difference a - b.
  static Expansion difference(double a, double b);

  Expansion operator+(const Expansion& other) const;
  Expansion operator-(const Expansion& other) const;
  Expansion operator*(const Expansion& other) const;
  Expansion operator*(double factor) const;
  Expansion negated() const;

  /// -1, 0 or +1: the sign of the exact value (that of its largest component).
  int sign() const;
  /// The value rounded to a double (approximate).
  double estimate() const;
  int size() const { return Count; }
  double component(int i) const { return Components[i]; }

  /// Enough for the 3x3 orientation determinant of coordinate differences (at most 192).
  static constexpr int capacity = 256;

private:
  std::array<double, capacity> Components; // only the first Count are meaningful
  int Count = 0;
};

} // namespace afm
