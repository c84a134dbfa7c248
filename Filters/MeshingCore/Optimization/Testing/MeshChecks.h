// Shared checks for the optimization tests: orientation, boundary faces, volume, quality stats.
#pragma once

#include "Predicates.h"
#include "Quality.h"
#include "TetMeshOptimizer.h"

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstring>
#include <limits>
#include <map>
#include <set>
#include <vector>

namespace afm
{
namespace testing
{

using Points = std::vector<Eigen::Vector3d>;
using Tets = std::vector<std::array<int, 4>>;

// The optimizer's options these tests were written against: 8 passes, the optimizer's own default
// until the one default of every layer (defaultOptimizationPasses, 3) replaced it. Explicit, so
// that the tests' meshes and thresholds stay what they were.
constexpr int testOptimizationPasses = 8;
inline TetOptimizationOptions testOptimizationOptions()
{
  TetOptimizationOptions options;
  options.passes = testOptimizationPasses;
  return options;
}

inline bool allPositive(const Points& p, const Tets& tets)
{
  for (const auto& t : tets)
    if (orient3d(p[static_cast<std::size_t>(t[0])],
                 p[static_cast<std::size_t>(t[1])],
                 p[static_cast<std::size_t>(t[2])],
                 p[static_cast<std::size_t>(t[3])]) <= 0)
      return false;
  return true;
}

/// Faces used by exactly one tet, as sorted node triples.
inline std::set<std::array<int, 3>> boundaryFaces(const Tets& tets)
{
  std::map<std::array<int, 3>, int> count;
  for (const auto& t : tets)
    for (int k = 0; k < 4; ++k)
    {
      std::array<int, 3> f{};
      for (int i = 0, n = 0; i < 4; ++i)
        if (i != k)
          f[static_cast<std::size_t>(n++)] = t[static_cast<std::size_t>(i)];
      std::sort(f.begin(), f.end());
      ++count[f];
    }
  std::set<std::array<int, 3>> out;
  for (const auto& [f, n] : count)
    if (n == 1)
      out.insert(f);
  return out;
}

/// True when no face is used by more than two tets (a conforming mesh: every interior face is
/// shared by exactly two tets, every other face is a boundary face used once).
inline bool facesUsedAtMostTwice(const Tets& tets)
{
  std::map<std::array<int, 3>, int> count;
  for (const auto& t : tets)
    for (int k = 0; k < 4; ++k)
    {
      std::array<int, 3> f{};
      for (int i = 0, n = 0; i < 4; ++i)
        if (i != k)
          f[static_cast<std::size_t>(n++)] = t[static_cast<std::size_t>(i)];
      std::sort(f.begin(), f.end());
      if (++count[f] > 2)
        return false;
    }
  return true;
}

/// True when both point sets have the same size and the same bits (for the same-result-for-any-
/// thread-count checks: equal values are not enough, the bits must match).
inline bool bitwiseEqual(const Points& a, const Points& b)
{
  return a.size() == b.size() &&
         (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(Eigen::Vector3d)) == 0);
}

/// True when `nodeOrigin` (TetOptimizationReport::nodeOrigin) maps `outputSize` nodes to strictly
/// ascending input indices below `inputSize`, followed only by -1 (nodes inserted at slivers).
inline bool nodeOriginAscending(const std::vector<int>& nodeOrigin,
                                std::size_t inputSize,
                                std::size_t outputSize)
{
  if (nodeOrigin.size() != outputSize)
    return false;
  std::size_t kept = 0;
  while (kept < nodeOrigin.size() && nodeOrigin[kept] >= 0)
    ++kept;
  for (std::size_t i = 0; i < nodeOrigin.size(); ++i)
    if (i < kept ? static_cast<std::size_t>(nodeOrigin[i]) >= inputSize ||
                     (i > 0 && nodeOrigin[i] <= nodeOrigin[i - 1])
                 : nodeOrigin[i] != -1)
      return false;
  return true;
}

/// The tets with their nodes renumbered to the input's through nodeOrigin.
inline Tets inInputNumbering(const Tets& tets, const std::vector<int>& nodeOrigin)
{
  Tets out = tets;
  for (auto& t : out)
    for (int& v : t)
      v = nodeOrigin[static_cast<std::size_t>(v)];
  return out;
}

inline double totalVolume(const Points& p, const Tets& tets)
{
  double v = 0;
  for (const auto& t : tets)
    v += tetVolume(p[static_cast<std::size_t>(t[0])],
                   p[static_cast<std::size_t>(t[1])],
                   p[static_cast<std::size_t>(t[2])],
                   p[static_cast<std::size_t>(t[3])]);
  return v;
}

struct Stats
{
  double minS = std::numeric_limits<double>::infinity();
  double meanS = 0;
  double fractionAbove08 = 0;
  double minDihedral = 180;
};

inline Stats stats(const Points& p, const Tets& tets)
{
  Stats s;
  int above = 0;
  for (const auto& t : tets)
  {
    const auto& a = p[static_cast<std::size_t>(t[0])];
    const auto& b = p[static_cast<std::size_t>(t[1])];
    const auto& c = p[static_cast<std::size_t>(t[2])];
    const auto& d = p[static_cast<std::size_t>(t[3])];
    double q = tetRadiusRatio(a, b, c, d);
    s.minS = std::min(s.minS, q);
    s.meanS += q;
    above += q >= 0.8 ? 1 : 0;
    s.minDihedral = std::min(s.minDihedral, dihedralAngles(a, b, c, d).minDegrees);
  }
  s.meanS /= static_cast<double>(tets.size());
  s.fractionAbove08 = static_cast<double>(above) / static_cast<double>(tets.size());
  return s;
}

} // namespace testing
} // namespace afm
