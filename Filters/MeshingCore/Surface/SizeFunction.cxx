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
}

void GradedSizeField::addSizeSource(const Eigen::Vector3d& x, double h)
{
  h = std::min(std::max(h, std::max(parameters_.minElementSize, sourceFloor_)),
               parameters_.elementSize);
  if (h >= parameters_.elementSize || size(x) <= h)
    return; // dominated: the field already asks for h or less here
  sources_.push_back({ x, h });
  if (sources_.size() - indexed_ >= 64)
    indexTail();
}

void GradedSizeField::indexTail()
{
  blocks_.push_back({ static_cast<int>(indexed_), static_cast<int>(sources_.size()), {} });
  while (blocks_.size() >= 2)
  {
    const Block& last = blocks_.back();
    const Block& before = blocks_[blocks_.size() - 2];
    if (before.end - before.begin > 2 * (last.end - last.begin))
      break;
    const int end = last.end;
    blocks_.pop_back();
    blocks_.back().end = end;
  }
  // Only the last block is new or merged: build its tree.
  Block& block = blocks_.back();
  order_.resize(sources_.size());
  for (int i = block.begin; i < block.end; ++i)
    order_[static_cast<std::size_t>(i)] = i;
  block.nodes.clear();
  build(block.nodes, block.begin, block.end);
  indexed_ = sources_.size();
}

int GradedSizeField::build(std::vector<Node>& nodes, int begin, int end)
{
  Node node;
  node.box.setEmpty();
  node.minH = parameters_.elementSize;
  for (int i = begin; i < end; ++i)
  {
    const Source& s = sources_[static_cast<std::size_t>(order_[i])];
    node.box.extend(s.x);
    node.minH = std::min(node.minH, s.h);
  }
  node.left = node.right = -1;
  node.begin = begin;
  node.end = end;
  const int index = static_cast<int>(nodes.size());
  nodes.push_back(node);
  if (end - begin > 8)
  {
    // Median split on the longest side; nth_element keeps it O(n log n) overall.
    int axis;
    node.box.sizes().maxCoeff(&axis);
    const int middle = (begin + end) / 2;
    std::nth_element(order_.begin() + begin,
                     order_.begin() + middle,
                     order_.begin() + end,
                     [&](int a, int b)
                     {
                       return sources_[static_cast<std::size_t>(a)].x[axis] <
                              sources_[static_cast<std::size_t>(b)].x[axis];
                     });
    const int left = build(nodes, begin, middle);
    const int right = build(nodes, middle, end);
    nodes[static_cast<std::size_t>(index)].left = left;
    nodes[static_cast<std::size_t>(index)].right = right;
  }
  return index;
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

void GradedSizeField::searchBlock(const Block& block, const Eigen::Vector3d& x, double& best) const
{
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0)
  {
    const Node& node = block.nodes[static_cast<std::size_t>(stack[--top])];
    // No source below this node gives less than its smallest h plus the slope times the
    // distance to its box.
    if (node.minH + slope_ * node.box.exteriorDistance(x) >= best)
      continue;
    if (node.left < 0)
    {
      for (int i = node.begin; i < node.end; ++i)
      {
        const Source& s = sources_[static_cast<std::size_t>(order_[static_cast<std::size_t>(i)])];
        best = std::min(best, s.h + slope_ * (x - s.x).norm());
      }
      continue;
    }
    const Node& l = block.nodes[static_cast<std::size_t>(node.left)];
    const Node& r = block.nodes[static_cast<std::size_t>(node.right)];
    // The nearer child last, so that it is searched first.
    const bool leftFirst = l.box.exteriorDistance(x) <= r.box.exteriorDistance(x);
    stack[top++] = leftFirst ? node.right : node.left;
    stack[top++] = leftFirst ? node.left : node.right;
  }
}

double GradedSizeField::size(const Eigen::Vector3d& x) const
{
  double best = parameters_.elementSize;
  for (const Block& block : blocks_)
    searchBlock(block, x, best);
  for (std::size_t i = indexed_; i < sources_.size(); ++i)
    best = std::min(best, sources_[i].h + slope_ * (x - sources_[i].x).norm());
  return std::max(best, parameters_.minElementSize);
}

} // namespace afm
