#include "FrontalMesher2D.h"

#include "Predicates2D.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

namespace afm
{

FrontalMesher2D::FrontalMesher2D(FaceTriangulation& mesh,
                                 const SurfaceMetric& metric,
                                 const FrontalMesherOptions& options)
  : mesh_(mesh)
  , metric_(metric)
  , options_(options)
{
}

void FrontalMesher2D::computeCircle(int t)
{
  data_.resize(std::max(data_.size(), static_cast<std::size_t>(t) + 1));
  TriangleData& d = data_[static_cast<std::size_t>(t)];
  const Triangulation2D::Triangle& tr = mesh_.tri.triangle(t);
  const Eigen::Vector2d& a = mesh_.tri.point(tr.v[0]);
  const Eigen::Vector2d& b = mesh_.tri.point(tr.v[1]);
  const Eigen::Vector2d& c = mesh_.tri.point(tr.v[2]);
  d.metric = metric_.metric((a + b + c) / 3.0);
  // Centre x (relative to a) with equal metric distance to a, b and c:
  // 2 e^T M x = e^T M e for e = b - a and e = c - a.
  const Eigen::Vector2d e1 = b - a, e2 = c - a;
  Eigen::Matrix2d system;
  system.row(0) = 2 * (d.metric * e1).transpose();
  system.row(1) = 2 * (d.metric * e2).transpose();
  const Eigen::Vector2d rhs(e1.dot(d.metric * e1), e2.dot(d.metric * e2));
  const double det = system.determinant();
  const double scale = system.row(0).norm() * system.row(1).norm();
  if (!(std::abs(det) > 1e-14 * scale))
  {
    d.center = a;
    d.radius = std::numeric_limits<double>::infinity();
    return;
  }
  const Eigen::Vector2d x = system.inverse() * rhs;
  d.center = a + x;
  d.radius = std::sqrt(x.dot(d.metric * x));
  if (!std::isfinite(d.radius))
    d.radius = std::numeric_limits<double>::infinity(); // e.g. a size field returning NaN
}

bool FrontalMesher2D::inCircle(int t, const Eigen::Vector2d& x) const
{
  const TriangleData& d = data_[static_cast<std::size_t>(t)];
  if (!std::isfinite(d.radius))
    return true;
  const Eigen::Vector2d w = x - d.center;
  return w.dot(d.metric * w) < d.radius * d.radius;
}

bool FrontalMesher2D::isFrontEdge(int t, int i) const
{
  const Triangulation2D::Triangle& tr = mesh_.tri.triangle(t);
  const int n = tr.nb[static_cast<std::size_t>(i)];
  return n < 0 || tr.constrained[static_cast<std::size_t>(i)] ||
         data_[static_cast<std::size_t>(n)].accepted;
}

int FrontalMesher2D::bestFrontEdge(int t) const
{
  // Build on the front edge closest to the target length (in the triangle's metric): its ideal
  // point is the most reliable.
  int best = -1;
  double bestScore = std::numeric_limits<double>::infinity();
  const Triangulation2D::Triangle& tr = mesh_.tri.triangle(t);
  const Eigen::Matrix2d& m = data_[static_cast<std::size_t>(t)].metric;
  for (int i = 0; i < 3; ++i)
  {
    if (!isFrontEdge(t, i))
      continue;
    const Eigen::Vector2d e =
      mesh_.tri.point(tr.v[static_cast<std::size_t>(Triangulation2D::next(i))]) -
      mesh_.tri.point(tr.v[static_cast<std::size_t>(Triangulation2D::prev(i))]);
    const double score = std::abs(std::log(std::max(e.dot(m * e), 1e-6)));
    if (score < bestScore)
    {
      bestScore = score;
      best = i;
    }
  }
  return best;
}

void FrontalMesher2D::updateQueue(int t)
{
  TriangleData& d = data_[static_cast<std::size_t>(t)];
  // Splits need no front edge: their point is not built on one.
  const bool wanted =
    mesh_.tri.triangle(t).alive && !d.accepted && (splitting_ || bestFrontEdge(t) >= 0);
  if (d.queuedKey >= 0 && (!wanted || d.queuedKey != d.radius))
  {
    queue_.erase({ d.queuedKey, t });
    d.queuedKey = -1;
  }
  if (wanted && d.queuedKey < 0)
  {
    d.queuedKey = std::isfinite(d.radius) ? d.radius : std::numeric_limits<double>::max();
    queue_.insert({ d.queuedKey, t });
  }
}

void FrontalMesher2D::retire(int t)
{
  data_[static_cast<std::size_t>(t)].accepted = true;
  updateQueue(t);
  for (int n : mesh_.tri.triangle(t).nb)
    if (n >= 0)
      updateQueue(n);
}

bool FrontalMesher2D::newPoint(int t, int i, Eigen::Vector2d& x) const
{
  const Triangulation2D::Triangle& tr = mesh_.tri.triangle(t);
  const int vp = tr.v[static_cast<std::size_t>(Triangulation2D::next(i))];
  const int vq = tr.v[static_cast<std::size_t>(Triangulation2D::prev(i))];
  const Eigen::Vector2d& p = mesh_.tri.point(vp);
  const Eigen::Vector2d& q = mesh_.tri.point(vq);
  const Eigen::Vector3d& xp = mesh_.xyz[static_cast<std::size_t>(vp)];
  const Eigen::Vector3d& xq = mesh_.xyz[static_cast<std::size_t>(vq)];
  const Eigen::Vector2d mid = 0.5 * (p + q);
  const TriangleData& d = data_[static_cast<std::size_t>(t)];

  // Direction: the metric normal of the edge, towards the triangle (it lies left of p -> q).
  Eigen::Matrix2d m = metric_.metric(mid);
  if (metric_.singular(m))
    m = d.metric; // on a pole: use the metric inside the triangle
  const Eigen::Vector2d e = q - p;
  Eigen::Vector2d n = m.inverse() * Eigen::Vector2d(-e.y(), e.x());
  const double nLength = std::sqrt(n.dot(m * n));
  if (!(nLength > 0))
    return false;
  n /= nLength;

  // Rebay's ideal distance from the edge midpoint, in target lengths; the half edge is measured
  // in 3D so that an edge collapsed to a point (a pole) counts as zero.
  const double h = metric_.size(0.5 * (xp + xq));
  const double halfEdge = 0.5 * (xq - xp).norm() / h;
  double distance;
  if (halfEdge < 0.5)
    distance = std::sqrt(1 - halfEdge * halfEdge); // legs of one target length
  else
  {
    const double rho = std::max(1 / std::sqrt(3.0), halfEdge);
    distance = rho + std::sqrt(rho * rho - halfEdge * halfEdge);
  }
  const double targetLeg = h * std::sqrt(distance * distance + halfEdge * halfEdge);

  // Stay inside the triangle's circumcircle (so the insertion destroys it): far root of
  // |mid + s n - c|_M = R in the triangle's metric.
  double sMax = std::numeric_limits<double>::infinity();
  if (std::isfinite(d.radius))
  {
    const Eigen::Vector2d w = mid - d.center;
    const double a2 = n.dot(d.metric * n), b2 = 2 * w.dot(d.metric * n);
    const double c2 = w.dot(d.metric * w) - d.radius * d.radius;
    const double disc = b2 * b2 - 4 * a2 * c2;
    if (disc > 0 && a2 > 0)
      sMax = 0.98 * (-b2 + std::sqrt(disc)) / (2 * a2);
  }

  // Correct the metric estimate so the legs have the target length on the true surface
  // (secant iterations on s; the metric varies along the way on stretched parametrizations).
  auto legError = [&](double s)
  {
    const Eigen::Vector3d y = metric_.point(metric_.clamp(mid + s * n));
    return 0.5 * ((y - xp).norm() + (y - xq).norm()) - targetLeg;
  };
  double s0 = distance, f0 = legError(s0);
  double s1 = s0 * targetLeg / std::max(f0 + targetLeg, 1e-300), f1 = legError(s1);
  for (int iteration = 0; iteration < 6 && std::abs(f1) > 1e-3 * targetLeg; ++iteration)
  {
    if (f1 == f0)
      break;
    const double s2 = s1 - f1 * (s1 - s0) / (f1 - f0);
    s0 = s1;
    f0 = f1;
    s1 = std::clamp(s2, 0.25 * distance, 4 * distance);
    f1 = legError(s1);
  }
  const double s = std::min(s1, sMax);
  if (!(s > 0) || !std::isfinite(s))
    return false;
  x = metric_.clamp(mid + s * n);
  return true;
}

bool FrontalMesher2D::spans(int t) const
{
  return mesh_.spansTurnAwayFromItsBoundary(t);
}

bool FrontalMesher2D::accepted(int t) const
{
  return splitting_ ? !spans(t) : data_[static_cast<std::size_t>(t)].radius < options_.acceptRadius;
}

bool FrontalMesher2D::splitPoint(int t, Eigen::Vector2d& x) const
{
  // The middle of the edge whose ends face most apart, moved a little into the triangle so the
  // insertion does not start on an edge. Rebay's point would sit next to the far corner.
  const int i = mesh_.mostTurningEdge(t);
  if (i < 0)
    return false;
  const Triangulation2D::Triangle& tr = mesh_.tri.triangle(t);
  const Eigen::Vector2d& a =
    mesh_.tri.point(tr.v[static_cast<std::size_t>(Triangulation2D::next(i))]);
  const Eigen::Vector2d& b =
    mesh_.tri.point(tr.v[static_cast<std::size_t>(Triangulation2D::prev(i))]);
  const Eigen::Vector2d& c = mesh_.tri.point(tr.v[static_cast<std::size_t>(i)]);
  x = metric_.clamp(0.9 * (0.5 * (a + b)) + 0.1 * c);
  return true;
}

bool FrontalMesher2D::tooClose(const Eigen::Vector2d& x, int containing, double distance) const
{
  const Eigen::Matrix2d m = metric_.metric(x);
  const double limit2 = distance * distance;
  auto check = [&](int t)
  {
    for (int v : mesh_.tri.triangle(t).v)
    {
      const Eigen::Vector2d w = mesh_.tri.point(v) - x;
      if (w.dot(m * w) < limit2)
        return true;
    }
    return false;
  };
  if (check(containing))
    return true;
  for (int n : mesh_.tri.triangle(containing).nb)
    if (n >= 0 && check(n))
      return true;
  return false;
}

FrontalMesherReport FrontalMesher2D::run()
{
  splitting_ = false;
  return advance();
}

FrontalMesherReport FrontalMesher2D::splitTrianglesAcrossTurns()
{
  // Most faces have none: look before building the circles of every triangle.
  bool any = false;
  for (int t = 0; t < mesh_.tri.triangleCount() && !any; ++t)
    any = mesh_.tri.triangle(t).alive && !mesh_.collapsed(t) && spans(t);
  if (!any)
    return {};
  splitting_ = true;
  return advance();
}

FrontalMesherReport FrontalMesher2D::advance()
{
  FrontalMesherReport report;
  queue_.clear(); // a round that stopped early leaves entries the fresh data_ below would orphan
  data_.assign(static_cast<std::size_t>(mesh_.tri.triangleCount()), TriangleData());
  data_.reserve(4 * data_.size() + 1024);
  std::size_t unaccepted = 0;
  for (int t = 0; t < mesh_.tri.triangleCount(); ++t)
    if (mesh_.tri.triangle(t).alive)
    {
      computeCircle(t);
      data_[static_cast<std::size_t>(t)].accepted = accepted(t);
      unaccepted += data_[static_cast<std::size_t>(t)].accepted ? 0 : 1;
    }
  // A split halves a triangle across a turn; its halves may need a split or two more. The
  // bound keeps a round short whatever the surface does (a fold makes slivers that all span).
  const std::size_t splitBudget = 8 * unaccepted + 100;
  for (int t = 0; t < mesh_.tri.triangleCount(); ++t)
    if (mesh_.tri.triangle(t).alive)
      updateQueue(t);

  while (!queue_.empty())
  {
    if (report.inserted >= options_.maxPoints)
    {
      report.reachedPointLimit = true;
      break;
    }
    if (splitting_ && report.inserted >= splitBudget)
      break; // the triangles left unsplit are valid, only coarser across the turn
    const int t = queue_.begin()->second;
    // A triangle across a turn of the surface is split where it strays most from it; its point
    // may come closer to the others (a thin rod: the size is about its half circumference).
    const int edge = bestFrontEdge(t);
    Eigen::Vector2d x;
    int containing = -1;
    if (splitting_ ? splitPoint(t, x) : edge >= 0 && newPoint(t, edge, x))
      containing = mesh_.tri.locate(x, t, 1000);
    const double spacing = splitting_ ? 0.5 * options_.minPointDistance : options_.minPointDistance;
    Triangulation2D::Insertion insertion;
    const bool inserted = containing >= 0 && !tooClose(x, containing, spacing) &&
                          mesh_.tri.insert(
                            x,
                            containing,
                            [&](int n) { return inCircle(n, x); },
                            insertion,
                            -1,
                            [&](const std::vector<Triangulation2D::CavityEdge>& fan)
                            { return !mesh_.fanTangles(fan, x, metric_); });
    if (!inserted)
    {
      ++report.rejected;
      retire(t);
      continue;
    }
    ++report.inserted;
    mesh_.registerVertex(insertion.vertex, metric_);
    for (int r : insertion.removed)
    {
      TriangleData& d = data_[static_cast<std::size_t>(r)];
      if (d.queuedKey >= 0)
        queue_.erase({ d.queuedKey, r });
      d.queuedKey = -1;
    }
    for (int c : insertion.created)
    {
      computeCircle(c);
      data_[static_cast<std::size_t>(c)].accepted = accepted(c);
    }
    for (int c : insertion.created)
    {
      updateQueue(c);
      for (int n : mesh_.tri.triangle(c).nb)
        if (n >= 0)
          updateQueue(n);
    }
    // The chosen triangle must leave the queue, or the loop could pick it forever.
    if (mesh_.tri.triangle(t).alive)
      retire(t);
  }
  return report;
}

} // namespace afm
