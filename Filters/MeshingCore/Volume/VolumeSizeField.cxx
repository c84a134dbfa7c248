#include "VolumeSizeField.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <queue>

namespace afm
{

VolumeSizeField::VolumeSizeField(
  const std::vector<Eigen::Vector3d>& points,
  const std::vector<std::array<int, 3>>& triangles,
  double elementSize,
  double growthRate,
  const std::function<double(const Eigen::Vector3d&)>& wanted,
  const std::vector<std::pair<Eigen::Vector3d, double>>* wantedSamples)
  : WantedSamples(wantedSamples)
{
  Slope = std::max(0.0, growthRate - 1.0);
  // Surface size per node: mean length of its edges.
  std::vector<double> sum(points.size(), 0.0);
  std::vector<int> count(points.size(), 0);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const auto& t : triangles)
    for (int i = 0; i < 3; ++i)
    {
      const int u = t[i], v = t[(i + 1) % 3];
      const double length = (points[u] - points[v]).norm();
      sum[u] += length;
      sum[v] += length;
      count[u] += 1;
      count[v] += 1;
      lo = lo.cwiseMin(points[u]);
      hi = hi.cwiseMax(points[u]);
    }
  double largest = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (count[i] > 0)
      largest = std::max(largest, sum[i] / count[i]);
  Cap = elementSize > 0 ? elementSize : largest;
  if (triangles.empty())
  {
    Origin = Eigen::Vector3d::Zero();
    Values.assign(1, Cap);
    Minimum = Cap;
    return;
  }

  // Grid of at most ~48 cells along the longest side.
  const Eigen::Vector3d extent = (hi - lo).cwiseMax(1e-300);
  Spacing = extent.maxCoeff() / 48.0;
  Origin = lo - Eigen::Vector3d::Constant(Spacing);
  for (int k = 0; k < 3; ++k)
    Dims[k] = static_cast<int>(std::ceil(extent[k] / Spacing)) + 3;
  Values.assign(static_cast<std::size_t>(Dims[0]) * Dims[1] * Dims[2], Cap);
  if (wanted)
  {
    WantedAt = wanted;
    Wanted.resize(Values.size());
    for (int k = 0; k < Dims[2]; ++k)
      for (int j = 0; j < Dims[1]; ++j)
        for (int i = 0; i < Dims[0]; ++i)
        {
          const double h = wanted(Origin + Spacing * Eigen::Vector3d(i, j, k));
          Wanted[cellIndex(i, j, k)] = h > 0 ? std::min(h, Cap) : Cap; // NaN: not wanted
        }
  }

  // The surface itself may grade faster than the growth rate (a patch refined 1:50 next to
  // coarse triangles, a fine cavity close to a coarse outer shell). The slope from the growth rate
  // would then ask for elements far smaller than the coarse triangles right at them, and the fine
  // front would fill the room those triangles' own elements need. So the slope is raised until
  // the field at every surface node is at least half that node's own size.
  std::vector<double> nodeSize(points.size(), 0.0);
  // What a surface node can expect: its own size, or less where the outside function asks so.
  std::vector<double> expected(points.size(), 0.0);
  for (std::size_t n = 0; n < points.size(); ++n)
    if (count[n] > 0)
    {
      nodeSize[n] = std::min(Cap, sum[n] / count[n]);
      const double h = wanted ? wanted(points[n]) : nodeSize[n];
      expected[n] = h > 0 ? std::min(nodeSize[n], h) : nodeSize[n];
    }
  constexpr double keptFraction = 0.5;
  constexpr double largestSlope = 8.0;
  for (int attempt = 0;; ++attempt)
  {
    propagate(points, nodeSize);
    bool consistent = true;
    for (std::size_t n = 0; n < points.size() && consistent; ++n)
      consistent = nodeSize[n] == 0 || sizeAt(points[n]) >= keptFraction * expected[n];
    if (consistent || Slope >= largestSlope || attempt >= 12)
      break;
    Slope = std::min(largestSlope, std::max(2 * Slope, 0.05));
  }
  Minimum = *std::min_element(Values.begin(), Values.end());
}

