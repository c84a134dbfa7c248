// Assembles the meshing core's per-solid tetrahedra into one vtkUnstructuredGrid of 4- or
// 10-node tetrahedra with the quality arrays, and the histogram / summary of its quality.
#ifndef afm_TetMeshOutput_h
#define afm_TetMeshOutput_h

#include "MeshQualitySummary.h"
#include "TriangleSurfaceInput.h"

#include "vtkSmartPointer.h"

#include <map>
#include <vector>

class vtkDataSet;
class vtkUnstructuredGrid;

namespace afm
{
class TetMeshOutput
{
public:
  // `input` supplies the coordinates of the surface points; `quadratic` selects 10-node output.
  TetMeshOutput(vtkDataSet* input, const TriangleSurfaceInput& surface, bool quadratic);

  // Adds the tetrahedra of one solid (and, when it failed, its remaining front as triangles).
  void addSolid(const SolidSurface& solid, const TetrahedralizeResult& result);

  // The same after optimization: origin[t] is the advancing-front tet that tet t comes from (-1
  // for tets made by a swap or a collapse), pointsBefore[n] the position of output node n before
  // optimization (in the output numbering: see MeshedSolid::pointsBefore; NaN for a node the
  // optimizer inserted, which counts as moved). A tet is flagged optimized when it is new or one
  // of its nodes moved.
  void addSolid(const SolidSurface& solid,
                const TetrahedralizeResult& result,
                const std::vector<int>& origin,
                const std::vector<Eigen::Vector3d>& pointsBefore);

  // Cell arrays NormalizedRadiusRatio, MinDihedralAngle, MaxDihedralAngle, Volume, Operator,
  // SolidId, ScaledJacobian (of the curved element for 10-node cells); point array InputPointId;
  // field data OperatorNames. Returns the quality summary of these elements.
  MeshQualitySummary finish(vtkUnstructuredGrid* output);

  // 10-node tets inverted somewhere before the repair, boundary edges straightened by it, and
  // those still inverted after it (valid after finish()).
  int InvalidCurvedBefore = 0;
  int StraightenedEdges = 0;
  int StraightenedElements = 0; // made straight-sided as the repair's last resort
  int InvalidCurvedAfter = 0;

private:
  void repairCurvedElements();
  vtkIdType outputPoint(vtkIdType inputId, int copy);
  vtkIdType newPoint(vtkIdType inputId);
  vtkIdType midNode(vtkIdType a, vtkIdType b);

  vtkDataSet* Input;
  const TriangleSurfaceInput& Surface;
  bool Quadratic;
  std::vector<Eigen::Vector3d> Points;
  std::vector<vtkIdType> InputPointIds;                     // per output point, -1 for new nodes
  std::map<std::pair<vtkIdType, int>, vtkIdType> FromInput; // (input point, copy) -> output
  std::map<std::pair<vtkIdType, vtkIdType>, vtkIdType> EdgeMid;
  std::vector<std::array<vtkIdType, 10>> Tets; // corners, then mid-nodes when quadratic
  std::vector<int> TetOperator, TetSolid, TetOptimized;
  std::vector<std::array<vtkIdType, 3>> FrontTriangles;
  std::vector<int> FrontSolid;
};
}

#endif
