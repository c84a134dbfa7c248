#include "FaceMesher.h"

#include "BoundaryLoops.h"
#include "ConstrainedDelaunay2D.h"
#include "EdgeSwap2D.h"
#include "FaceTriangulation.h"
#include "MeshSmoother2D.h"
#include "Predicates2D.h"
#include "SurfaceMetric.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

namespace afm
{
namespace
{
constexpr int kFirstBoundaryVertex = 3; // vertices 0..2: the CDT's bounding triangle

// Number of uv pieces for a degenerate segment (a, b) (one 3D point): as many as the target
// size fits along the parallel segment one element height inside the face, so that the fan
// of triangles around the pole is well shaped.
int degenerateSubdivisions(const SurfaceMetric& metric,
                           const Eigen::Vector2d& a,
                           const Eigen::Vector2d& b,
                           double uvExtent)
{
  const Eigen::Vector2d d = b - a;
  const Eigen::Vector2d inward = Eigen::Vector2d(-d.y(), d.x()).normalized();
  const Eigen::Vector2d mid = 0.5 * (a + b);
  const Eigen::Vector3d pole = metric.point(a);
  const double h = metric.size(pole);
  const double height = 0.5 * std::sqrt(3.0) * h;
  auto distance = [&](double offset)
  { return (metric.point(metric.clamp(mid + offset * inward)) - pole).norm(); };
  double lo = 0, hi = 1e-9 * uvExtent;
  for (int i = 0; i < 80 && distance(hi) < height && hi < uvExtent; ++i)
  {
    lo = hi;
    hi *= 2;
  }
  hi = std::min(hi, uvExtent);
  for (int i = 0; i < 50; ++i)
  {
    const double m = 0.5 * (lo + hi);
    (distance(m) < height ? lo : hi) = m;
  }
  const int samples = 64;
  double length = 0;
  Eigen::Vector3d previous = metric.point(metric.clamp(a + hi * inward));
  for (int i = 1; i <= samples; ++i)
  {
    const Eigen::Vector3d x =
      metric.point(metric.clamp(a + d * (double(i) / samples) + hi * inward));
    length += (x - previous).norm();
    previous = x;
  }
  return std::clamp(static_cast<int>(std::lround(length / h)), 1, 1000);
}

struct BoundaryPoints
{
  std::vector<Eigen::Vector2d> uv;
  std::vector<int> id;
  std::vector<std::array<int, 2>> segments;
  std::vector<Eigen::Vector2d> degenerateDirection; // zero off degenerate edges
};

// True when the whole uv segment maps to the 3D point of its ends (a pole or apex), as opposed
// to a closed edge discretized with a single segment.
bool degenerateOnSurface(const SurfaceMetric& metric,
                         const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b)
{
  const Eigen::Vector3d pa = metric.point(a);
  const double tolerance = 1e-6 * metric.size(pa);
  for (double t : { 0.25, 0.5, 0.75, 1.0 })
    if ((metric.point(a + t * (b - a)) - pa).norm() > tolerance)
      return false;
  return true;
}

bool collectBoundary(const std::vector<BoundaryLoop>& loops,
                     const SurfaceMetric& metric,
                     BoundaryPoints& result,
                     std::string& message)
{
  Eigen::Vector2d lo = loops[0][0].uv, hi = lo;
  for (const BoundaryLoop& loop : loops)
    for (const BoundaryNode& node : loop)
    {
      lo = lo.cwiseMin(node.uv);
      hi = hi.cwiseMax(node.uv);
    }
  const double extent = (hi - lo).norm();
  for (const BoundaryLoop& loop : loops)
  {
    const int first = static_cast<int>(result.uv.size());
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      const BoundaryNode& a = loop[i];
      const BoundaryNode& b = loop[(i + 1) % loop.size()];
      result.uv.push_back(a.uv);
      result.id.push_back(a.id);
      if (a.id != b.id)
        continue;
      if (!degenerateOnSurface(metric, a.uv, b.uv))
      {
        std::ostringstream out;
        out << "consecutive boundary nodes share id " << a.id << " but the surface between uv ("
            << a.uv.transpose() << ") and (" << b.uv.transpose()
            << ") is not one point: a closed edge needs at least three segments";
        message = out.str();
        return false;
      }
      const int pieces = degenerateSubdivisions(metric, a.uv, b.uv, extent);
      for (int k = 1; k < pieces; ++k)
      {
        result.uv.push_back(a.uv + (b.uv - a.uv) * (double(k) / pieces));
        result.id.push_back(a.id);
      }
    }
    const int count = static_cast<int>(result.uv.size()) - first;
    for (int k = 0; k < count; ++k)
      result.segments.push_back({ { first + k, first + (k + 1) % count } });
  }
  result.degenerateDirection.assign(result.uv.size(), Eigen::Vector2d::Zero());
  for (const auto& s : result.segments)
  {
    const auto a = static_cast<std::size_t>(s[0]), b = static_cast<std::size_t>(s[1]);
    if (result.id[a] == result.id[b])
      result.degenerateDirection[a] = result.degenerateDirection[b] =
        (result.uv[b] - result.uv[a]).normalized();
  }
  return true;
}

// The size the boundary spacing implies: each node asks for the mean 3D length of its segments,
// graded with the given rate, capped a few coarsest spacings away so queries stay local.
GradedSizeField boundarySizeField(const BoundaryPoints& boundary,
                                  const SurfaceMetric& metric,
                                  double growthRate)
{
  std::vector<double> spacing(boundary.uv.size(), 0.0);
  std::vector<int> count(boundary.uv.size(), 0);
  std::vector<Eigen::Vector3d> xyz;
  for (const Eigen::Vector2d& uv : boundary.uv)
    xyz.push_back(metric.point(uv));
  double coarsest = 0;
  for (const auto& s : boundary.segments)
  {
    const double length =
      (xyz[static_cast<std::size_t>(s[0])] - xyz[static_cast<std::size_t>(s[1])]).norm();
    if (boundary.id[static_cast<std::size_t>(s[0])] == boundary.id[static_cast<std::size_t>(s[1])])
      continue; // degenerate segment: one 3D point
    coarsest = std::max(coarsest, length);
    for (int v : s)
    {
      spacing[static_cast<std::size_t>(v)] += length;
      ++count[static_cast<std::size_t>(v)];
    }
  }
  // A seam node appears twice in uv. The surface path between its copies goes once around the
  // periodic direction; fewer than about 3.5 elements around it leave no room for interior
  // nodes that would not join both copies, so ask for smaller ones there.
  std::vector<std::pair<Eigen::Vector3d, double>> seamSources;
  std::map<int, std::vector<std::size_t>> copies;
  for (std::size_t v = 0; v < boundary.uv.size(); ++v)
    if (boundary.degenerateDirection[v].isZero())
      copies[boundary.id[v]].push_back(v);
  for (const auto& [id, nodes] : copies)
  {
    if (nodes.size() != 2)
      continue;
    const Eigen::Vector2d& a = boundary.uv[nodes[0]];
    const Eigen::Vector2d& b = boundary.uv[nodes[1]];
    double around = 0;
    Eigen::Vector3d previous = metric.point(a);
    for (int k = 1; k <= 16; ++k)
    {
      const Eigen::Vector3d x = metric.point(a + (b - a) * (k / 16.0));
      around += (x - previous).norm();
      previous = x;
    }
    const double h = around / 3.5;
    if (h < 0.9 * metric.size(xyz[nodes[0]]))
      seamSources.emplace_back(xyz[nodes[0]], h);
  }

  SizeParameters parameters;
  parameters.elementSize = std::max(4 * coarsest, 1e-300);
  parameters.growthRate = growthRate;
  GradedSizeField field(parameters);
  for (std::size_t v = 0; v < xyz.size(); ++v)
  {
    // Spacing no finer than the size field asks for needs no source: the field rules there.
    const double h = count[v] > 0 ? spacing[v] / count[v] : 0.0;
    if (count[v] > 0 && h < 0.9 * metric.size(xyz[v]))
      field.addSizeSource(xyz[v], h);
  }
  for (const auto& [x, h] : seamSources)
    field.addSizeSource(x, h);
  return field;
}

FaceMesh failure(FaceMeshStatus status, const std::string& message)
{
  FaceMesh mesh;
  mesh.status = status;
  mesh.message = message;
  return mesh;
}
} // namespace

