#include "CurveDiscretizer.h"

#include <algorithm>
#include <cmath>

namespace afm
{
namespace
{
struct Sample
{
  double t;
  Eigen::Vector3d x;
  double h;
};
} // namespace

CurveDiscretization discretizeCurve(const std::function<Eigen::Vector3d(double)>& curve,
                                    double t0,
                                    double t1,
                                    const SizeFunction& sizeField,
                                    const CurveDiscretizationOptions& options)
{
  auto sampleAt = [&](double t)
  {
    const Eigen::Vector3d x = curve(t);
    return Sample{ t, x, std::max(sizeField.size(x), 1e-300) };
  };

  // Uniform start, then bisect where a chord is long against the local size, so that both the
  // arc length and the size variation are resolved. Bounded by a sample budget.
  const int initial = 32;
  const std::size_t budget = 200000;
  std::vector<Sample> samples;
  for (int i = 0; i <= initial; ++i)
    samples.push_back(sampleAt(i == initial ? t1 : t0 + (t1 - t0) * i / initial));
  for (int pass = 0; pass < 20; ++pass)
  {
    std::vector<Sample> refined{ samples.front() };
    bool changed = false;
    for (std::size_t i = 1; i < samples.size(); ++i)
    {
      const Sample& a = samples[i - 1];
      const Sample& b = samples[i];
      const double chord = (b.x - a.x).norm();
      if (chord > 0.1 * std::min(a.h, b.h) && samples.size() + refined.size() < budget)
      {
        refined.push_back(sampleAt(0.5 * (a.t + b.t)));
        changed = true;
      }
      refined.push_back(b);
    }
    samples.swap(refined);
    if (!changed)
      break;
  }

  // Cumulative number of elements: integral of ds / h (trapezoid on 1 / h).
  std::vector<double> count(samples.size(), 0.0);
  for (std::size_t i = 1; i < samples.size(); ++i)
  {
    const double ds = (samples[i].x - samples[i - 1].x).norm();
    count[i] = count[i - 1] + 0.5 * ds * (1 / samples[i].h + 1 / samples[i - 1].h);
  }
  // A non-finite count (a curve or size field returning NaN) falls back to minSegments.
  const double total = std::isfinite(count.back()) ? count.back() : 0.0;
  const int segments = std::clamp(static_cast<int>(std::lround(total)),
                                  std::max(options.minSegments, 1),
                                  std::max(options.maxSegments, 1));

  CurveDiscretization result;
  result.parameters.push_back(t0);
  std::size_t j = 1;
  for (int k = 1; k < segments; ++k)
  {
    if (total <= 0)
    {
      result.parameters.push_back(t0 + (t1 - t0) * k / segments);
      continue;
    }
    const double target = total * k / segments;
    while (j + 1 < samples.size() && count[j] < target)
      ++j;
    const double span = count[j] - count[j - 1];
    const double w = span > 0 ? (target - count[j - 1]) / span : 0.5;
    result.parameters.push_back(samples[j - 1].t + w * (samples[j].t - samples[j - 1].t));
  }
  result.parameters.push_back(t1);
  for (double t : result.parameters)
    result.points.push_back(curve(t));
  return result;
}

std::vector<int> minimumEdgeSegments(const std::vector<EdgeLoopRole>& edges,
                                     const std::vector<std::vector<int>>& loops)
{
  std::vector<int> result(edges.size(), 1);
  for (std::size_t e = 0; e < edges.size(); ++e)
    result[e] = edges[e].collapsed ? 1 : edges[e].endsMeet ? 3 : 1;
  for (const std::vector<int>& loop : loops)
  {
    int nodes = 0;
    std::vector<std::size_t> curved;
    for (int e : loop)
    {
      if (e < 0 || static_cast<std::size_t>(e) >= edges.size())
        continue;
      const auto index = static_cast<std::size_t>(e);
      nodes += edges[index].collapsed ? 1 : result[index];
      if (!edges[index].collapsed)
        curved.push_back(index);
    }
    if (nodes >= 3 || curved.empty())
      continue;
    // Spread the missing nodes over the loop's edges (a seam, listed twice, gains twice).
    const int missing = 3 - nodes;
    const int each =
      (missing + static_cast<int>(curved.size()) - 1) / static_cast<int>(curved.size());
    for (std::size_t e : curved)
      result[e] += each;
  }
  return result;
}

} // namespace afm
