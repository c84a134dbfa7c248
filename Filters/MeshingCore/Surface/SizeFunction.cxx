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
  if (parameters_.curvatureElements <= 0)
    return;
  const int n = std::max(samplesPerDirection, 2);
  // Cell centres: avoids sampling exactly on poles, where the metric is singular.
  auto sampleGrid = [&](int nu, int nv, double& smallest)
  {
    for (int i = 0; i < nu; ++i)
      for (int j = 0; j < nv; ++j)
      {
        const double u = u0 + (u1 - u0) * (i + 0.5) / nu;
        const double v = v0 + (v1 - v0) * (j + 0.5) / nv;
        const double kappa = surface.maxAbsCurvature(u, v);
        addCurvatureSample(surface.point(u, v), kappa);
        if (std::abs(kappa) > 0)
          smallest =
            std::min(smallest, 2 * M_PI / (std::abs(kappa) * parameters_.curvatureElements));
      }
  };
  double smallest = parameters_.elementSize;
  sampleGrid(n, n, smallest);
  // A long face (a thin tube, a fillet along a long edge) is sampled along its length every
  // two curvature sizes, so that the size between samples does not grow past what its
  // curvature asks for; the total stays bounded.
  auto length = [&](bool alongU)
  {
    double longest = 0;
    for (int line = 0; line < 3; ++line)
    {
      const double w = (line + 0.5) / 3;
      double total = 0;
      Eigen::Vector3d previous;
      for (int k = 0; k <= 4 * n; ++k)
      {
        const double t = double(k) / (4 * n);
        const Eigen::Vector3d x = alongU ? surface.point(u0 + (u1 - u0) * t, v0 + (v1 - v0) * w)
                                         : surface.point(u0 + (u1 - u0) * w, v0 + (v1 - v0) * t);
        if (k > 0)
          total += (x - previous).norm();
        previous = x;
      }
      longest = std::max(longest, total);
    }
    return longest;
  };
  if (!(smallest < parameters_.elementSize))
    return;
  const double cap = 40000;
  double nu = std::max(2.0, std::ceil(length(true) / (2 * smallest)));
  double nv = std::max(2.0, std::ceil(length(false) / (2 * smallest)));
  if (!std::isfinite(nu) || !std::isfinite(nv))
    return;
  if (nu * nv > cap)
  {
    const double shrink = std::sqrt(cap / (nu * nv));
    nu = std::max(2.0, std::floor(nu * shrink));
    nv = std::max(2.0, std::floor(cap / nu));
  }
  // Only where the first grid's spacing is more than four curvature sizes (the size grows by
  // at most 1 + 2 (growthRate - 1) of the curvature size between its samples otherwise).
  if (nu > 2 * n || nv > 2 * n)
    sampleGrid(static_cast<int>(nu), static_cast<int>(nv), smallest);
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
