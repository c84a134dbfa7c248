#pragma once
// One face's uv triangulation together with the 3D data its optimizers judge it by.
#include "SurfaceMetric.h"
#include "Triangulation2D.h"

#include <cstdint>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace afm
{

struct FaceTriangulation
{
  Triangulation2D tri;
  std::vector<Eigen::Vector3d> xyz; ///< S(uv) per vertex
  /// Node identity per vertex: the caller's id for boundary nodes (repeated on seams and
  /// degenerate edges), a unique negative value for interior nodes and unused vertices.
  std::vector<int> key;
  std::vector<bool> movable; ///< interior nodes the smoother may move
  /// Vertices whose node id occurs on more than one vertex (seam and degenerate-edge nodes): the
  /// only ones that can form collapsed or tangled triangles. Set by markSharedKeys.
  std::vector<char> sharedKey;
  /// The surface the uv plane maps onto; when set, quality() is 0 for a triangle that turns
  /// away from it (see quality).
  const ParametricSurface* surface = nullptr;

  /// Fills sharedKey from key (call once the boundary vertices have their ids).
  void markSharedKeys();

  /// Keeps xyz/key/movable in step with vertices the triangulation created itself.
  void registerVertex(int vertex, const SurfaceMetric& metric);

  /// A triangle on a degenerate boundary segment (two ends with the same id): zero area in 3D,
  /// dropped from the output.
  bool collapsed(int t) const;
  /// True when two corners share a node id.
  bool repeatsNode(int a, int b, int c) const;
  /// 3D normalized radius ratio of the triangle on vertices a, b, c; 0 when a node repeats, or
  /// when its 3D normal is more than about 70 degrees off the surface normal at its uv centroid
  /// (a uv sliver through three nodes of one curved edge whose pcurve is a uv line: in 3D a flat
  /// triangle across the surface, e.g. a half disc across a coarsely meshed hole) or at one of
  /// its corners (a triangle spanning half a turn of a cylinder, whose centroid normal agrees).
  double quality(int a, int b, int c) const;
  double quality(int t) const;
  /// The 3D normalized radius ratio alone: at least quality(a, b, c), without its surface
  /// evaluations, so a test against a threshold can fail on it first.
  double radiusRatio(int a, int b, int c) const;
  /// True when the triangle spans so much of a curved surface that its normal is more than about
  /// 70 degrees off the surface normal at a corner and at an edge midpoint (e.g. the flat
  /// triangle across the diameter of a half cylinder between its two straight edges, whose
  /// centroid normal agrees with it), or when an edge that is no boundary segment joins points
  /// whose normals are over 145 degrees apart (it passes near the axis of a rod, where the other
  /// half of the rod may take it too). Cheap: the corners' normals are cached.
  bool spansTurn(int a, int b, int c) const;
  /// The unconstrained local edge of triangle t whose ends' surface normals differ most (the
  /// edge a point should split when t spans a turn); -1 when every edge is constrained.
  int mostTurningEdge(int t) const;
  /// True when triangle t spans a turn and splitting it can help: not when it stands on a
  /// boundary segment across the turn (every triangle on that spans) with its apex facing the
  /// segment's middle.
  bool spansTurnAwayFromItsBoundary(int t) const;

  /// Directed node-id edges of the non-collapsed triangles. On a valid surface each occurs once;
  /// twice means two uv triangles claim the same 3D edge from the same side (a tangle across a
  /// seam or around a pole). Rebuilt by countKeyEdges, kept current by updateKeyEdges.
  void countKeyEdges();
  void updateKeyEdges(int a, int b, int c, int delta);
  /// True when the triangle on a, b, c would repeat a directed node-id edge (counts include it).
  bool tangled(int a, int b, int c) const;
  /// Whether the triangle faces the other way than the surface at its uv centroid (its 3D
  /// normal more than 90 degrees from the surface normal there): a fold, which no later step
  /// can mesh around (the volume fills it with a flat element).
  bool flippedOnSurface(int a, int b, int c) const;
  /// True when the fan of inserting p would join one node id to p twice with edges that are
  /// both short in the metric. Long such edges belong to coarse triangles that later insertions
  /// replace, so they are no reason to refuse a point.
  bool fanTangles(const std::vector<Triangulation2D::CavityEdge>& fan,
                  const Eigen::Vector2d& p,
                  const SurfaceMetric& metric) const;

private:
  bool shared(int v) const { return sharedKey[static_cast<std::size_t>(v)]; }
  bool turnsAwayFromSurface(int a, int b, int c) const;
  /// The triangle's 3D normal (area-weighted) and the unit surface normal at its uv centroid
  /// (zero on a pole).
  std::pair<Eigen::Vector3d, Eigen::Vector3d> normals(int a, int b, int c) const;
  /// Unit surface normal at vertex v, zero where the parametrization is singular (a pole).
  /// Cached per vertex: recomputed only when the vertex has moved in uv since.
  Eigen::Vector3d vertexNormal(int v) const;
  /// Cosine between the surface normals at vertices a and b (1 where one is undefined).
  double normalCosine(int a, int b) const;
  mutable std::vector<Eigen::Vector3d> normal_;
  mutable std::vector<Eigen::Vector2d> normalUV_;
  mutable std::vector<char> normalKnown_;
  bool isBoundarySegment(int a, int b) const;
  mutable std::unordered_set<std::uint64_t> boundarySegments_; ///< built on first use
  mutable bool boundarySegmentsBuilt_ = false;
  std::uint64_t keyEdge(int a, int b) const;
  std::unordered_map<std::uint64_t, int> keyEdgeCount_;
};

} // namespace afm
