#pragma once
// Building boundary loops the way the filter will (edges discretized once, ids shared by 3D
// position), and the independent checks every face mesh of the tests must pass.
#include "CurveDiscretizer.h"
#include "FaceMesher.h"
#include "ParametricSurface.h"
#include "SizeFunction.h"

#include <functional>
#include <string>
#include <vector>

namespace afm::test
{

/// Hands out global node ids; points closer than the tolerance share one id (seam nodes, poles).
class NodeRegistry
{
public:
  int idFor(const Eigen::Vector3d& x);
  const Eigen::Vector3d& point(int id) const { return points_[static_cast<std::size_t>(id)]; }

private:
  std::vector<Eigen::Vector3d> points_;
};

/// Appends the nodes of the uv curve c(t), t in [0, 1], to the loop, spaced along its 3D image
/// by the size field; the end node is left for the next edge of the loop.
void appendEdge(BoundaryLoop& loop,
                const ParametricSurface& surface,
                const SizeFunction& size,
                NodeRegistry& registry,
                const std::function<Eigen::Vector2d(double)>& uvCurve,
                int minSegments = 1);

/// Appends a straight uv segment from a to b.
void appendSegment(BoundaryLoop& loop,
                   const ParametricSurface& surface,
                   const SizeFunction& size,
                   NodeRegistry& registry,
                   const Eigen::Vector2d& a,
                   const Eigen::Vector2d& b);

/// A closed loop along the uv polygon through the corners (each side one edge).
BoundaryLoop polygonLoop(const ParametricSurface& surface,
                         const SizeFunction& size,
                         NodeRegistry& registry,
                         const std::vector<Eigen::Vector2d>& corners);

/// A uv circle (counter-clockwise unless reversed).
BoundaryLoop circleLoop(const ParametricSurface& surface,
                        const SizeFunction& size,
                        NodeRegistry& registry,
                        const Eigen::Vector2d& center,
                        double radius);

struct MeshStatistics
{
  std::size_t triangles = 0;
  double minAngle = 180;      ///< degrees, over all triangles
  double fractionAbove30 = 0; ///< triangles with minimum angle >= 30 degrees
  std::size_t below15 = 0;    ///< triangles with minimum angle < 15 degrees
  double meanRadiusRatio = 0; ///< mean 2r/R
  double minRadiusRatio = 1;
  double area = 0;            ///< total 3D area of the linear triangles
  double medianSizeRatio = 0; ///< median of edge length / h(edge midpoint)
  double sizeRatioP05 = 0, sizeRatioP95 = 0;
  std::string summary() const;
};

MeshStatistics measure(const FaceMesh& mesh, const SizeFunction& size);

/// Asserts (gtest) everything a face mesh must satisfy: status Ok, every triangle counter-
/// clockwise in uv and along Su x Sv in 3D, no two triangles overlapping in uv, edge conformity by
/// node id (boundary segments used once in loop direction, every other edge by exactly two
/// triangles in opposite directions; seams are interior edges), node points on the surface.
void expectValidMesh(const FaceMesh& mesh,
                     const ParametricSurface& surface,
                     const std::vector<BoundaryLoop>& loops);

/// Asserts the quality targets: >= minFraction30 of triangles with minimum angle >= 30 degrees,
/// none below minAngle, mean 2r/R >= minMeanRatio.
void expectQuality(const MeshStatistics& stats,
                   double minFraction30,
                   double minAngle,
                   double minMeanRatio);

} // namespace afm::test
