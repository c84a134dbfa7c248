#pragma once
// The mid-side nodes of a whole face mesh, one per 3D edge, shared by its triangles.
#include "FaceMesher.h"
#include "MidsideNode.h"

#include <array>
#include <vector>

namespace afm
{

struct FaceMidsideNodes
{
  /// One entry per distinct 3D edge of the face (edges are identified by node ids, so the uv
  /// copies of a pole or seam node count as one node).
  std::vector<MidsideNode> nodes;
  /// True for boundary segments. Their entry is this face's surface node (as for interior
  /// edges); the caller replaces it by the node on the 3D curve, so that every face sharing the
  /// B-Rep edge uses the same one.
  std::vector<bool> onBoundary;
  /// Per triangle, the entry of edges (0,1), (1,2), (2,0): VTK's quadratic-triangle order.
  std::vector<std::array<int, 3>> triangleNodes;
};

enum class MidsideRule
{
  UvSegment,     ///< surfaceMidsideNode: equidistant point along the uv segment
  ClosestToChord ///< projectedMidsideNode: surface point nearest the chord midpoint
};

/// Mid-side nodes of every edge of the mesh. Face-interior edges follow `rule`; an end on a
/// degenerate edge is taken at the foot of the perpendicular onto that edge's uv line.
FaceMidsideNodes computeMidsideNodes(const ParametricSurface& surface,
                                     const FaceMesh& mesh,
                                     MidsideRule rule = MidsideRule::UvSegment);

} // namespace afm
