// Exact floating-point expansion arithmetic (Shewchuk 1997): a real number is held as a sum of
// non-overlapping doubles of increasing magnitude, so sums and products are exact.
#pragma once

#include <vector>

namespace afm
{

/// An exact value as a non-overlapping sum of doubles, smallest magnitude first, zeros removed.
class Expansion
{
public:
  Expansion() = default;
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
  const std::vector<double>& components() const { return Components; }

private:
  std::vector<double> Components;
};

} // namespace afm
