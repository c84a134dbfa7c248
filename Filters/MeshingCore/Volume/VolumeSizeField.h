// Target element size: the surface's local edge lengths, graded into the interior so that the
// size grows at most by `growthRate` per element, capped by `elementSize` (or, when that is 0,
// by the largest surface size), and by a size function given from outside where it asks for less
// (graded from it the same way). Held on a background grid filled by a Dijkstra-style
// propagation of h(x) = min_i (h_i + s_i |x - x_i|), where each source's slope s_i is
// growthRate - 1 unless that source alone would undercut a coarser surface node nearby.
#pragma once

#include <Eigen/Dense>

#include <array>
#include <functional>
#include <utility>
#include <vector>

namespace afm
{

class VolumeSizeField
{
public:
  VolumeSizeField(const std::vector<Eigen::Vector3d>& points,
                  const std::vector<std::array<int, 3>>& triangles,
                  double elementSize,
                  double growthRate,
                  const std::function<double(const Eigen::Vector3d&)>& wanted = {},
                  const std::vector<std::pair<Eigen::Vector3d, double>>* wantedSamples = nullptr);

  double sizeAt(const Eigen::Vector3d& x) const;
  double minimumSize() const { return Minimum; }
  /// No size anywhere is larger.
  double maximumSize() const { return Cap; }
  /// The largest rate of change of the size with position.
  double slope() const { return Slope; }

private:
  // A point the size grows from: a surface node or an outside sample.
  struct Source
  {
    Eigen::Vector3d position;
    double size;
    double slope;
  };
  void propagate();
  bool steepenSourcesUndercutting(const std::vector<Eigen::Vector3d>& points,
                                  const std::vector<double>& expected);
  // The grid nodes around x (clamped into the grid) and their trilinear weights.
  void corners(const Eigen::Vector3d& x,
               std::array<int, 8>& index,
               std::array<double, 8>& weight) const;
  int cellIndex(int i, int j, int k) const { return (k * Dims[1] + j) * Dims[0] + i; }

  Eigen::Vector3d Origin;
  double Spacing = 1;
  std::array<int, 3> Dims{ 1, 1, 1 };
  std::vector<double> Values; // at grid nodes
  std::vector<int> SourceOf;  // at grid nodes: the source their value grows from, -1: none
  std::vector<Source> Sources;
  double BaseSlope = 0.2;
  std::vector<double> Wanted; // the outside size function at grid nodes (empty: none)
  // The outside size function itself: where it changes within a grid cell (a ball smaller
  // than the cell), the grid alone would miss it.
  std::function<double(const Eigen::Vector3d&)> WantedAt;
  double Cap = 0;
  double Minimum = 0;
  double Slope = 0.2; // the largest of the sources' slopes
};

} // namespace afm
