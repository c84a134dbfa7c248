// Sliver removal by node insertion: a tet with a small dihedral angle and its face neighbours are
// replaced by the cone of their outer faces from one new node. This reaches slivers whose four
// nodes are fixed (on the surface), which smoothing cannot move and swaps among existing nodes
// cannot remove: e.g. a tet spanning a convex edge next to a needle surface triangle.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <vector>

namespace afm
{

struct SliverInsertionOptions
{
  double dihedralCutoff = 15; ///< tets whose smallest dihedral angle (degrees) is below this try
  double minRadiusRatio = 0;  ///< every new tet keeps S >= this (the caller's mesh-wide minimum)
  /// A replacement must raise the cavity's smallest dihedral angle by more than this (degrees).
  double minGain = 0.5;
};

/// One sweep over the tets below the cutoff, smallest dihedral angle first (ties by index). For
/// each, eight cavities are tried (none of their tets changed in this sweep): the tet with its
/// face neighbours, the tets around each of its six edges (an edge split; the fatter cavities,
/// which do best on slivers against a convex edge), and all of those together. In each, a new
/// node is placed where the smallest dihedral angle of the cavity's outer faces coned from it is
/// largest (compass search from the most interior point); the best cavity is taken. The
/// cone replaces the cavity when every new tet is positive (exact orient3d: the cone then tiles
/// the cavity exactly), each has S >= minRadiusRatio, and its smallest dihedral angle beats the
/// cavity's by more than minGain. The outer faces, boundary faces among them, keep their nodes and
/// no node is lost (a cavity that would swallow one is skipped). New points are appended to
/// `points`, removed tets dropped, new ones appended with origin -1. Deterministic. Returns the
/// number of nodes inserted.
int insertNodesAtSlivers(std::vector<Eigen::Vector3d>& points,
                         std::vector<std::array<int, 4>>& tets,
                         std::vector<int>& origin,
                         const SliverInsertionOptions& options = {});

} // namespace afm
