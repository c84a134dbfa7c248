#include "KernelPoint.h"
#include "Operators.h"

#include <algorithm>
#include <cstddef>

namespace afm
{
namespace
{
// The faces of the front component holding `seed`, or nothing when it has more than `limit`.
std::optional<std::vector<int>> smallComponent(const Front& front, int seed, int limit)
{
  std::vector<int> component{ seed };
  for (std::size_t next = 0; next < component.size(); ++next)
  {
    const Face& f = front.face(component[next]);
    for (int i = 0; i < 3; ++i)
      for (int g : front.facesAt(f[i]))
      {
        if (std::find(component.begin(), component.end(), g) != component.end())
          continue;
        const Face& h = front.face(g);
        // Neighbours across an edge of f.
        const int j = (i + 1) % 3;
        if (std::find(h.begin(), h.end(), f[j]) == h.end())
          continue;
        component.push_back(g);
        if (static_cast<int>(component.size()) > limit)
          return std::nullopt;
      }
  }
  return component;
}
} // namespace

std::optional<Move> octahedralMove(const MeshState& state, const FrontEdge& edge)
{
  const Front& front = state.front;
  if (front.nodeDegree(edge.a) != 4 || front.nodeDegree(edge.b) != 4)
    return std::nullopt;
  const auto component = smallComponent(front, edge.leftFace, 8);
  if (!component || component->size() != 8)
    return std::nullopt;
  // Topologically pathological octahedron: six nodes, each on four edges (and four faces).
  std::vector<int> nodes;
  std::vector<Face> faces;
  for (int f : *component)
  {
    faces.push_back(front.face(f));
    for (int n : front.face(f))
      if (std::find(nodes.begin(), nodes.end(), n) == nodes.end())
        nodes.push_back(n);
  }
  if (nodes.size() != 6)
    return std::nullopt;
  for (int n : nodes)
    if (front.nodeDegree(n) != 4 || front.facesAt(n).size() != 4)
      return std::nullopt;
  const auto centre = findKernelPoint(state.points, faces);
  if (!centre)
    return std::nullopt;
  Move move;
  move.op = Operator::Octahedral;
  move.hasNewNode = true;
  move.newNode = *centre;
  for (const Face& f : faces)
    move.tets.push_back({ f[1], f[0], f[2], newNodePlaceholder });
  move.quality = moveQuality(state.points, move);
  move.score = move.quality;
  return move;
}

} // namespace afm
