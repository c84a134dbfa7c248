// Random closed surfaces for the property test of tetrahedralize(): perturbed icospheres and tori,
// convex hulls of random points, nested shells, surfaces with very uneven triangle sizes, and
// near-coplanar / near-degenerate configurations. Every generator builds a valid closed surface
// by construction (the construction is described at each one); the random numbers are portable
// (std::mt19937_64 is specified bit for bit, the distributions are written out here), so a case is
// reproduced from its family, index and seed alone.
#pragma once

#include "Tetrahedralizer.h"

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace afm::testing
{

class Random
{
public:
  explicit Random(std::uint64_t seed)
    : Engine(seed)
  {
  }
  double uniform(); // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  double logUniform(double lo, double hi); // lo, hi > 0
  int integer(int lo, int hi);             // lo..hi inclusive
  bool chance(double p) { return uniform() < p; }
  double normal();
  Eigen::Vector3d unitVector();
  Eigen::Vector3d inBall(); // uniform in the unit ball

private:
  std::mt19937_64 Engine;
};

struct RandomCase
{
  std::string family;
  int index = 0;
  std::string description;
  SurfaceTriangulation surface;   // what tetrahedralize() gets
  SurfaceTriangulation reference; // the same triangles, every shell oriented out of the solid
};

/// The families and how many cases of each the property test runs (500 in all).
struct RandomFamily
{
  const char* name;
  int cases;
};
const std::vector<RandomFamily>& randomFamilies();

/// Case `index` of `family`, from `seed` only.
RandomCase randomCase(const std::string& family, int index, std::uint64_t seed);

// Building blocks.

/// Convex hull (exact orient3d, incremental) of points in general position, outward, using only
/// the hull's vertices.
SurfaceTriangulation convexHull(const std::vector<Eigen::Vector3d>& points);

/// Axis-aligned box whose faces are the grids of the given coordinates (sorted, at least two
/// each), every grid quad split into two triangles along a random diagonal when `random` is set.
SurfaceTriangulation gridBox(const std::vector<double>& xs,
                             const std::vector<double>& ys,
                             const std::vector<double>& zs,
                             Random* random = nullptr);

/// Unit sphere: icosphere(baseLevel) refined `levels` times red-green around `focus` (a unit
/// vector) in caps of radius radius0 / 2^level, new nodes projected onto the sphere; stops before
/// exceeding maxTriangles.
SurfaceTriangulation locallyRefinedSphere(int baseLevel,
                                          const Eigen::Vector3d& focus,
                                          int levels,
                                          double radius0,
                                          int maxTriangles);

/// Appends the shells of `from` to `to`, reversed when `flip`.
void appendShells(SurfaceTriangulation& to, const SurfaceTriangulation& from, bool flip = false);

} // namespace afm::testing
