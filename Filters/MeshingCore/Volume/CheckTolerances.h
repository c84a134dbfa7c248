// The acceptance thresholds of the checks, from strict (level 0) to relaxed. When no operator
// passes anywhere on the front, the driver relaxes one level at a time; the overlap check and
// positive orientation are exact and never relaxed.
#pragma once

#include <cmath>

namespace afm
{

struct CheckTolerances
{
  double minQuality;       // smallest S = 3r/R accepted for a new tetrahedron
  double nodeFaceDistance; // new node to front faces, as a fraction of the local size
  double edgeDistance;     // new edges to front edges, as a fraction of the local size
  double maxDiggingAngle;  // digging applies to edges with an interior angle below this (rad)
};

constexpr int checkLevelCount = 5;

inline CheckTolerances checkTolerances(int level)
{
  constexpr double degree = M_PI / 180.0;
  switch (level)
  {
    case 0:
      return { 0.40, 0.35, 0.20, 175 * degree };
    case 1:
      return { 0.20, 0.20, 0.10, 185 * degree };
    case 2:
      return { 0.10, 0.10, 0.05, 200 * degree };
    case 3:
      return { 0.03, 0.03, 0.01, 230 * degree };
    default:
      return { 0.0, 0.0, 0.0, 270 * degree };
  }
}

} // namespace afm
