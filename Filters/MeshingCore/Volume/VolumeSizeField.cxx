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
  // coarse triangles, a fine cavity close to a coarse outer shell). The growth rate's slope would
  // then ask for elements far smaller than the coarse triangles right at them, and the fine
  // front would fill the room those triangles' own elements need. So the sources that pull the
  // field below half a surface node's own size grade faster, each as much as that node needs;
  // the rest of the solid keeps the growth rate (one small feature does not coarsen it all).
  // What a surface node can expect: its own size, or less where the outside function asks so.
  std::vector<double> expected(points.size(), 0.0);
  for (std::size_t n = 0; n < points.size(); ++n)
  {
    const double size = count[n] > 0 ? std::min(Cap, sum[n] / count[n]) : 0.0;
    Sources.push_back({ points[n], size, Slope });
    const double h = wanted && size > 0 ? wanted(points[n]) : size;
    expected[n] = h > 0 ? std::min(size, h) : size;
  }
  if (wantedSamples)
    for (const auto& [x, h] : *wantedSamples)
      if (h > 0 && h < Cap)
        Sources.push_back({ x, h, Slope });
  BaseSlope = Slope;
  SourceOf.assign(Values.size(), -1);
  for (int attempt = 0;; ++attempt)
  {
    propagate();
    if (attempt >= 16 || !steepenSourcesUndercutting(points, expected))
      break;
  }
  Minimum = *std::min_element(Values.begin(), Values.end());
}

// Raises the slope of every source whose value at a grid node around a surface node is below
// half what that node expects, enough to lift it there (doubling at least, at most 8).
bool VolumeSizeField::steepenSourcesUndercutting(const std::vector<Eigen::Vector3d>& points,
                                                 const std::vector<double>& expected)
{
  constexpr double keptFraction = 0.5;
  constexpr double largestSlope = 8.0;
  std::vector<double> raised(Sources.size(), 0.0);
  std::array<int, 8> index;
  std::array<double, 8> weight;
  for (std::size_t n = 0; n < points.size(); ++n)
  {
    const double floor = keptFraction * expected[n];
    if (expected[n] == 0 || sizeAt(points[n]) >= floor)
      continue;
    corners(points[n], index, weight);
    for (const int g : index)
    {
      const int s = SourceOf[g];
      if (s < 0 || Values[g] >= floor || Sources[s].slope >= largestSlope)
        continue;
      // The value grew by slope * (path length) from the source: the slope that lifts it to
      // the floor along the same path.
      const Source& source = Sources[s];
      const double grown = Values[g] - source.size;
      const double needed = grown > 0 ? source.slope * (floor - source.size) / grown : largestSlope;
      raised[s] = std::max(raised[s], std::max(needed, 2 * std::max(source.slope, 0.025)));
    }
  }
  bool steepened = false;
  for (std::size_t s = 0; s < Sources.size(); ++s)
    if (raised[s] > 0)
    {
      Sources[s].slope = std::min(largestSlope, raised[s]);
      Slope = std::max(Slope, Sources[s].slope);
      steepened = true;
    }
  return steepened;
}

// Seeds the grid nodes of each source's cell with its graded value, then propagates
// h(x) = min_i (h_i + s_i |x - x_i|) over the grid, each node growing at its source's slope.
void VolumeSizeField::propagate()
{
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> queue;
  std::fill(SourceOf.begin(), SourceOf.end(), -1);
  if (Wanted.empty())
    std::fill(Values.begin(), Values.end(), Cap);
  else
  {
    Values = Wanted;
    for (std::size_t index = 0; index < Values.size(); ++index)
      if (Values[index] < Cap)
        queue.push({ Values[index], static_cast<int>(index) });
  }
  for (std::size_t s = 0; s < Sources.size(); ++s)
  {
    const Source& source = Sources[s];
    if (source.size == 0)
      continue;
    const Eigen::Vector3d g = (source.position - Origin) / Spacing;
    const int i0 = static_cast<int>(std::floor(g.x())), j0 = static_cast<int>(std::floor(g.y())),
              k0 = static_cast<int>(std::floor(g.z()));
    if (i0 < 0 || j0 < 0 || k0 < 0 || i0 + 1 >= Dims[0] || j0 + 1 >= Dims[1] || k0 + 1 >= Dims[2])
      continue; // outside the grid (an outside sample)
    for (int dk = 0; dk <= 1; ++dk)
      for (int dj = 0; dj <= 1; ++dj)
        for (int di = 0; di <= 1; ++di)
        {
          const int i = i0 + di, j = j0 + dj, k = k0 + dk;
          const Eigen::Vector3d node = Origin + Spacing * Eigen::Vector3d(i, j, k);
          const double value = source.size + source.slope * (node - source.position).norm();
          const int index = cellIndex(i, j, k);
          if (value < Values[index])
          {
            Values[index] = value;
            SourceOf[index] = static_cast<int>(s);
            queue.push({ value, index });
          }
        }
  }
  while (!queue.empty())
  {
    const auto [value, index] = queue.top();
    queue.pop();
    if (value > Values[index])
      continue;
    const int source = SourceOf[index];
    const double slope = source < 0 ? BaseSlope : Sources[source].slope;
    const int i = index % Dims[0], j = (index / Dims[0]) % Dims[1], k = index / (Dims[0] * Dims[1]);
    for (int dk = -1; dk <= 1; ++dk)
      for (int dj = -1; dj <= 1; ++dj)
        for (int di = -1; di <= 1; ++di)
        {
          const int ni = i + di, nj = j + dj, nk = k + dk;
          if (ni < 0 || nj < 0 || nk < 0 || ni >= Dims[0] || nj >= Dims[1] || nk >= Dims[2])
            continue;
          const double next =
            value + slope * Spacing * std::sqrt(double(di * di + dj * dj + dk * dk));
          const int neighbour = cellIndex(ni, nj, nk);
          if (next < Values[neighbour])
          {
            Values[neighbour] = next;
            SourceOf[neighbour] = source;
            queue.push({ next, neighbour });
          }
        }
  }
}

void VolumeSizeField::corners(const Eigen::Vector3d& x,
                              std::array<int, 8>& index,
                              std::array<double, 8>& weight) const
{
  const Eigen::Vector3d g =
    ((x - Origin) / Spacing)
      .cwiseMax(Eigen::Vector3d::Zero())
      .cwiseMin(Eigen::Vector3d(Dims[0] - 1.001, Dims[1] - 1.001, Dims[2] - 1.001));
  const int i = static_cast<int>(g.x()), j = static_cast<int>(g.y()), k = static_cast<int>(g.z());
  const double fx = g.x() - i, fy = g.y() - j, fz = g.z() - k;
  int c = 0;
  for (int dk = 0; dk <= 1; ++dk)
    for (int dj = 0; dj <= 1; ++dj)
      for (int di = 0; di <= 1; ++di, ++c)
      {
        weight[c] = (di ? fx : 1 - fx) * (dj ? fy : 1 - fy) * (dk ? fz : 1 - fz);
        index[c] = cellIndex(i + di, j + dj, k + dk);
      }
}

double VolumeSizeField::sizeAt(const Eigen::Vector3d& x) const
{
  if (Values.size() == 1)
    return Values[0];
  std::array<int, 8> index;
  std::array<double, 8> weight;
  corners(x, index, weight);
  double value = 0;
  for (int c = 0; c < 8; ++c)
    value += weight[c] * Values[index[c]];
  if (WantedAt)
  {
    const double h = WantedAt(x);
    if (h > 0 && h < value)
      value = h;
  }
  return std::min(value, Cap);
}

} // namespace afm
