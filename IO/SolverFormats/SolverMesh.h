// What the solver-format writers need of a tetrahedral vtkUnstructuredGrid (port 0 of
// vtkAdvancingFrontTetrahedralize): the tets, their solids and their boundary faces grouped by
// B-Rep face, checked once for every writer; and the writers' shared file handling.
#ifndef afm_SolverMesh_h
#define afm_SolverMesh_h

#include "vtkType.h"

#include <array>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

class vtkPoints;
class vtkUnstructuredGrid;

namespace afm
{
// The local faces of a tetrahedron in VTK's order (vtkTetra::GetFaceArray): each is outward
// oriented (right-handed normal out of the tet) for a positive tet.
constexpr int TetFaceCorners[4][3] = { { 0, 1, 3 }, { 1, 2, 3 }, { 2, 0, 3 }, { 0, 2, 1 } };

// The mid-node (4..9, VTK_QUADRATIC_TETRA) on the edge between corners a and b.
int tetEdgeMidNode(int a, int b);

struct SolverBoundaryFace
{
  vtkIdType tet; // cell id in the grid
  int localFace; // 0..3 in VTK's order
  int faceId;    // the B-Rep face (BoundaryFaceId), or 0 when computed
  int solidId;   // the tet's solid
};

struct SolverMesh
{
  int nodesPerTet = 4; // 4 or 10
  vtkIdType numberOfTets = 0;
  std::vector<vtkIdType> connectivity; // nodesPerTet point ids per tet, VTK's node order
  std::vector<int> solidIds;           // per tet (0 when the grid has no SolidId)
  std::vector<int> solids;             // the distinct solid ids, ascending
  // Every tet face on a B-Rep face, ordered by (faceId, solidId, tet, localFace). A face shared
  // by two solids appears once per side.
  std::vector<SolverBoundaryFace> boundaryFaces;
  std::vector<int> faces;        // the distinct face ids, ascending
  std::vector<char> usedPoints;  // per grid point: referenced by a tet
  bool boundaryComputed = false; // no BoundaryFaceId: faces used by one tet, all face 0
  vtkPoints* points = nullptr;

  // The point ids of a boundary face's triangle in the face's orientation (outward from its
  // tet): 3 corners, then for 10-node tets the mid-nodes on edges (0,1), (1,2), (2,0).
  std::vector<vtkIdType> faceNodes(const SolverBoundaryFace& face) const;
};

// Fills `mesh` from `grid`. Returns an empty string, or why the grid cannot be written: no grid
// or no tets, cells other than 4- or 10-node tets (an unfinished front's triangles, Operator
// -1, get their own message: the mesh is incomplete), mixed orders, bad SolidId /
// BoundaryFaceId arrays, point ids out of range, non-finite coordinates.
std::string extractSolverMesh(vtkUnstructuredGrid* grid, SolverMesh& mesh);

// `value` in at most maxChars characters: the shortest text that reads back as the same double
// when it fits, else scientific notation with as many digits as fit (maxChars >= 12).
std::string formatDouble(double value, int maxChars = 32);

// Writes `fileName` through `write` into a temporary file beside it, then renames it into place;
// on any failure the temporary file is removed, the target is left untouched and `error` says
// why. `write` returns false (with `error` set) to abandon the file.
bool writeFileAtomically(const std::string& fileName,
                         const std::function<bool(std::ostream&, std::string&)>& write,
                         std::string& error);
}

#endif
