#include "Move.h"

#include "EdgeDistanceCheck.h"
#include "NodeFaceDistanceCheck.h"
#include "OverlapCheck.h"
#include "Predicates.h"
#include "Quality.h"

#include <algorithm>

namespace afm
{
namespace
{
const Eigen::Vector3d& position(const std::vector<Eigen::Vector3d>& points,
                                const Move& move,
                                int id)
{
  return id == newNodePlaceholder ? move.newNode : points[id];
}
} // namespace

double moveQuality(const std::vector<Eigen::Vector3d>& points, const Move& move)
{
  double worst = 1.0;
  for (const Tet& t : move.tets)
    worst = std::min(worst,
                     tetRadiusRatio(position(points, move, t[0]),
                                    position(points, move, t[1]),
                                    position(points, move, t[2]),
                                    position(points, move, t[3])));
  return move.tets.empty() ? 0.0 : worst;
}

bool executeMove(MeshState& state,
                 const Move& move,
                 const CheckTolerances& tolerances,
                 double localSize)
{
  if (move.tets.empty())
    return false;
  if (move.hasNewNode &&
      !passesNodeFaceDistanceCheck(state, move.newNode, tolerances.nodeFaceDistance * localSize))
    return false;
  const double quality = moveQuality(state.points, move);
  if (!(quality > tolerances.minQuality)) // also rejects elements flat in floating point
    return false;

  MoveTets tets = move.tets;
  if (move.hasNewNode)
  {
    const int id = state.addPoint(move.newNode);
    for (Tet& t : tets)
      std::replace(t.begin(), t.end(), newNodePlaceholder, id);
  }
  auto giveUp = [&](int appliedCount)
  {
    for (int i = 0; i < appliedCount; ++i)
      state.popLastTet();
    if (move.hasNewNode)
      state.points.pop_back();
    return false;
  };

  const auto& P = state.points;
  for (const Tet& t : tets)
    if (orient3d(P[t[0]], P[t[1]], P[t[2]], P[t[3]]) <= 0)
      return giveUp(0);

  // One tree query serves the edge distance check and the overlap checks of all the tetrahedra
  // (not the node-face check above: it fails often, and the larger query would cost more).
  Box around{ P[tets[0][0]], P[tets[0][0]] };
  for (const Tet& t : tets)
    for (int n : t)
      around = around.merged({ P[n], P[n] });
  const Front::NearbyFaces nearby(
    state.front, around.inflated(std::max(0.0, tolerances.edgeDistance * localSize)));

  // Edge-based distance check on the edges the move creates.
  if (tolerances.edgeDistance > 0)
  {
    thread_local std::vector<std::pair<int, int>> newEdges;
    newEdges.clear();
    for (const Tet& t : tets)
      for (int i = 0; i < 4; ++i)
        for (int j = i + 1; j < 4; ++j)
        {
          const auto edge = std::make_pair(std::min(t[i], t[j]), std::max(t[i], t[j]));
          if (!state.front.hasEdge(edge.first, edge.second) &&
              std::find(newEdges.begin(), newEdges.end(), edge) == newEdges.end())
            newEdges.push_back(edge);
        }
    if (!passesEdgeDistanceCheck(state, newEdges, tolerances.edgeDistance * localSize))
      return giveUp(0);
  }

  // Overlap check for each tetrahedron against the front as the move's earlier tetrahedra left it.
  int applied = 0;
  for (const Tet& t : tets)
  {
    if (!passesOverlapCheck(state, t))
      return giveUp(applied);
    state.addTet(t, move.op);
    ++applied;
  }
  return true;
}

} // namespace afm
