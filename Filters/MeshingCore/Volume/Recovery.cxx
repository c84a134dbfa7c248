#include "Recovery.h"

#include "KernelPoint.h"
#include "Move.h"

#include <algorithm>
#include <cstddef>
#include <sstream>
#include <utility>

namespace afm
{
namespace
{
constexpr std::size_t largestSteinerComponent = 400;
constexpr int rebuildRings = 4;
constexpr int faceConnectionBudget = 4000;

std::vector<int> componentOf(const Front& front, int seed, std::vector<char>& seen)
{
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
  return component;
}

std::vector<std::vector<int>> frontComponents(const Front& front)
{
  std::vector<std::vector<int>> components;
  std::vector<char> seen(front.faceIdBound(), 0);
  for (int seed : front.liveFaces())
    if (!seen[seed])
      components.push_back(componentOf(front, seed, seen));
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

std::vector<int> smallestComponent(const Front& front)
{
  std::vector<int> best;
  for (auto& component : frontComponents(front))
    if (best.empty() || component.size() < best.size())
      best = std::move(component);
  return best;
}
} // namespace

Recovery::Recovery(MeshState& state,
                   const VolumeSizeField& sizes,
                   std::function<void(const std::string&)> trace)
  : State(state)
  , Sizes(sizes)
  , Trace(std::move(trace))
{
}

bool Recovery::recover(bool stalled)
{
  const int before = State.front.faceCount();
  int step = 0;
  bool changed = false;
  if (!stalled)
    changed = (++step, closeSmallComponents()) || (++step, rebuildAroundSmallestComponent()) ||
              (++step, connectFacesToNearbyNodes()) || (++step, removeElementsNearStuckPlace());
  else
  {
    // Both the Steiner points and the joins: closing a component and then removing rings around
    // the next one replays the same states.
    step = 2;
    const bool closed = closeSmallComponents();
    changed = (connectFacesToNearbyNodes() || closed) ||
              (++step, rebuildAroundSmallestComponent()) ||
              (++step, removeElementsNearStuckPlace());
  }
  if (Trace)
  {
    std::ostringstream text;
    text << "recovery" << (stalled ? " (stalled)" : "") << ": step " << step << ", front " << before
         << " -> " << State.front.faceCount() << " faces, " << State.liveTetCount() << " tets";
    Trace(text.str());
  }
  return changed;
}

int Recovery::stuckNode() const
{
  const std::vector<int> component = smallestComponent(State.front);
  return component.empty() ? -1 : State.front.face(component.front())[0];
}

bool Recovery::closeSmallComponents()
{
  bool progress = false;
  for (const auto& component : frontComponents(State.front))
    if (component.size() <= largestSteinerComponent)
      progress = closeWithSteinerPoint(State, component) || progress;
  return progress;
}

bool Recovery::rebuildAroundSmallestComponent()
{
  std::vector<int> component = smallestComponent(State.front);
  if (component.empty())
    return false;
  const int anchor = State.front.face(component.front())[0];
  for (int ring = 0; ring < rebuildRings; ++ring)
  {
    // Remove every element touching a node of the component: the cavity grows by one ring.
    std::vector<char> isComponentNode(State.points.size(), 0);
    for (int f : component)
      for (int n : State.front.face(f))
        isComponentNode[n] = 1;
    int removed = 0;
    for (int t = 0; t < static_cast<int>(State.tets.size()); ++t)
    {
      if (!State.tetAlive[t])
        continue;
      const Tet& tet = State.tets[t];
      if (std::any_of(tet.begin(), tet.end(), [&](int n) { return isComponentNode[n] != 0; }))
      {
        State.removeTet(t);
        ++removed;
      }
    }
    if (removed == 0 || State.front.facesAt(anchor).empty())
      return removed > 0;
    std::vector<char> seen(State.front.faceIdBound(), 0);
    component = componentOf(State.front, State.front.facesAt(anchor).front(), seen);
    if (component.size() > largestSteinerComponent)
      return true; // the mesh changed; the front re-advances into the enlarged cavity
    if (closeWithSteinerPoint(State, component))
      return true;
  }
  return true;
}

bool Recovery::connectFacesToNearbyNodes()
{
  const CheckTolerances anyValid = checkTolerances(checkLevelCount - 1);
  int budget = faceConnectionBudget;
  bool connected = false;
  for (int faceId : State.front.liveFaces())
  {
    if (--budget < 0)
      break;
    if (!State.front.alive(faceId))
      continue;
    const Face f = State.front.face(faceId);
    const auto& P = State.points;
    const Eigen::Vector3d centre = (P[f[0]] + P[f[1]] + P[f[2]]) / 3.0;
    const double radius = 3.0 * std::max(meanEdgeLength(State, f), Sizes.sizeAt(centre));
    std::vector<int> nearby;
    State.front.queryFaces(Box{ centre, centre }.inflated(radius), nearby);
    std::vector<Move> moves;
    std::vector<int> tried;
    for (int g : nearby)
      for (int n : State.front.face(g))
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
    std::sort(moves.begin(),
              moves.end(),
              [](const Move& x, const Move& y) { return x.quality > y.quality; });
    for (const Move& move : moves)
      if (executeMove(State, move, anyValid, 0.0))
      {
        connected = true;
        break;
      }
  }
  return connected;
}

bool Recovery::removeElementsNearStuckPlace()
{
  const int node = stuckNode();
  if (node < 0)
    return false;
  const Eigen::Vector3d centre = State.points[node];
  const double radius = RemovalRadius * Sizes.sizeAt(centre);
  RemovalRadius *= 1.5;
  int removed = 0;
  for (int t = 0; t < static_cast<int>(State.tets.size()); ++t)
  {
    if (!State.tetAlive[t])
      continue;
    const Tet& tet = State.tets[t];
    if (std::any_of(tet.begin(),
                    tet.end(),
                    [&](int n) { return (State.points[n] - centre).norm() < radius; }))
    {
      State.removeTet(t);
      ++removed;
    }
  }
  return removed > 0;
}

} // namespace afm
