#include "BatchedRadiusRatios.h"
#include "Operators.h"

#include <algorithm>
#include <cmath>

namespace afm
{
namespace
{
Move diggingMoveAround(const FrontEdge& edge,
                       int keyNode,
                       const Eigen::Vector3d& position,
                       double quality)
{
  Move move;
  move.op = Operator::Digging;
  move.tets = { Tet{ edge.b, edge.a, edge.c, keyNode }, Tet{ edge.a, edge.b, edge.d, keyNode } };
  move.hasNewNode = keyNode == newNodePlaceholder;
  move.newNode = position;
  move.quality = quality;
  return move;
}
} // namespace

void diggingMoves(const MeshState& state,
                  const FrontEdge& edge,
                  double targetSize,
                  std::vector<Move>& out)
{
  if (edge.c == edge.d)
    return;
  // Reused buffers: this runs at almost every step of the front.
  thread_local std::vector<Move> moves;
  moves.clear();
  const auto& P = state.points;
  const Eigen::Vector3d& pa = P[edge.a];
  const Eigen::Vector3d& pb = P[edge.b];
  const Eigen::Vector3d mid = 0.5 * (pa + pb);
  const Eigen::Vector3d e = (pb - pa).normalized();
  Eigen::Vector3d u1 = P[edge.c] - pa;
  u1 = (u1 - e * e.dot(u1)).normalized();
  const Eigen::Vector3d inward = -e.cross(u1); // into the region, perpendicular to LF
  const double halfEdge = 0.5 * (pb - pa).norm();

  // The key node goes where its edges to a and b get the local size: on the bisector of the
  // edge angle, a little to either side, at a few distances.
  const double size = std::max(targetSize, 1.05 * halfEdge);
  const double height = std::sqrt(size * size - halfEdge * halfEdge);
  const double half = 0.5 * edge.angle;
  // The key node goes at 25 new positions or at existing front nodes near the ideal one.
  thread_local std::vector<Eigen::Vector3d> keys;
  keys.clear();
  for (double turn : { 0.0, -0.15, 0.15, -0.3, 0.3 })
  {
    const double phi = half * (1.0 + turn);
    const Eigen::Vector3d direction = std::cos(phi) * u1 + std::sin(phi) * inward;
    for (double scale : { 1.0, 0.9, 1.1, 0.8, 1.2 })
      keys.push_back(mid + scale * height * direction);
  }
  const std::size_t newKeys = keys.size();
  const Eigen::Vector3d ideal = keys.front(); // turn 0, scale 1

  // Existing front nodes near the ideal key node.
  thread_local std::vector<int> nearby;
  nearby.clear();
  const double radius = 0.6 * size;
  state.front.queryFaces(Box{ ideal, ideal }.inflated(radius), nearby);
  thread_local std::vector<int> candidates;
  candidates.clear();
  for (int f : nearby)
    for (int n : state.front.face(f))
      if (n != edge.a && n != edge.b && n != edge.c && n != edge.d &&
          (P[n] - ideal).norm() < radius &&
          std::find(candidates.begin(), candidates.end(), n) == candidates.end())
        candidates.push_back(n);
  for (int n : candidates)
    keys.push_back(P[n]);

  // moveQuality() of the two tetrahedra (b,a,c,k), (a,b,d,k) at every key, their fixed faces'
  // terms computed once.
  thread_local std::vector<double> left, right;
  left.resize(keys.size());
  right.resize(keys.size());
  FaceRadiusRatios(pb, pa, P[edge.c]).evaluate(keys.data(), keys.size(), left.data());
  FaceRadiusRatios(pa, pb, P[edge.d]).evaluate(keys.data(), keys.size(), right.data());
  auto quality = [&](std::size_t k) { return std::min(std::min(1.0, left[k]), right[k]); };
  for (std::size_t k = 0; k < newKeys; ++k)
  {
    const double q = quality(k);
    if (!(q > 0))
      continue;
    const Eigen::Vector3d& p = keys[k];
    Move& move = moves.emplace_back(diggingMoveAround(edge, newNodePlaceholder, p, q));
    // A key node off the size field would shrink (or coarsen) the front layer by layer:
    // rank by quality times the (square root of the) fit of its mean edge length to the
    // target size. Weaker weights refine the mesh, stronger ones cost quality.
    const double meanLength =
      ((p - pa).norm() + (p - pb).norm() + (p - P[edge.c]).norm() + (p - P[edge.d]).norm()) / 4.0;
    move.score = q * std::exp(-0.5 * std::abs(std::log(meanLength / size)));
  }
  for (std::size_t i = 0; i < candidates.size(); ++i)
  {
    const double q = quality(newKeys + i);
    if (q > 0)
      moves.emplace_back(diggingMoveAround(edge, candidates[i], keys[newKeys + i], q)).score = q;
  }
  // An existing node closes the front where a new one would crowd it: prefer it when the
  // quality is comparable.
  thread_local std::vector<int> order;
  rankMoves(
    moves, [](const Move& m) { return m.hasNewNode ? m.quality : 1.1 * m.quality; }, order);
  for (int i : order)
    out.push_back(moves[i]);
}

} // namespace afm
