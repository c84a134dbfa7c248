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

} // namespace afm
