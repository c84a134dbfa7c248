#pragma once
// Nodes along a 3D curve spaced by the size field (the discretization of one B-Rep edge).
#include "SizeFunction.h"

#include <Eigen/Core>
#include <functional>
#include <vector>

namespace afm
{

struct CurveDiscretization
{
  std::vector<double> parameters;      ///< t values, first = t0 and last = t1
  std::vector<Eigen::Vector3d> points; ///< curve(t) at those values
};

struct CurveDiscretizationOptions
{
  int minSegments = 1;      ///< e.g. 3 for a closed edge, so its loop encloses area
  int maxSegments = 100000; ///< bound on the output
};

/// Places nodes so that the spacing follows h along the arc length: the number of segments is
/// the rounded integral of ds / h (at least minSegments), and node k sits where that integral
/// reaches k / n of its total. The end nodes are t0 and t1 exactly. A degenerate (zero-length)
/// curve gives one segment.
CurveDiscretization discretizeCurve(const std::function<Eigen::Vector3d(double)>& curve,
                                    double t0,
                                    double t1,
                                    const SizeFunction& sizeField,
                                    const CurveDiscretizationOptions& options = {});

/// What the face loops need of one B-Rep edge's discretization.
struct EdgeLoopRole
{
  bool collapsed = false; ///< one 3D point (pole, apex): one node in a loop, never subdivided
  bool endsMeet = false;  ///< closed (or its ends coincide): at least three segments
};

/// The fewest segments per edge so that every loop is at least a triangle: three for edges
/// whose ends meet, and more on the edges of a loop that would otherwise have fewer than three
/// nodes (a face bounded by two edges, or by one edge and a pole). `loops` lists each loop's
/// edges by index (a seam twice); a collapsed edge counts as one node.
std::vector<int> minimumEdgeSegments(const std::vector<EdgeLoopRole>& edges,
                                     const std::vector<std::vector<int>>& loops);

} // namespace afm
