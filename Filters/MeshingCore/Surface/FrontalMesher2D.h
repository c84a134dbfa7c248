#pragma once
// Frontal-Delaunay point insertion in the surface metric (Rebay 1993, as in gmsh's
// Frontal-Delaunay): grows well-shaped triangles from the boundary inwards.
#include "FaceTriangulation.h"
#include "SurfaceMetric.h"

#include <cstddef>
#include <set>

namespace afm
{

struct FrontalMesherOptions
{
  /// Triangles whose metric circumradius is below this (in target lengths) are accepted;
  /// the equilateral triangle of unit side has 1/sqrt(3) = 0.577.
  double acceptRadius = 0.5 * 1.4142135623730951;
  /// A new point closer than this (metric) to a vertex of its cavity is rejected.
  double minPointDistance = 0.5;
  /// Hard bound on inserted points; the mesher stops (and reports) when it is reached.
  std::size_t maxPoints = 2000000;
};

struct FrontalMesherReport
{
  std::size_t inserted = 0;
  std::size_t rejected = 0;
  bool reachedPointLimit = false;
};

class FrontalMesher2D
{
public:
  FrontalMesher2D(FaceTriangulation& mesh,
                  const SurfaceMetric& metric,
                  const FrontalMesherOptions& options = {});

  /// Inserts points until every triangle is accepted or was rejected once. Bounded: every
  /// iteration inserts a point (at most maxPoints) or retires a triangle for good.
  FrontalMesherReport run();
  /// Splits the triangles that span a turn of the surface (FaceTriangulation::spansTurn), and
  /// those the splits make, until none does or each was tried once, with at most 8 points per
  /// triangle that spanned at the start (plus 100); nothing else is refined.
  FrontalMesherReport splitTrianglesAcrossTurns();

private:
  struct TriangleData
  {
    Eigen::Vector2d center = Eigen::Vector2d::Zero(); ///< metric circumcentre (uv)
    Eigen::Matrix2d metric = Eigen::Matrix2d::Identity();
    double radius = 0;     ///< metric circumradius
    bool accepted = false; ///< small enough, or retired after a failed insertion
    double queuedKey = -1; ///< radius under which it sits in the active queue (-1: not queued)
  };

  void computeCircle(int t);
  bool isFrontEdge(int t, int i) const;
  int bestFrontEdge(int t) const;
  void updateQueue(int t);
  void retire(int t);
  bool newPoint(int t, int i, Eigen::Vector2d& x) const;
  bool tooClose(const Eigen::Vector2d& x, int containing, double distance) const;
  bool spans(int t) const;
  FrontalMesherReport advance();
  bool accepted(int t) const; ///< small enough; when splitting, not across a turn
  /// The point that splits a triangle spanning a turn (see FaceTriangulation::spansTurn).
  bool splitPoint(int t, Eigen::Vector2d& x) const;
  bool inCircle(int t, const Eigen::Vector2d& x) const;

  FaceTriangulation& mesh_;
  const SurfaceMetric& metric_;
  FrontalMesherOptions options_;
  std::vector<TriangleData> data_;
  struct QueueOrder
  {
    bool operator()(const std::pair<double, int>& a, const std::pair<double, int>& b) const
    {
      return a.first != b.first ? a.first > b.first : a.second < b.second;
    }
  };
  std::set<std::pair<double, int>, QueueOrder> queue_;
  bool splitting_ = false;
};

} // namespace afm
