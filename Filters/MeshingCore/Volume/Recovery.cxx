#include "Recovery.h"

#include "KernelPoint.h"
#include "Move.h"

#include <algorithm>
#include <cstddef>

namespace afm
{
namespace
{
constexpr int largestSteinerComponent = 256;
constexpr int faceConnectionBudget = 4000;

std::vector<std::vector<int>> frontComponents(const Front& front)
{
  std::vector<std::vector<int>> components;
  std::vector<char> seen(front.faceIdBound(), 0);
  for (int seed : front.liveFaces())
  {
    if (seen[seed])
      continue;
    std::vector<int> component{ seed };
    seen[seed] = 1;
    for (std::size_t next = 0; next < component.size(); ++next)
    {
      const Face& f = front.face(component[next]);
      for (int i = 0; i < 3; ++i)
        for (int g : front.facesAt(f[i]))
        {
          if (seen[g])
            continue;
          const Face& h = front.face(g);
          if (std::find(h.begin(), h.end(), f[(i + 1) % 3]) == h.end())
            continue;
          seen[g] = 1;
          component.push_back(g);
        }
    }
    components.push_back(std::move(component));
  }
  return components;
}

double meanEdgeLength(const MeshState& state, const Face& f)
{
  const auto& P = state.points;
  return ((P[f[0]] - P[f[1]]).norm() + (P[f[1]] - P[f[2]]).norm() + (P[f[2]] - P[f[0]]).norm()) /
         3.0;
}

bool closeWithSteinerPoint(MeshState& state, const std::vector<int>& component)
{
  std::vector<Face> faces;
  for (int f : component)
    faces.push_back(state.front.face(f));
  const auto point = findKernelPoint(state.points, faces);
  if (!point)
    return false;
  Move move;
  move.op = Operator::Recovery;
  move.hasNewNode = true;
  move.newNode = *point;
  for (const Face& f : faces)
    move.tets.push_back({ f[1], f[0], f[2], newNodePlaceholder });
  return executeMove(state, move, checkTolerances(checkLevelCount - 1), 0.0);
}

bool connectFaceToNearbyNode(MeshState& state, int faceId, const SizeField& sizes)
{
  const Face f = state.front.face(faceId);
  const auto& P = state.points;
  const Eigen::Vector3d centre = (P[f[0]] + P[f[1]] + P[f[2]]) / 3.0;
  const double radius = 3.0 * std::max(meanEdgeLength(state, f), sizes.sizeAt(centre));
  std::vector<int> nearby;
  state.front.queryFaces(Box{ centre, centre }.inflated(radius), nearby);
  std::vector<Move> moves;
  std::vector<int> tried;
  for (int g : nearby)
    for (int n : state.front.face(g))
    {
      if (n == f[0] || n == f[1] || n == f[2] ||
          std::find(tried.begin(), tried.end(), n) != tried.end())
        continue;
      tried.push_back(n);
      Move move;
      move.op = Operator::Recovery;
      move.tets = { Tet{ f[1], f[0], f[2], n } };
      move.quality = moveQuality(P, move);
      if (move.quality > 0)
        moves.push_back(std::move(move));
    }
  std::sort(
    moves.begin(), moves.end(), [](const Move& x, const Move& y) { return x.quality > y.quality; });
  for (const Move& move : moves)
    if (executeMove(state, move, checkTolerances(checkLevelCount - 1), 0.0))
      return true;
  return false;
}
} // namespace

bool recoverByNewElements(MeshState& state, const SizeField& sizes)
{
  bool progress = false;
  for (const auto& component : frontComponents(state.front))
    if (static_cast<int>(component.size()) <= largestSteinerComponent)
      progress = closeWithSteinerPoint(state, component) || progress;
  if (progress)
    return true;
  int budget = faceConnectionBudget;
  for (int f : state.front.liveFaces())
  {
    if (--budget < 0)
      break;
    if (state.front.alive(f) && connectFaceToNearbyNode(state, f, sizes))
      return true;
  }
  return false;
}

int recoverByRemovingElements(MeshState& state,
                              const SizeField& sizes,
                              int stuckFace,
                              double radiusFactor)
{
  const Face f = state.front.face(stuckFace);
  const auto& P = state.points;
  const Eigen::Vector3d centre = (P[f[0]] + P[f[1]] + P[f[2]]) / 3.0;
  const double radius = radiusFactor * std::max(meanEdgeLength(state, f), sizes.sizeAt(centre));
  int removed = 0;
  for (int t = 0; t < static_cast<int>(state.tets.size()); ++t)
  {
    if (!state.tetAlive[t])
      continue;
    const Tet& tet = state.tets[t];
    const bool near =
      std::any_of(tet.begin(), tet.end(), [&](int n) { return (P[n] - centre).norm() < radius; });
    if (near)
    {
      state.removeTet(t);
      ++removed;
    }
  }
  return removed;
}

} // namespace afm
