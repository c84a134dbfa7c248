#include "FrontFixtures.h"

#include <algorithm>
#include <map>

namespace afm::testing
{

std::unique_ptr<MeshState> stateWithFront(const SurfaceTriangulation& surface)
{
  auto state = std::make_unique<MeshState>(surface.points);
  for (const auto& t : surface.triangles)
    state->front.addFace(t);
  return state;
}

std::unique_ptr<MeshState> stateWithFrontOfTets(const std::vector<Eigen::Vector3d>& points,
                                                const std::vector<Tet>& tets)
{
  std::map<std::array<int, 3>, std::vector<Face>> faces;
  for (const Tet& t : tets)
    for (const Face& f : outwardFaces(t))
    {
      std::array<int, 3> key = f;
      std::sort(key.begin(), key.end());
      faces[key].push_back(f);
    }
  auto state = std::make_unique<MeshState>(points);
  for (const auto& [key, list] : faces)
    if (list.size() == 1)
      state->front.addFace(list.front());
  return state;
}

std::optional<FrontEdge> frontEdge(const MeshState& state, int a, int b)
{
  std::vector<int> left;
  state.front.facesWithDirectedEdge(a, b, left);
  if (left.empty())
    return std::nullopt;
  const int right = state.front.partnerFace(left.front(), a, b);
  if (right < 0)
    return std::nullopt;
  return state.front.edge(left.front(), a, b, right);
}

} // namespace afm::testing
