#include "SizeFunction.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace afm
{

GradedSizeField::GradedSizeField(const SizeParameters& parameters)
  : parameters_(parameters)
{
  parameters_.growthRate = std::max(parameters_.growthRate, 1.01);
  parameters_.minElementSize = std::clamp(parameters_.minElementSize, 0.0, parameters_.elementSize);
  slope_ = parameters_.growthRate - 1.0;
  // A source smaller than elementSize influences a ball of radius (elementSize - h_i) / slope;
  // cells of that size for the smallest possible source keep queries to a few rings.
  const double smallest = std::max(parameters_.minElementSize, 1e-3 * parameters_.elementSize);
  cellSize_ = std::max((parameters_.elementSize - smallest) / slope_, 1e-12);
  smallestSource_ = parameters_.elementSize;
}

GradedSizeField::CellKey GradedSizeField::key(long long i, long long j, long long k) const
{
  // 21 bits per axis is ample for the few thousand cells a model spans.
  const long long mask = (1LL << 21) - 1;
  return ((i & mask) << 42) | ((j & mask) << 21) | (k & mask);
}

Eigen::Vector3i GradedSizeField::cellOf(const Eigen::Vector3d& x) const
{
  return (x / cellSize_).array().floor().cast<int>();
}

void GradedSizeField::addSizeSource(const Eigen::Vector3d& x, double h)
{
  h = std::clamp(h, parameters_.minElementSize, parameters_.elementSize);
  if (h >= parameters_.elementSize || size(x) <= h)
    return; // dominated: the field already asks for h or less here
  sources_.push_back({ x, h });
  smallestSource_ = std::min(smallestSource_, h);
  const Eigen::Vector3i c = cellOf(x);
  grid_[key(c.x(), c.y(), c.z())].push_back(static_cast<int>(sources_.size()) - 1);
}

void GradedSizeField::addCurvatureSample(const Eigen::Vector3d& x, double kappa)
{
  if (parameters_.curvatureElements <= 0 || !(std::abs(kappa) > 0))
    return;
  addSizeSource(x, 2 * M_PI / (std::abs(kappa) * parameters_.curvatureElements));
}

void GradedSizeField::addSurfaceCurvature(const ParametricSurface& surface,
                                          double u0,
                                          double u1,
                                          double v0,
                                          double v1,
                                          int samplesPerDirection)
{
  const int n = std::max(samplesPerDirection, 2);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
    {
      // Cell centres: avoids sampling exactly on poles, where the metric is singular.
      const double u = u0 + (u1 - u0) * (i + 0.5) / n;
      const double v = v0 + (v1 - v0) * (j + 0.5) / n;
      addCurvatureSample(surface.point(u, v), surface.maxAbsCurvature(u, v));
    }
}

void GradedSizeField::addCurveCurvature(const std::function<Eigen::Vector3d(double)>& curve,
                                        double t0,
                                        double t1,
                                        int samples)
{
  const int n = std::max(samples, 2);
  const double dt = 1e-4 * (t1 - t0);
  for (int i = 0; i < n; ++i)
  {
    const double t = t0 + (t1 - t0) * (i + 0.5) / n;
    const Eigen::Vector3d a = curve(t - dt), b = curve(t), c = curve(t + dt);
    const Eigen::Vector3d d1 = (c - a) / (2 * dt), d2 = (c - 2 * b + a) / (dt * dt);
    const double speed = d1.norm();
    if (speed > 0)
      addCurvatureSample(b, d1.cross(d2).norm() / (speed * speed * speed));
  }
}

double GradedSizeField::size(const Eigen::Vector3d& x) const
{
  double best = parameters_.elementSize;
  if (sources_.empty())
    return std::max(best, parameters_.minElementSize);
  const Eigen::Vector3i c = cellOf(x);
  // Sources in ring r are at least (r - 1) cells away.
  for (int r = 0;; ++r)
  {
    if (smallestSource_ + slope_ * (r - 1) * cellSize_ >= best)
      break;
    for (int i = -r; i <= r; ++i)
      for (int j = -r; j <= r; ++j)
        for (int k = -r; k <= r; ++k)
        {
          if (std::max({ std::abs(i), std::abs(j), std::abs(k) }) != r)
            continue;
          const auto it = grid_.find(key(c.x() + i, c.y() + j, c.z() + k));
          if (it == grid_.end())
            continue;
          for (int s : it->second)
          {
            const Source& src = sources_[static_cast<std::size_t>(s)];
            best = std::min(best, src.h + slope_ * (x - src.x).norm());
          }
        }
  }
  return std::max(best, parameters_.minElementSize);
}

} // namespace afm
