// One tetrahedral mesh from the meshes of several solids: surface nodes shared where the solids
// share them (SolidNodeSharing), interior nodes appended, 4- or 10-node tets with the mid-nodes
// of curved boundary edges taken from the input surface, and the repair of the curved elements.
#pragma once

#include "CurvedMeshRepair.h"
#include "Tetrahedralizer.h"

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <map>
#include <unordered_map>
#include <utility>
#include <vector>

namespace afm
{

// The closed surface of one solid, its points numbered in the whole input.
struct SolidInput
{
  int solidId = 0;
  SurfaceTriangulation surface;       // corner points of this solid only
  std::vector<std::int64_t> inputIds; // surface.points[i] is input point inputIds[i]
  // The copy of input point inputIds[i] this solid uses: 0, unless solids meet at the point
  // without sharing a face through it (see SolidNodeSharing.h).
  std::vector<int> pointCopies;
  std::vector<int> faceIds; // the CAD face of each surface triangle (empty: face 0)
};

// The curved mid-node of a quadratic boundary edge: (min, max) input corner id -> input node.
struct InputMidNode
{
  std::int64_t inputId = -1;
  Eigen::Vector3d position;
};
using EdgeMidNodes = std::map<std::pair<std::int64_t, std::int64_t>, InputMidNode>;

// The Operator value of tets made by the optimizer (a swap or a node removal): one past the
// advancing front's operators.
constexpr int SwapOperator = operatorCount;

// VTK's (and the core's) 10-node tetrahedron: mid-nodes 4..9 on these corner pairs.
constexpr int TetEdges[6][2] = { { 0, 1 }, { 1, 2 }, { 2, 0 }, { 0, 3 }, { 1, 3 }, { 2, 3 } };

// VTK's local faces of a tetrahedron, corners ordered so that the normal (right-hand rule)
// points out of a positively oriented tet, and the mid-nodes of each face's edges in the
// 6-node triangle's order: (0,1), (1,2), (2,0) of the face's corners.
constexpr int TetFaces[4][3] = { { 0, 1, 3 }, { 1, 2, 3 }, { 2, 0, 3 }, { 0, 2, 1 } };
constexpr int TetFaceMidNodes[4][3] = { { 4, 8, 7 }, { 5, 9, 8 }, { 6, 7, 9 }, { 6, 5, 4 } };

// A boundary triangle of the mesh as the face of the one tet of its solid standing on it.
struct BoundaryFace
{
  int tet = 0;    // index into TetMeshAssembly::tets
  int face = 0;   // local face of that tet (TetFaces)
  int faceId = 0; // the CAD face (SolidInput::faceIds)
};
class TetMeshAssembly
{
public:
  // `midNodes` must outlive the assembly; `quadratic` selects 10-node tets.
  TetMeshAssembly(const EdgeMidNodes& midNodes, bool quadratic);

  // Adds the tetrahedra of one solid (and, when it failed, its remaining front as triangles)
  // and the faces they stand on of its surface.
  void addSolid(const SolidInput& solid, const TetrahedralizeResult& result);

  // The same after optimization: origin[t] is the advancing-front tet that tet t comes from (-1
  // for tets made by a swap or a collapse), pointsBefore[n] the position of node n before
  // optimization in the optimized numbering (NaN for a node the optimizer inserted, which counts
  // as moved). A tet is flagged optimized when it is new or one of its nodes moved.
  void addSolid(const SolidInput& solid,
                const TetrahedralizeResult& result,
                const std::vector<int>& origin,
                const std::vector<Eigen::Vector3d>& pointsBefore);

  // Curved boundary mid-nodes can invert thin boundary elements: moves the free nodes (interior
  // corners and interior mid-nodes) until every 10-node tet is valid everywhere, straightening
  // a boundary edge only as the last resort (see CurvedMeshRepair.h). Surface nodes never move.
  // The same result for any number of threads.
  void repairCurvedElements(int threads = 1);

  bool quadratic() const { return this->Quadratic; }

  std::vector<Eigen::Vector3d> points;
  std::vector<std::int64_t> inputPointIds; // per point, -1 for nodes the meshing made
  std::vector<std::array<int, 10>> tets;   // corners, then mid-nodes when quadratic
  std::vector<int> tetOperator, tetSolid, tetOptimized;
  // Every input triangle of every solid that a tet stands on, by solid then tet: a face two
  // solids share appears once for each.
  std::vector<BoundaryFace> boundaryFaces;
  std::vector<std::array<int, 3>> frontTriangles; // what is left of failed solids' fronts
  std::vector<int> frontSolid;
  CurvedRepairReport repair; // after repairCurvedElements()

private:
  void addBoundaryFaces(const SolidInput& solid,
                        const TetrahedralizeResult& result,
                        size_t firstTet);
  int outputPoint(std::int64_t inputId, int copy, const Eigen::Vector3d& position);
  int newPoint(std::int64_t inputId, const Eigen::Vector3d& position);
  int midNode(int a, int b);

  const EdgeMidNodes& MidNodes;
  bool Quadratic;
  std::map<std::pair<std::int64_t, int>, int> FromInput; // (input point, copy) -> point
  // (min, max) corner, as min << 32 | max -> mid-node; hashed: one look-up per edge of every
  // tet (a std::map took 0.1 s per 100k tets).
  std::unordered_map<std::uint64_t, int> EdgeMid;
};

} // namespace afm