// Seeds the grid nodes of each surface node's cell with the graded value, then propagates
// h(x) = min_i (h_i + Slope |x - x_i|) over the grid.
void VolumeSizeField::propagate(const std::vector<Eigen::Vector3d>& points,
                                const std::vector<double>& nodeSize)
{
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  if (Wanted.empty())
    std::fill(Values.begin(), Values.end(), Cap);
  else
  {
    Values = Wanted;
    for (std::size_t index = 0; index < Values.size(); ++index)
      if (Values[index] < Cap)
        queue.push({ Values[index], static_cast<int>(index) });
  }
  // The grid nodes of the cell holding x get h graded to them.
  const auto seed = [&](const Eigen::Vector3d& x, double h)
  {
    const Eigen::Vector3d g = (x - Origin) / Spacing;
    const int i0 = static_cast<int>(std::floor(g.x())), j0 = static_cast<int>(std::floor(g.y())),
              k0 = static_cast<int>(std::floor(g.z()));
    if (i0 < 0 || j0 < 0 || k0 < 0 || i0 + 1 >= Dims[0] || j0 + 1 >= Dims[1] || k0 + 1 >= Dims[2])
      return; // outside the grid (an outside sample)
    for (int dk = 0; dk <= 1; ++dk)
      for (int dj = 0; dj <= 1; ++dj)
        for (int di = 0; di <= 1; ++di)
        {
          const int i = i0 + di, j = j0 + dj, k = k0 + dk;
          const Eigen::Vector3d node = Origin + Spacing * Eigen::Vector3d(i, j, k);
          const double value = h + Slope * (node - x).norm();
          const int index = cellIndex(i, j, k);
          if (value < Values[index])
          {
            Values[index] = value;
            queue.push({ value, index });
          }
        }
  };
  for (std::size_t n = 0; n < points.size(); ++n)
    if (nodeSize[n] != 0)
      seed(points[n], nodeSize[n]);
  if (WantedSamples)
    for (const auto& [x, h] : *WantedSamples)
      if (h > 0 && h < Cap)
        seed(x, h);
  while (!queue.empty())
  {
    const auto [value, index] = queue.top();
    queue.pop();
    if (value > Values[index])
      continue;
    const int i = index % Dims[0], j = (index / Dims[0]) % Dims[1], k = index / (Dims[0] * Dims[1]);
    for (int dk = -1; dk <= 1; ++dk)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di)
        {
          const int ni = i + di, nj = j + dj, nk = k + dk;
          if (ni < 0 || nj < 0 || nk < 0 || ni >= Dims[0] || nj >= Dims[1] || nk >= Dims[2])
            continue;
          const double next =
            value + Slope * Spacing * std::sqrt(double(di * di + dj * dj + dk * dk));
          const int neighbour = cellIndex(ni, nj, nk);
          if (next < Values[neighbour])
          {
            Values[neighbour] = next;
            queue.push({ next, neighbour });
          }
        }
  }
}

double VolumeSizeField::sizeAt(const Eigen::Vector3d& x) const
{
  if (Values.size() == 1)
    return Values[0];
  const Eigen::Vector3d g =
    ((x - Origin) / Spacing)
      .cwiseMax(Eigen::Vector3d::Zero())
      .cwiseMin(Eigen::Vector3d(Dims[0] - 1.001, Dims[1] - 1.001, Dims[2] - 1.001));
  const int i = static_cast<int>(g.x()), j = static_cast<int>(g.y()), k = static_cast<int>(g.z());
  const double fx = g.x() - i, fy = g.y() - j, fz = g.z() - k;
  double value = 0;
  for (int dk = 0; dk <= 1; ++dk)
    for (int dj = 0; dj <= 1; ++dj)
      for (int di = 0; di <= 1; ++di)
      {
        const double w = (di ? fx : 1 - fx) * (dj ? fy : 1 - fy) * (dk ? fz : 1 - fz);
        value += w * Values[cellIndex(i + di, j + dj, k + dk)];
      }
  if (WantedAt)
  {
    const double h = WantedAt(x);
    if (h > 0 && h < value)
      value = h;
  }
  return std::min(value, Cap);
}

} // namespace afm
