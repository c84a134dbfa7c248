// Target element size: the surface's local edge lengths, graded into the interior so that the
// size grows at most by `growthRate` per element, capped by `elementSize` (or, when that is 0,
// by the largest surface size), and by a size function given from outside where it asks for less
// (graded from it the same way). Held on a background grid filled by a Dijkstra-style
// propagation of h(x) = min_i (h_i + (growthRate - 1) |x - x_i|).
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
  void propagate(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& nodeSize);
  int cellIndex(int i, int j, int k) const { return (k * Dims[1] + j) * Dims[0] + i; }

  Eigen::Vector3d Origin;
  double Spacing = 1;
  std::array<int, 3> Dims{ 1, 1, 1 };
  std::vector<double> Values; // at grid nodes
  std::vector<double> Wanted; // the outside size function at grid nodes (empty: none)
  // The outside size function itself: where it changes within a grid cell (a ball smaller
  // than the cell), the grid alone would miss it.
  std::function<double(const Eigen::Vector3d&)> WantedAt;
  const std::vector<std::pair<Eigen::Vector3d, double>>* WantedSamples = nullptr; // seeds too
  double Cap = 0;
  double Minimum = 0;
  double Slope = 0.2;
};

} // namespace afm
