#pragma once
// Size-controlled triangle mesh of one trimmed parametric face.
#include "FrontalMesher2D.h"
#include "ParametricSurface.h"
#include "SizeFunction.h"

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

namespace afm
{

/// A boundary node of a face: where it sits in the face's parameter plane and the caller's
/// global node id. Seam nodes appear twice (same id, different uv); all nodes of a degenerate
/// edge (pole, cone apex) share one id.
struct BoundaryNode
{
  Eigen::Vector2d uv;
  int id;
  /// The 3D distance within which the surface from here to the next node of the same id is
  /// still this node (a CAD vertex's tolerance, over an edge collapsed into it); 0: exactly.
  double tolerance = 0;
};

/// A closed polyline of boundary nodes (the last node connects back to the first).
using BoundaryLoop = std::vector<BoundaryNode>;

enum class FaceMeshStatus
{
  Ok,
  InvalidInput, ///< the loops do not bound a valid uv region (self-crossing, duplicate nodes...)
  Failed        ///< valid input the mesher could not triangulate conformingly
};

struct FaceMeshNode
{
  Eigen::Vector2d uv;
  Eigen::Vector3d point;
  int boundaryId; ///< the caller's id for boundary nodes, -1 for new interior nodes
  /// Unit uv direction of the degenerate edge (pole, apex) the node lies on; zero elsewhere.
  /// Every point of that uv line is the node, so an edge towards it is best followed in uv to
  /// the foot of the perpendicular (see computeMidsideNodes).
  Eigen::Vector2d degenerateDirection;
};

struct FaceMesh
{
  FaceMeshStatus status = FaceMeshStatus::Failed;
  std::string message;
  /// Boundary nodes loop by loop, outer loop first, in the orientation the mesher gave the loops
  /// (a closing repeat of the first node dropped), with the extra uv copies placed along
  /// degenerate edges (carrying the edge's id) in sequence; then the interior nodes.
  std::vector<FaceMeshNode> nodes;
  /// Triangles as indices into nodes, counter-clockwise in uv, hence oriented along Su x Sv.
  /// Triangles on degenerate edges (zero area in 3D) are omitted.
  std::vector<std::array<int, 3>> triangles;
  /// onBoundary[t][k]: edge (triangles[t][k], triangles[t][(k + 1) % 3]) is a boundary segment.
  std::vector<std::array<bool, 3>> onBoundary;
  /// Set when the face was meshed on a projection plane instead of its parameter plane (see
  /// FaceMesherOptions::fallbacks): the nodes' uv are then this surface's parameters,
  /// the plane coordinates (it refers to the surface meshFace was given). Use it for anything
  /// that evaluates the face at node uv, e.g. mid-side nodes.
  std::shared_ptr<const ParametricSurface> planeSurface;
  /// What the parameter plane reported when a fallback (FaceMesherOptions::fallbacks) meshed it.
  std::string parameterPlaneMessage;
  std::size_t interiorNodeCount() const;
  /// The surface the nodes' uv belong to: planeSurface if set, else `faceSurface`.
  const ParametricSurface& nodeSurface(const ParametricSurface& faceSurface) const
  {
    return planeSurface ? *planeSurface : faceSurface;
  }
};

struct FaceMesherOptions
{
  FrontalMesherOptions frontal;
  int optimizationRounds = 4; ///< rounds of (edge swaps, smoothing)
  /// After them, interior nodes of triangles with 3D quality below this are removed where that
  /// raises the worst triangle around them (NodeRemoval2D.h): a fan that neither swaps nor
  /// smoothing undo, e.g. in a narrow face tapering to a point. 0: off.
  double nodeRemovalCutoff = 0.3;
  /// Largest size ratio between neighbours when grading away from boundary segments shorter
  /// than the size field asks for (<= 1: do not grade, use the size field alone).
  double boundaryGrowthRate = 1.2;
  /// When the parameter plane fails, try in turn: the loops with copies of one node that sit on
  /// one spot (a pinch, a hole touching the outer loop) separated by a hair; the parameter plane
  /// scaled to equal 3D lengths per unit u and v (badly proportioned parametrizations); and a
  /// plane the face projects onto one-to-one, the mean-normal or best-fit plane of the face
  /// (paper, section 3), where seams cancel and poles become ordinary nodes.
  bool fallbacks = true;
  /// Least cosine between the projection plane's normal and the face normal over the face.
  double projectionMinCosine = 0.2;
  /// A triangle facing away from the surface (a fold of its parametrization) fails the plane:
  /// in a solid the volume would fill the fold with flat elements. Off for a face that is only
  /// displayed (in no solid), where a fold does no harm.
  bool rejectFolds = true;
};

/// Meshes the face bounded by `loops` on `surface` with edge lengths following `sizeField`.
/// Loop orientation is fixed here: the loop enclosing the largest uv area is the outer one and
/// made counter-clockwise, the others are holes made clockwise. Boundary nodes are never moved
/// and boundary segments never split (degenerate segments get extra uv copies of their node).
FaceMesh meshFace(const ParametricSurface& surface,
                  const SizeFunction& sizeField,
                  const std::vector<BoundaryLoop>& loops,
                  const FaceMesherOptions& options = {});

} // namespace afm
