#include "TetMeshAssembly.h"

#include <algorithm>
#include <unordered_map>

namespace afm
{

TetMeshAssembly::TetMeshAssembly(const EdgeMidNodes& midNodes, bool quadratic)
  : MidNodes(midNodes)
  , Quadratic(quadratic)
{
}

// The point of copy `copy` of input point `inputId` (see SolidInput::pointCopies).
int TetMeshAssembly::outputPoint(std::int64_t inputId, int copy, const Eigen::Vector3d& position)
{
  const auto key = std::make_pair(inputId, copy);
  auto it = this->FromInput.find(key);
  if (it != this->FromInput.end())
  {
    return it->second;
  }
  const int id = this->newPoint(inputId, position);
  this->FromInput.emplace(key, id);
  return id;
}

int TetMeshAssembly::newPoint(std::int64_t inputId, const Eigen::Vector3d& position)
{
  const int id = static_cast<int>(this->points.size());
  this->points.push_back(position);
  this->inputPointIds.push_back(inputId);
  return id;
}

// The mid-node of edge (a, b): the input's curved mid-node where the edge is a quadratic
// surface edge, else a straight midpoint shared by every tet on the edge.
int TetMeshAssembly::midNode(int a, int b)
{
  const std::uint64_t key =
    static_cast<std::uint64_t>(std::min(a, b)) << 32 | static_cast<std::uint32_t>(std::max(a, b));
  auto it = this->EdgeMid.find(key);
  if (it != this->EdgeMid.end())
  {
    return it->second;
  }
  int mid = -1;
  const std::int64_t ia = this->inputPointIds[a], ib = this->inputPointIds[b];
  if (ia >= 0 && ib >= 0)
  {
    auto m = this->MidNodes.find({ std::min(ia, ib), std::max(ia, ib) });
    if (m != this->MidNodes.end())
    {
      // One per edge: solids with their own copies of the corners get their own mid too.
      mid = this->newPoint(m->second.inputId, m->second.position);
    }
  }
  if (mid < 0)
  {
    mid = this->newPoint(-1, 0.5 * (this->points[a] + this->points[b]));
  }
  this->EdgeMid.emplace(key, mid);
  return mid;
}

void TetMeshAssembly::addSolid(const SolidInput& solid, const TetrahedralizeResult& result)
{
  std::vector<int> origin(result.tets.size());
  for (size_t t = 0; t < origin.size(); ++t)
  {
    origin[t] = static_cast<int>(t);
  }
  this->addSolid(solid, result, origin, result.points);
}

void TetMeshAssembly::addSolid(const SolidInput& solid,
                               const TetrahedralizeResult& result,
                               const std::vector<int>& origin,
                               const std::vector<Eigen::Vector3d>& pointsBefore)
{
  // Solid point i -> mesh point: surface points are the input's, new nodes are appended.
  std::vector<int> out(result.points.size());
  for (size_t i = 0; i < result.points.size(); ++i)
  {
    out[i] = i < solid.inputIds.size()
               ? this->outputPoint(solid.inputIds[i], solid.pointCopies[i], solid.surface.points[i])
               : this->newPoint(-1, result.points[i]);
  }
  if (this->Quadratic)
  {
    // About 1.2 edges per tet in a tet mesh.
    this->EdgeMid.reserve(this->EdgeMid.size() + result.tets.size() * 6 / 5);
  }
  for (size_t t = 0; t < result.tets.size(); ++t)
  {
    std::array<int, 10> cell{};
    for (int k = 0; k < 4; ++k)
    {
      cell[k] = out[result.tets[t][k]];
    }
    if (this->Quadratic)
    {
      for (int e = 0; e < 6; ++e)
      {
        cell[4 + e] = this->midNode(cell[TetEdges[e][0]], cell[TetEdges[e][1]]);
      }
    }
    this->tets.push_back(cell);
    const int from = origin[t];
    this->tetOperator.push_back(from >= 0 ? static_cast<int>(result.tetOperator[from])
                                          : SwapOperator);
    bool moved = from < 0;
    for (int k = 0; k < 4; ++k)
    {
      const int n = result.tets[t][k];
      // NaN (an inserted node) compares unequal: moved.
      moved = moved || !(result.points[n] == pointsBefore[n]);
    }
    this->tetOptimized.push_back(moved ? 1 : 0);
    this->tetSolid.push_back(solid.solidId);
  }
  this->addBoundaryFaces(solid, result, this->tets.size() - result.tets.size());
  for (const auto& f : result.remainingFront)
  {
    this->frontTriangles.push_back({ out[f[0]], out[f[1]], out[f[2]] });
    this->frontSolid.push_back(solid.solidId);
  }
}

// The surface triangles of `solid` are faces of its tets (the surface nodes come first in the
// solid's numbering, before and after optimization); `firstTet` is its first tet here.
void TetMeshAssembly::addBoundaryFaces(const SolidInput& solid,
                                       const TetrahedralizeResult& result,
                                       size_t firstTet)
{
  const auto key = [](int a, int b, int c)
  {
    std::array<int, 3> k = { a, b, c };
    std::sort(k.begin(), k.end());
    return (static_cast<std::uint64_t>(k[0]) << 42) | (static_cast<std::uint64_t>(k[1]) << 21) |
           static_cast<std::uint64_t>(k[2]);
  };
  std::unordered_map<std::uint64_t, int> triangleAt;
  triangleAt.reserve(solid.surface.triangles.size());
  for (size_t i = 0; i < solid.surface.triangles.size(); ++i)
  {
    const auto& t = solid.surface.triangles[i];
    triangleAt.emplace(key(t[0], t[1], t[2]), static_cast<int>(i));
  }
  const int surfaceNodes = static_cast<int>(solid.inputIds.size());
  for (size_t t = 0; t < result.tets.size(); ++t)
  {
    const auto& tet = result.tets[t];
    for (int f = 0; f < 4; ++f)
    {
      const int a = tet[TetFaces[f][0]], b = tet[TetFaces[f][1]], c = tet[TetFaces[f][2]];
      if (a >= surfaceNodes || b >= surfaceNodes || c >= surfaceNodes)
      {
        continue;
      }
      const auto it = triangleAt.find(key(a, b, c));
      if (it != triangleAt.end())
      {
        const int faceId = solid.faceIds.empty() ? 0 : solid.faceIds[it->second];
        this->boundaryFaces.push_back({ static_cast<int>(firstTet + t), f, faceId });
      }
    }
  }
}

void TetMeshAssembly::repairCurvedElements(int threads)
{
  std::vector<bool> fixed(this->points.size());
  for (size_t i = 0; i < this->points.size(); ++i)
  {
    fixed[i] = this->inputPointIds[i] >= 0;
  }
  this->repair = repairCurvedTets(this->points, this->tets, fixed, true, threads);
}

} // namespace afm
