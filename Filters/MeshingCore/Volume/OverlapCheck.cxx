#include "OverlapCheck.h"

#include "Intersections.h"
#include "Predicates.h"

#include <algorithm>

namespace afm
{
namespace
{
Box triangleBox(const Triangle& t)
{
  return { t[0].cwiseMin(t[1]).cwiseMin(t[2]), t[0].cwiseMax(t[1]).cwiseMax(t[2]) };
}
} // namespace

bool passesOverlapCheck(const MeshState& state, const Tet& tet)
{
  const auto& P = state.points;
  const Front& front = state.front;
  int consumed[4];
  int consumedCount = 0;
  Face newFaces[4];
  Triangle newTriangles[4];
  Box newBoxes[4];
  int newCount = 0;
  for (const Face& f : outwardFaces(tet))
  {
    const int existing = front.findFace(f[0], f[1], f[2]);
    if (existing >= 0)
      consumed[consumedCount++] = existing;
    else
    {
      newFaces[newCount] = f;
      newTriangles[newCount] = { P[f[0]], P[f[1]], P[f[2]] };
      newBoxes[newCount] = triangleBox(newTriangles[newCount]);
      ++newCount;
    }
  }
  // Even a tetrahedron whose four faces are all on the front (local finishing) must be checked:
  // another front component (a cavity shell) may lie inside it.
  const Eigen::Vector3d &p0 = P[tet[0]], &p1 = P[tet[1]], &p2 = P[tet[2]], &p3 = P[tet[3]];
  const Box box{ p0.cwiseMin(p1).cwiseMin(p2).cwiseMin(p3),
                 p0.cwiseMax(p1).cwiseMax(p2).cwiseMax(p3) };
  // A positive tetrahedron contains only points of its box: the exact test runs for those only.
  // (A flat one, all orientations zero, would contain every point of its plane.)
  const bool positive = orient3d(p0, p1, p2, p3) > 0;
  thread_local std::vector<int> nearby;
  nearby.clear();
  front.queryFacesAnyOrder(box, nearby);
  for (int g : nearby)
  {
    if (std::find(consumed, consumed + consumedCount, g) != consumed + consumedCount)
      continue;
    const Face& gn = front.face(g);
    for (int v : gn)
      if (std::find(tet.begin(), tet.end(), v) == tet.end() && (!positive || box.contains(P[v])) &&
          pointInTetrahedron(P[v], p0, p1, p2, p3))
        return false;
    const Triangle gt{ P[gn[0]], P[gn[1]], P[gn[2]] };
    const Box gBox = triangleBox(gt);
    for (int k = 0; k < newCount; ++k)
      if (newBoxes[k].overlaps(gBox) && trianglesConflict(newTriangles[k], newFaces[k], gt, gn))
        return false;
  }
  return true;
}

} // namespace afm