std::size_t FaceMesh::interiorNodeCount() const
{
  return static_cast<std::size_t>(std::count_if(
    nodes.begin(), nodes.end(), [](const FaceMeshNode& n) { return n.boundaryId < 0; }));
}

FaceMesh meshFace(const ParametricSurface& surface,
                  const SizeFunction& sizeField,
                  const std::vector<BoundaryLoop>& inputLoops,
                  const FaceMesherOptions& options)
{
  std::vector<BoundaryLoop> loops = inputLoops;
  std::string message;
  if (!normalizeLoops(loops, message) || !validateLoops(loops, message))
    return failure(FaceMeshStatus::InvalidInput, message);

  const SurfaceMetric boundaryMetric(surface, sizeField);
  BoundaryPoints boundary;
  if (!collectBoundary(loops, boundaryMetric, boundary, message))
    return failure(FaceMeshStatus::InvalidInput, message);
  const GradedSizeField boundarySizes =
    boundarySizeField(boundary, boundaryMetric, options.boundaryGrowthRate);
  const SurfaceMetric metric(
    surface, sizeField, options.boundaryGrowthRate > 1 ? &boundarySizes : nullptr);

  FaceTriangulation mesh;
  if (!buildConstrainedDelaunay(boundary.uv, boundary.segments, mesh.tri, message))
    return failure(FaceMeshStatus::InvalidInput, message);
  // The bounding triangle's vertices lie far outside the face: never evaluate the surface there.
  for (int v = 0; v < mesh.tri.pointCount(); ++v)
  {
    const bool input = v >= kFirstBoundaryVertex;
    mesh.xyz.push_back(input ? metric.point(mesh.tri.point(v)) : Eigen::Vector3d::Zero());
    mesh.key.push_back(input ? boundary.id[static_cast<std::size_t>(v - kFirstBoundaryVertex)]
                             : -1 - v);
    mesh.movable.push_back(false);
    mesh.sharedKey.push_back(false);
  }
  mesh.markSharedKeys();
  FrontalMesher2D frontal(mesh, metric, options.frontal);
  const FrontalMesherReport report = frontal.run();
  if (report.reachedPointLimit)
    return failure(FaceMeshStatus::Failed, "interior point limit reached");

  for (int round = 0; round < options.optimizationRounds; ++round)
  {
    const int swaps = swapEdgesForQuality(mesh);
    const int moves = smoothInteriorNodes(mesh, metric, 1);
    if (swaps == 0 && moves == 0)
      break;
  }
  swapEdgesForQuality(mesh);

  mesh.countKeyEdges();
  FaceMesh result;
  std::vector<int> nodeOf(static_cast<std::size_t>(mesh.tri.pointCount()), -1);
  for (std::size_t k = 0; k < boundary.uv.size(); ++k)
  {
    nodeOf[k + kFirstBoundaryVertex] = static_cast<int>(k);
    result.nodes.push_back({ boundary.uv[k],
                             mesh.xyz[k + kFirstBoundaryVertex],
                             boundary.id[k],
                             boundary.degenerateDirection[k] });
  }
  for (int t = 0; t < mesh.tri.triangleCount(); ++t)
  {
    const Triangulation2D::Triangle& tr = mesh.tri.triangle(t);
    if (!tr.alive || mesh.collapsed(t))
      continue;
    if (mesh.repeatsNode(tr.v[0], tr.v[1], tr.v[2]))
    {
      std::ostringstream out;
      out << "a triangle joins two copies of one boundary node (seam or degenerate edge) near uv ("
          << mesh.tri.point(tr.v[0]).transpose() << "): the boundary is too coarse for this face";
      return failure(FaceMeshStatus::Failed, out.str());
    }
    if (mesh.tangled(tr.v[0], tr.v[1], tr.v[2]))
    {
      std::ostringstream out;
      out << "two triangles claim one edge across a seam or around a pole near uv ("
          << mesh.tri.point(tr.v[0]).transpose() << "): the boundary is too coarse for this face";
      return failure(FaceMeshStatus::Failed, out.str());
    }
    if (!(mesh.tri.orientation(t) > 0))
      return failure(FaceMeshStatus::Failed, "internal error: an inverted uv triangle");
    std::array<int, 3> triangle{};
    std::array<bool, 3> onBoundary{};
    for (int k = 0; k < 3; ++k)
    {
      const int v = tr.v[static_cast<std::size_t>(k)];
      int& node = nodeOf[static_cast<std::size_t>(v)];
      if (node < 0)
      {
        node = static_cast<int>(result.nodes.size());
        result.nodes.push_back({ mesh.tri.point(v),
                                 mesh.xyz[static_cast<std::size_t>(v)],
                                 -1,
                                 Eigen::Vector2d::Zero() });
      }
      triangle[static_cast<std::size_t>(k)] = node;
      // Edge (v_k, v_k+1) is the edge opposite v_k+2.
      onBoundary[static_cast<std::size_t>(k)] =
        tr.constrained[static_cast<std::size_t>(Triangulation2D::prev(k))];
    }
    result.triangles.push_back(triangle);
    result.onBoundary.push_back(onBoundary);
  }
  if (result.triangles.empty())
    return failure(FaceMeshStatus::Failed, "no triangle inside the boundary");
  result.status = FaceMeshStatus::Ok;
  return result;
}

} // namespace afm
