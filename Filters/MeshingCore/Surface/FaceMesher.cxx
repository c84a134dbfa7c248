#include "FaceMesher.h"

#include "BoundaryLoops.h"
#include "ConstrainedDelaunay2D.h"
#include "EdgeSwap2D.h"
#include "FaceTriangulation.h"
#include "MeshSmoother2D.h"
#include "NodeRemoval2D.h"
#include "ParameterDistortion.h"
#include "Predicates2D.h"
#include "ProjectedSurface.h"
#include "SurfaceMetric.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <sstream>

namespace afm
{
namespace
{
constexpr int kFirstBoundaryVertex = 3; // vertices 0..2: the CDT's bounding triangle

// How a degenerate segment (a, b) (one 3D point, a pole or apex) is split into uv pieces, and
// where the fan around it is pinned.
struct DegenerateSplit
{
  int pieces = 1;
  /// Interior points, one above the middle of each piece, when the size alone would leave a fan
  /// triangle spanning more than a quarter turn around the pole (see splitDegenerateSegment).
  std::vector<Eigen::Vector2d> fanPoints;
};

// Largest sagitta-to-chord ratio of a fan triangle's outer edge around a pole: tan(theta / 4) / 2
// for a turn theta, 0.25 at about 106 degrees.
constexpr double kMaxFanSagitta = 0.25;

// The pieces of a degenerate segment (a, b): as many as the target size fits along the parallel
// segment one element height inside the face, so that the fan of triangles around the pole is
// well shaped; and at least so many that no piece turns more than about a quarter turn around
// the pole. Where the size field is floored at a sharp apex the size alone can give a single
// piece over a half turn: its fan triangle then joins two nodes half a turn apart through the
// axis, the same flat triangle the face's other half (a cone split in two along its lines)
// makes from the other side. There the frontal mesher is not asked to find the fan nodes: a
// point above the middle of each piece, as far from the pole as the nearest other boundary node
// (or one element height), pins the fan.
DegenerateSplit splitDegenerateSegment(const SurfaceMetric& metric,
                                       const Eigen::Vector2d& a,
                                       const Eigen::Vector2d& b,
                                       double uvExtent,
                                       double nearestBoundaryDistance)
{
  const Eigen::Vector2d d = b - a;
  const Eigen::Vector2d inward = Eigen::Vector2d(-d.y(), d.x()).normalized();
  const Eigen::Vector3d pole = metric.point(a);
  const double h = metric.size(pole);
  const double height = 0.5 * std::sqrt(3.0) * h;
  // The uv offset inward from the segment's middle at which the surface is `distance` from the
  // pole.
  auto offsetAt = [&](double wanted)
  {
    const Eigen::Vector2d mid = 0.5 * (a + b);
    auto distance = [&](double offset)
    { return (metric.point(metric.clamp(mid + offset * inward)) - pole).norm(); };
    double lo = 0, hi = 1e-9 * uvExtent;
    for (int i = 0; i < 80 && distance(hi) < wanted && hi < uvExtent; ++i)
    {
      lo = hi;
      hi *= 2;
    }
    hi = std::min(hi, uvExtent);
    for (int i = 0; i < 50; ++i)
    {
      const double m = 0.5 * (lo + hi);
      (distance(m) < wanted ? lo : hi) = m;
    }
    return hi;
  };
  auto ring = [&](double t, double offset)
  { return metric.point(metric.clamp(a + d * t + offset * inward)); };

  const double heightOffset = offsetAt(height);
  const int samples = 64;
  double length = 0;
  Eigen::Vector3d previous = ring(0, heightOffset);
  for (int i = 1; i <= samples; ++i)
  {
    const Eigen::Vector3d x = ring(double(i) / samples, heightOffset);
    length += (x - previous).norm();
    previous = x;
  }
  DegenerateSplit split;
  split.pieces = std::clamp(static_cast<int>(std::lround(length / h)), 1, 1000);

  const double fanOffset = offsetAt(std::min(height, nearestBoundaryDistance));
  auto turnsTooFar = [&](int pieces)
  {
    for (int k = 0; k < pieces; ++k)
    {
      const Eigen::Vector3d x0 = ring(double(k) / pieces, fanOffset);
      const Eigen::Vector3d x1 = ring(double(k + 1) / pieces, fanOffset);
      const Eigen::Vector3d xm = ring((k + 0.5) / pieces, fanOffset);
      if ((xm - 0.5 * (x0 + x1)).norm() > kMaxFanSagitta * (x1 - x0).norm())
        return true;
    }
    return false;
  };
  int fanPieces = split.pieces;
  while (fanPieces < 64 && turnsTooFar(fanPieces))
    ++fanPieces;
  // The frontal mesher may still join two pieces in one fan triangle, as the metric shrinks
  // towards the pole: a drill point's two pieces over its half turn became the flat triangle
  // through the axis, which the other half makes too. Two pieces that one triangle could join
  // over too wide a turn are pinned as well.
  if (fanPieces > split.pieces || (split.pieces == 2 && turnsTooFar(1)))
  {
    split.pieces = fanPieces;
    for (int k = 0; k < fanPieces; ++k)
      split.fanPoints.push_back(metric.clamp(a + d * ((k + 0.5) / fanPieces) + fanOffset * inward));
  }
  return split;
}

struct BoundaryPoints
{
  std::vector<Eigen::Vector2d> uv;
  std::vector<int> id;
  std::vector<std::array<int, 2>> segments;
  std::vector<Eigen::Vector2d> degenerateDirection; // zero off degenerate edges
  std::vector<Eigen::Vector2d> fanPoints;           // interior points pinning pole fans
};

// True when the whole uv segment maps to the 3D point of its ends (a pole or apex), as opposed
// to a closed edge discretized with a single segment.
bool degenerateOnSurface(const SurfaceMetric& metric,
                         const Eigen::Vector2d& a,
                         const Eigen::Vector2d& b,
                         double nodeTolerance = 0)
{
  const Eigen::Vector3d pa = metric.point(a);
  const double tolerance = std::max(1e-6 * metric.size(pa), nodeTolerance);
  for (double t : { 0.25, 0.5, 0.75, 1.0 })
    if ((metric.point(a + t * (b - a)) - pa).norm() > tolerance)
      return false;
  return true;
}

// A run of three or more consecutive copies of one node (a pole edge next to seam ends on the
// pole line, or a pcurve overshooting past the seam) may fold back on the pole line, which the
// loop checks take for a loop touching itself. Every point of a degenerate line is the node, so
// the run is one degenerate segment from its first copy to its last (or one node if they meet).
void simplifyDegenerateRuns(std::vector<BoundaryLoop>& loops, const SurfaceMetric& metric)
{
  for (BoundaryLoop& loop : loops)
  {
    const std::size_t n = loop.size();
    if (n < 4)
      continue;
    // Start just after a change of id, so that no run wraps around the end.
    std::size_t start = n;
    for (std::size_t i = 0; i < n; ++i)
      if (loop[i].id != loop[(i + n - 1) % n].id)
      {
        start = i;
        break;
      }
    if (start == n)
      continue; // one id only
    BoundaryLoop result;
    for (std::size_t k = 0; k < n;)
    {
      const BoundaryNode& first = loop[(start + k) % n];
      std::size_t length = 1;
      while (k + length < n && loop[(start + k + length) % n].id == first.id)
        ++length;
      const BoundaryNode& last = loop[(start + k + length - 1) % n];
      bool degenerate = length >= 3;
      for (std::size_t j = 1; degenerate && j < length; ++j)
        degenerate = degenerateOnSurface(metric, first.uv, loop[(start + k + j) % n].uv);
      if (degenerate)
      {
        result.push_back(first);
        if (last.uv != first.uv)
          result.push_back(last);
      }
      else
        for (std::size_t j = 0; j < length; ++j)
          result.push_back(loop[(start + k + j) % n]);
      k += length;
    }
    loop.swap(result);
  }
}

// Distance from node's 3D point to the nearest boundary node with another id.
double nearestOtherNode(const std::vector<BoundaryLoop>& loops,
                        const SurfaceMetric& metric,
                        const BoundaryNode& node)
{
  const Eigen::Vector3d x = metric.point(node.uv);
  double nearest = std::numeric_limits<double>::infinity();
  for (const BoundaryLoop& loop : loops)
    for (const BoundaryNode& other : loop)
      if (other.id != node.id)
        nearest = std::min(nearest, (metric.point(other.uv) - x).norm());
  return nearest;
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
      if (!degenerateOnSurface(metric, a.uv, b.uv, a.tolerance))
      {
        std::ostringstream out;
        out << "consecutive boundary nodes share id " << a.id << " but the surface between uv ("
            << a.uv.transpose() << ") and (" << b.uv.transpose()
            << ") is not one point: a closed edge needs at least three segments";
        message = out.str();
        return false;
      }
      const DegenerateSplit split =
        splitDegenerateSegment(metric, a.uv, b.uv, extent, nearestOtherNode(loops, metric, a));
      const int pieces = split.pieces;
      result.fanPoints.insert(
        result.fanPoints.end(), split.fanPoints.begin(), split.fanPoints.end());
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

// Two copies of one node that are not neighbours along a loop but whose uv segment is one 3D
// point: a hole touching the outer loop at a shared vertex, a loop passing a vertex twice (the
// copies sit a vertex tolerance apart in uv). Every triangulation joins them, so the edge between
// them is made a constraint like a degenerate segment: its triangles (zero area in 3D) are not
// output, and the triangles on either side of the pinch meet at the one node. Returns the count.
int constrainPinches(const BoundaryPoints& boundary,
                     const SurfaceMetric& metric,
                     Triangulation2D& tri)
{
  std::map<int, std::vector<int>> copies;
  for (std::size_t v = 0; v < boundary.uv.size(); ++v)
    copies[boundary.id[v]].push_back(static_cast<int>(v));
  std::set<std::pair<int, int>> segments;
  for (const auto& s : boundary.segments)
    segments.insert({ std::min(s[0], s[1]), std::max(s[0], s[1]) });
  int pinches = 0;
  for (const auto& [id, vertices] : copies)
    for (std::size_t i = 0; i < vertices.size(); ++i)
      for (std::size_t j = i + 1; j < vertices.size(); ++j)
      {
        const int a = vertices[i], b = vertices[j];
        if (segments.count({ std::min(a, b), std::max(a, b) }) ||
            !degenerateOnSurface(metric,
                                 boundary.uv[static_cast<std::size_t>(a)],
                                 boundary.uv[static_cast<std::size_t>(b)]))
          continue;
        const int va = a + kFirstBoundaryVertex, vb = b + kFirstBoundaryVertex;
        for (int t = 0; t < tri.triangleCount(); ++t)
        {
          const Triangulation2D::Triangle& tr = tri.triangle(t);
          const int ia = tri.vertexIndex(t, va), ib = tri.vertexIndex(t, vb);
          if (!tr.alive || ia < 0 || ib < 0)
            continue;
          const int opposite = 3 - ia - ib;
          tri.link(t, opposite, tr.nb[static_cast<std::size_t>(opposite)], true);
          ++pinches;
          break;
        }
      }
  return pinches;
}

// Inserts the points that pin the fans around poles (splitDegenerateSegment), fixed: the
// smoother must not pull them back into a fan over half a turn. A point outside the face or on
// an existing vertex is left out.
void insertFanPoints(const std::vector<Eigen::Vector2d>& points,
                     const SurfaceMetric& metric,
                     FaceTriangulation& mesh)
{
  for (const Eigen::Vector2d& p : points)
  {
    int containing = -1;
    for (int t = 0; t < mesh.tri.triangleCount() && containing < 0; ++t)
    {
      const Triangulation2D::Triangle& tr = mesh.tri.triangle(t);
      if (!tr.alive || tr.v[0] < kFirstBoundaryVertex || tr.v[1] < kFirstBoundaryVertex ||
          tr.v[2] < kFirstBoundaryVertex)
        continue;
      const Eigen::Vector2d& a = mesh.tri.point(tr.v[0]);
      const Eigen::Vector2d& b = mesh.tri.point(tr.v[1]);
      const Eigen::Vector2d& c = mesh.tri.point(tr.v[2]);
      if (orient2dDeterminant(a, b, p) > 0 && orient2dDeterminant(b, c, p) > 0 &&
          orient2dDeterminant(c, a, p) > 0)
        containing = t;
    }
    if (containing < 0)
      continue;
    Triangulation2D::Insertion insertion;
    if (!mesh.tri.insert(
          p, containing, [](int) { return false; }, insertion))
      continue;
    mesh.registerVertex(insertion.vertex, metric);
    mesh.movable[static_cast<std::size_t>(insertion.vertex)] = false;
  }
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
    if (degenerateOnSurface(metric, a, b))
      continue; // a pinch, not a seam: the copies are one point and nothing goes around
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

namespace
{
FaceMesh meshOnParameterPlane(const ParametricSurface& surface,
                              const SizeFunction& sizeField,
                              const std::vector<BoundaryLoop>& inputLoops,
                              const FaceMesherOptions& options)
{
  std::vector<BoundaryLoop> loops = inputLoops;
  std::string message;
  const SurfaceMetric boundaryMetric(surface, sizeField);
  if (!normalizeLoops(loops, message))
    return failure(FaceMeshStatus::InvalidInput, message);
  simplifyDegenerateRuns(loops, boundaryMetric);
  if (!validateLoops(loops, message))
    return failure(FaceMeshStatus::InvalidInput, message);
  BoundaryPoints boundary;
  if (!collectBoundary(loops, boundaryMetric, boundary, message))
    return failure(FaceMeshStatus::InvalidInput, message);
  const GradedSizeField boundarySizes =
    boundarySizeField(boundary, boundaryMetric, options.boundaryGrowthRate);
  const SurfaceMetric metric(
    surface, sizeField, options.boundaryGrowthRate > 1 ? &boundarySizes : nullptr);

  FaceTriangulation mesh;
  mesh.surface = &surface;
  if (!buildConstrainedDelaunay(boundary.uv, boundary.segments, mesh.tri, message))
    return failure(FaceMeshStatus::InvalidInput, message);
  constrainPinches(boundary, boundaryMetric, mesh.tri);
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
  insertFanPoints(boundary.fanPoints, metric, mesh);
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
  removeInteriorNodesForQuality(mesh, options.nodeRemovalCutoff);
  swapEdgesForQuality(mesh);
  // Where the size is about half a circumference (a thin rod), the metric is content with one
  // triangle across half a turn, flat through the axis and the same for both halves of the rod:
  // split those, then let the optimizers rework the new points; a split refused next to an
  // earlier point is tried again once the swaps have joined its neighbours to that point.
  for (int split = 0; split < 4 && frontal.splitTrianglesAcrossTurns().inserted > 0; ++split)
    for (int round = 0; round < options.optimizationRounds; ++round)
      if (swapEdgesForQuality(mesh) == 0 && smoothInteriorNodes(mesh, metric, 1) == 0)
        break;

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
    if (options.rejectFolds && mesh.flippedOnSurface(tr.v[0], tr.v[1], tr.v[2]))
    {
      std::ostringstream out;
      out << "a triangle faces away from the surface near uv ("
          << mesh.tri.point(tr.v[0]).transpose()
          << "): the surface's parametrization folds over there";
      return failure(FaceMeshStatus::Failed, out.str());
    }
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

// Crossing parity of p against every loop: inside the face (outer loop minus holes).
bool insideLoops(const std::vector<BoundaryLoop>& loops, const Eigen::Vector2d& p)
{
  bool inside = false;
  for (const BoundaryLoop& loop : loops)
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      const Eigen::Vector2d& a = loop[i].uv;
      const Eigen::Vector2d& b = loop[(i + 1) % loop.size()].uv;
      if ((a.y() > p.y()) != (b.y() > p.y()) &&
          p.x() < a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y()))
        inside = !inside;
    }
  return inside;
}

// A loop's nodes on the projection plane: consecutive copies of one node (a pole) merged, and a
// seam (an edge the loop runs along once each way) cut out, which splits the loop in two.
void projectLoop(const BoundaryLoop& loop,
                 const ParametricSurface& surface,
                 const ProjectionPlane& plane,
                 std::vector<BoundaryLoop>& out)
{
  BoundaryLoop nodes;
  for (const BoundaryNode& node : loop)
  {
    if (!nodes.empty() && nodes.back().id == node.id)
      continue;
    nodes.push_back({ plane.project(surface.point(node.uv.x(), node.uv.y())), node.id });
  }
  while (nodes.size() > 1 && nodes.front().id == nodes.back().id)
    nodes.pop_back();
  std::vector<BoundaryLoop> pending{ nodes };
  for (int guard = 0; !pending.empty() && guard < 100000; ++guard)
  {
    BoundaryLoop current = std::move(pending.back());
    pending.pop_back();
    const std::size_t n = current.size();
    bool split = false;
    for (std::size_t i = 0; i < n && !split; ++i)
      for (std::size_t j = i + 1; j < n && !split; ++j)
      {
        // Segment i runs a -> b and segment j runs b -> a.
        if (current[i].id != current[(j + 1) % n].id || current[(i + 1) % n].id != current[j].id)
          continue;
        BoundaryLoop first(current.begin() + static_cast<std::ptrdiff_t>(i + 1),
                           current.begin() + static_cast<std::ptrdiff_t>(j));
        BoundaryLoop second;
        for (std::size_t k = j + 1; k % n != i; ++k)
          second.push_back(current[k % n]);
        pending.push_back(std::move(first));
        pending.push_back(std::move(second));
        split = true;
      }
    if (!split && current.size() >= 3)
      out.push_back(std::move(current));
  }
}

// True when the surface between loop[i] and another copy `other` of its node stays within a
// hundredth of its shorter segment's 3D length of the node.
bool oneSpotOnSurface(const ParametricSurface& surface,
                      const BoundaryLoop& loop,
                      std::size_t i,
                      const Eigen::Vector2d& other)
{
  auto at = [&](const Eigen::Vector2d& uv) { return surface.point(uv.x(), uv.y()); };
  const Eigen::Vector3d x = at(loop[i].uv);
  const double shortest = std::min((at(loop[(i + loop.size() - 1) % loop.size()].uv) - x).norm(),
                                   (at(loop[(i + 1) % loop.size()].uv) - x).norm());
  return (at(0.5 * (loop[i].uv + other)) - x).norm() <= 1e-2 * shortest;
}

// Two copies of one node, not neighbours along a loop, on (nearly) one spot of the plane: a
// loop through one vertex twice, or a hole touching the outer loop at a shared vertex, where
// the vertex tolerance may even make the loops cross. The later copy is put next to the first,
// a hair (1e-7 of its shorter segment) along the bisector of its own segments, which is on the
// side of its own loop: the loops then neither cross nor touch, and the pinch between the two
// copies (one 3D point) is constrained like a degenerate segment (constrainPinches). This
// changes the mesher's copy of the loops only; ids, hence 3D nodes, stay.
// "One spot" is judged in uv against the copies' segments, and, given the surface, also in 3D:
// on a stretched uv plane (a cylinder of radius 4000 is 2 pi by 4000 wide) the two copies of
// a seam node are a period apart yet close against a long seam segment, but the surface between
// them goes round the cylinder.
bool separateCoincidentNodes(std::vector<BoundaryLoop>& loops,
                             const ParametricSurface* surface = nullptr)
{
  bool moved = false;
  for (BoundaryLoop& loop : loops)
    if (loop.size() > 1 && loop.front().uv == loop.back().uv && loop.front().id == loop.back().id)
      loop.pop_back();
  auto arms = [&](std::size_t l, std::size_t i, Eigen::Vector2d& a, Eigen::Vector2d& b)
  {
    const BoundaryLoop& loop = loops[l];
    a = loop[(i + loop.size() - 1) % loop.size()].uv - loop[i].uv;
    b = loop[(i + 1) % loop.size()].uv - loop[i].uv;
    return std::min(a.norm(), b.norm());
  };
  std::map<int, std::vector<std::pair<std::size_t, std::size_t>>> copies;
  for (std::size_t l = 0; l < loops.size(); ++l)
    if (loops[l].size() >= 3)
      for (std::size_t i = 0; i < loops[l].size(); ++i)
        copies[loops[l][i].id].push_back({ l, i });
  for (const auto& [id, where] : copies)
    for (std::size_t j = 1; j < where.size(); ++j)
      for (std::size_t i = 0; i < j; ++i)
      {
        const auto [li, ni] = where[i];
        const auto [lj, nj] = where[j];
        const std::size_t n = loops[li].size();
        if (li == lj && ((ni + 1) % n == nj || (nj + 1) % n == ni))
          continue; // neighbours: a degenerate segment
        Eigen::Vector2d ai, bi, aj, bj;
        const double shortest = std::min(arms(li, ni, ai, bi), arms(lj, nj, aj, bj));
        const Eigen::Vector2d first = loops[li][ni].uv;
        if (!(shortest > 0) || (loops[lj][nj].uv - first).norm() > 1e-2 * shortest)
          continue;
        if (surface && !oneSpotOnSurface(*surface, loops[li], ni, loops[lj][nj].uv))
          continue;
        Eigen::Vector2d bisector = aj.normalized() + bj.normalized();
        if (!(bisector.norm() > 1e-9))
          bisector = Eigen::Vector2d(-aj.y(), aj.x());
        loops[lj][nj].uv = first + 1e-7 * shortest * bisector.normalized();
        moved = true;
        break;
      }
  return moved;
}

// The face's own surface with its parameters scaled so that a unit step in u and in v is about
// as long in 3D (mean |Su| and |Sv| on the boundary): uv rectangles of 3 x 12000 (radians by
// millimetres on a large cylinder), NURBS knot spans of very different lengths.
class ScaledSurface : public ParametricSurface
{
public:
  ScaledSurface(const ParametricSurface& surface, double su, double sv)
    : surface_(surface)
    , su_(su)
    , sv_(sv)
  {
  }
  Eigen::Vector3d point(double u, double v) const override
  {
    return surface_.point(u / su_, v / sv_);
  }
  SurfaceDerivatives derivatives(double u, double v) const override
  {
    const SurfaceDerivatives d = surface_.derivatives(u / su_, v / sv_);
    return { d.su / su_, d.sv / sv_ };
  }
  double uMin() const override { return surface_.uMin() * su_; }
  double uMax() const override { return surface_.uMax() * su_; }
  double vMin() const override { return surface_.vMin() * sv_; }
  double vMax() const override { return surface_.vMax() * sv_; }
  double uPeriod() const override { return surface_.uPeriod() * su_; }
  double vPeriod() const override { return surface_.vPeriod() * sv_; }

private:
  const ParametricSurface& surface_;
  double su_, sv_;
};

FaceMesh meshOnScaledParameterPlane(const ParametricSurface& surface,
                                    const SizeFunction& sizeField,
                                    const std::vector<BoundaryLoop>& inputLoops,
                                    const FaceMesherOptions& options,
                                    std::string& message)
{
  double lu = 0, lv = 0;
  int count = 0;
  Eigen::Vector2d lo(std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const BoundaryLoop& loop : inputLoops)
    for (const BoundaryNode& node : loop)
    {
      const SurfaceDerivatives d = surface.derivatives(node.uv.x(), node.uv.y());
      lo = lo.cwiseMin(node.uv);
      hi = hi.cwiseMax(node.uv);
      if (d.su.allFinite() && d.sv.allFinite())
      {
        lu += d.su.norm();
        lv += d.sv.norm();
        ++count;
      }
    }
  if (count == 0 || !(lu > 0) || !(lv > 0))
  {
    message = "no regular boundary point";
    return failure(FaceMeshStatus::Failed, message);
  }
  // Scale to 3D lengths, then normalize so that the larger uv extent is about 1.
  double su = lu / count, sv = lv / count;
  const double extent = std::max((hi.x() - lo.x()) * su, (hi.y() - lo.y()) * sv);
  if (!(extent > 0) || !std::isfinite(extent))
  {
    message = "no uv extent";
    return failure(FaceMeshStatus::Failed, message);
  }
  su /= extent;
  sv /= extent;
  const ScaledSurface scaled(surface, su, sv);
  std::vector<BoundaryLoop> loops = inputLoops;
  for (BoundaryLoop& loop : loops)
    for (BoundaryNode& node : loop)
      node.uv = Eigen::Vector2d(node.uv.x() * su, node.uv.y() * sv);
  FaceMesh mesh = meshOnParameterPlane(scaled, sizeField, loops, options);
  if (mesh.status != FaceMeshStatus::Ok)
  {
    message = mesh.message;
    return mesh;
  }
  // Back to the face's own parameters (an affine map: triangles keep their orientation).
  for (FaceMeshNode& node : mesh.nodes)
  {
    node.uv = Eigen::Vector2d(node.uv.x() / su, node.uv.y() / sv);
    if (!node.degenerateDirection.isZero())
      node.degenerateDirection =
        Eigen::Vector2d(node.degenerateDirection.x() / su, node.degenerateDirection.y() / sv)
          .normalized();
  }
  return mesh;
}

// The face sampled at its boundary nodes and on a grid of uv points inside its loops.
struct FaceSamples
{
  std::vector<Eigen::Vector2d> seeds;          // uv of all samples, the boundary nodes first
  std::vector<Eigen::Vector3d> boundaryPoints; // the boundary nodes in 3D
  std::vector<Eigen::Vector3d> normals;        // unit normals where the parameters are regular
  std::vector<SurfaceDerivatives> derivatives; // there
  Eigen::Vector3d meanNormal = Eigen::Vector3d::Zero();
  int singular = 0; // samples on a pole (no normal)
};

FaceSamples sampleFace(const ParametricSurface& surface, const std::vector<BoundaryLoop>& loops)
{
  FaceSamples samples;
  Eigen::Vector2d lo(std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::infinity());
  Eigen::Vector2d hi = -lo;
  for (const BoundaryLoop& loop : loops)
    for (const BoundaryNode& node : loop)
    {
      samples.seeds.push_back(node.uv);
      samples.boundaryPoints.push_back(surface.point(node.uv.x(), node.uv.y()));
      lo = lo.cwiseMin(node.uv);
      hi = hi.cwiseMax(node.uv);
    }
  if (samples.seeds.size() < 3 || !lo.allFinite() || !hi.allFinite())
    return samples;
  const int grid = 24;
  for (int i = 0; i <= grid; ++i)
    for (int j = 0; j <= grid; ++j)
    {
      const Eigen::Vector2d uv(lo.x() + (hi.x() - lo.x()) * (i + 0.5) / (grid + 1),
                               lo.y() + (hi.y() - lo.y()) * (j + 0.5) / (grid + 1));
      if (insideLoops(loops, uv))
        samples.seeds.push_back(surface.clampParameters(uv));
    }
  for (const Eigen::Vector2d& uv : samples.seeds)
  {
    const SurfaceDerivatives d = surface.derivatives(uv.x(), uv.y());
    const Eigen::Vector3d n = d.su.cross(d.sv);
    if (!(n.norm() > 1e-6 * d.su.norm() * d.sv.norm()) || !n.allFinite())
    {
      ++samples.singular;
      continue;
    }
    samples.normals.push_back(n.normalized());
    samples.derivatives.push_back(d);
    samples.meanNormal += samples.normals.back();
  }
  return samples;
}

// A flat face (normals within half a degree) whose parameters distort it badly: they run into a
// pole, or their derivatives turn by more than 20 degrees or change their length more than 3 times
// over the face (a kink at a C0 knot line, a strong stretch), as in a flat B-spline cap spanned
// from its centre. Its projection plane shows it as it is. (Milder distortion stays on the
// parameter plane, which is cheaper to evaluate.)
bool flatWithDistortedParameters(const FaceSamples& samples)
{
  if (samples.normals.size() < 3)
    return false;
  const Eigen::Vector3d mean = samples.meanNormal.normalized();
  const double flatCosine = std::cos(flatNormalDegrees * M_PI / 180.0);
  for (const Eigen::Vector3d& n : samples.normals)
    if (n.dot(mean) < flatCosine)
      return false;
  if (samples.singular > 0)
    return true;
  const double turnCosine = std::cos(distortingTurnDegrees * M_PI / 180.0);
  const SurfaceDerivatives& first = samples.derivatives.front();
  auto distorted = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b)
  {
    const double la = a.norm(), lb = b.norm();
    return a.dot(b) < turnCosine * la * lb ||
           std::max(la, lb) > distortingStretch * std::min(la, lb);
  };
  for (const SurfaceDerivatives& d : samples.derivatives)
    if (distorted(d.su, first.su) || distorted(d.sv, first.sv))
      return true;
  return false;
}

FaceMesh meshOnProjectionPlane(const ParametricSurface& surface,
                               const SizeFunction& sizeField,
                               const std::vector<BoundaryLoop>& inputLoops,
                               const FaceMesherOptions& options,
                               const FaceSamples& samples,
                               std::string& message)
{
  const std::vector<Eigen::Vector2d>& seeds = samples.seeds;
  const std::vector<Eigen::Vector3d>& boundaryPoints = samples.boundaryPoints;
  const std::vector<Eigen::Vector3d>& normals = samples.normals;
  const Eigen::Vector3d& meanNormal = samples.meanNormal;
  if (boundaryPoints.size() < 3)
  {
    message = "too few boundary nodes";
    return failure(FaceMeshStatus::InvalidInput, message);
  }
  if (normals.empty())
  {
    message = "no regular point on the face";
    return failure(FaceMeshStatus::Failed, message);
  }
  // The plane whose normal is closest to every face normal: the mean normal or the boundary's
  // best-fit plane, whichever has the larger least cosine.
  std::vector<ProjectionPlane> candidates;
  if (meanNormal.norm() > 1e-9 * static_cast<double>(normals.size()))
    candidates.push_back(planeWithNormal(boundaryPoints, meanNormal));
  candidates.push_back(bestFitPlane(boundaryPoints));
  double bestCosine = -2;
  ProjectionPlane plane;
  for (ProjectionPlane candidate : candidates)
  {
    double sum = 0, least = 2;
    for (const Eigen::Vector3d& n : normals)
      sum += n.dot(candidate.normal());
    if (sum < 0)
      candidate.e2 = -candidate.e2; // normal along the face's Su x Sv
    for (const Eigen::Vector3d& n : normals)
      least = std::min(least, n.dot(candidate.normal()));
    if (least > bestCosine)
    {
      bestCosine = least;
      plane = candidate;
    }
  }
  if (bestCosine < options.projectionMinCosine)
  {
    std::ostringstream out;
    out << "the face does not project one-to-one onto a plane (least normal cosine " << bestCosine
        << ")";
    message = out.str();
    return failure(FaceMeshStatus::Failed, message);
  }

  std::vector<BoundaryLoop> loops;
  for (const BoundaryLoop& loop : inputLoops)
    projectLoop(loop, surface, plane, loops);
  if (loops.empty())
  {
    message = "no boundary loop left on the projection plane";
    return failure(FaceMeshStatus::InvalidInput, message);
  }
  separateCoincidentNodes(loops);
  Eigen::Vector2d stLo = loops[0][0].uv, stHi = stLo;
  for (const BoundaryLoop& loop : loops)
    for (const BoundaryNode& node : loop)
    {
      stLo = stLo.cwiseMin(node.uv);
      stHi = stHi.cwiseMax(node.uv);
    }
  const Eigen::Vector2d margin = 1e-3 * (stHi - stLo) + Eigen::Vector2d::Constant(1e-300);
  auto projected =
    std::make_shared<ProjectedSurface>(surface, plane, seeds, stLo - margin, stHi + margin);
  FaceMesherOptions planeOptions = options;
  planeOptions.fallbacks = false;
  FaceMesh mesh = meshOnParameterPlane(*projected, sizeField, loops, planeOptions);
  if (mesh.status != FaceMeshStatus::Ok)
  {
    message = mesh.message;
    return mesh;
  }
  // One-to-one after all: every node is a point of the face over its plane coordinates, and
  // the face normal there agrees with the plane's.
  const double scale = (stHi - stLo).norm();
  for (const FaceMeshNode& node : mesh.nodes)
  {
    const Eigen::Vector2d uv = projected->surfaceParameters(node.uv);
    const Eigen::Vector3d x = surface.point(uv.x(), uv.y());
    const SurfaceDerivatives d = surface.derivatives(uv.x(), uv.y());
    const Eigen::Vector3d n = d.su.cross(d.sv);
    if ((plane.project(x) - node.uv).norm() > 1e-7 * scale ||
        (n.norm() > 1e-6 * d.su.norm() * d.sv.norm() && n.dot(plane.normal()) <= 0))
    {
      std::ostringstream out;
      out << "the face folds over its projection plane near (" << x.transpose() << ")";
      message = out.str();
      return failure(FaceMeshStatus::Failed, message);
    }
  }
  mesh.planeSurface = projected;
  return mesh;
}
} // namespace

FaceMesh meshFace(const ParametricSurface& surface,
                  const SizeFunction& sizeField,
                  const std::vector<BoundaryLoop>& loops,
                  const FaceMesherOptions& options)
{
  const FaceSamples samples =
    options.fallbacks && !loops.empty() ? sampleFace(surface, loops) : FaceSamples();
  // A flat face whose parameters distort it goes to its plane first, the others last.
  std::string planeMessage;
  const bool planeFirst = flatWithDistortedParameters(samples);
  if (planeFirst)
  {
    FaceMesh projected =
      meshOnProjectionPlane(surface, sizeField, loops, options, samples, planeMessage);
    if (projected.status == FaceMeshStatus::Ok)
      return projected;
  }
  FaceMesh mesh = meshOnParameterPlane(surface, sizeField, loops, options);
  if (mesh.status == FaceMeshStatus::Ok || !options.fallbacks || loops.empty())
    return mesh;
  std::vector<BoundaryLoop> separated = loops;
  if (separateCoincidentNodes(separated, &surface))
  {
    FaceMesh retried = meshOnParameterPlane(surface, sizeField, separated, options);
    if (retried.status == FaceMeshStatus::Ok)
    {
      retried.parameterPlaneMessage = mesh.message;
      return retried;
    }
  }
  std::string scaledMessage;
  FaceMesh scaled =
    meshOnScaledParameterPlane(surface, sizeField, separated, options, scaledMessage);
  if (scaled.status == FaceMeshStatus::Ok)
  {
    scaled.parameterPlaneMessage = mesh.message;
    return scaled;
  }
  if (!planeFirst)
  {
    FaceMesh projected =
      meshOnProjectionPlane(surface, sizeField, loops, options, samples, planeMessage);
    if (projected.status == FaceMeshStatus::Ok)
    {
      projected.parameterPlaneMessage = mesh.message;
      return projected;
    }
  }
  mesh.message +=
    "; scaled parameter plane: " + scaledMessage + "; projection plane: " + planeMessage;
  return mesh;
}

} // namespace afm
