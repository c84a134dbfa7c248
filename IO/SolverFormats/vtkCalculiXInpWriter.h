/**
 * @class vtkCalculiXInpWriter
 * @brief Writes a mesh of 4- or 10-node tetrahedra as a CalculiX/Abaqus input file (.inp)
 * holding the model only (no *STEP), for a deck to *INCLUDE.
 *
 * Input: a vtkUnstructuredGrid of VTK_TETRA or VTK_QUADRATIC_TETRA (port 0 of
 * vtkAdvancingFrontTetrahedralize), positively oriented, with the optional cell arrays
 * SolidId (int) and BoundaryFaceId (int, 4 components: per local face in VTK's order the
 * B-Rep face id, -1 inside). Without SolidId every tet is in solid 0; without BoundaryFaceId
 * the faces used by exactly one tet are face 0.
 *
 * Written (names fixed; decks refer to them):
 * - `*NODE, NSET=NALL`: node n = grid point n-1 (points no tet uses are left out);
 *   coordinates in the shortest form that reads back exactly, else with as many digits as
 *   CalculiX's 20-character field holds (14 or more significant digits).
 * - `*ELEMENT, TYPE=C3D4|C3D10, ELSET=SOLID_<k>` for each SolidId k: element e = cell e-1.
 *   C3D10's node order is VTK's (corners, then edges 12, 23, 31, 14, 24, 34).
 * - `*ELSET, ELSET=EALL, GENERATE`: every element.
 * - for each B-Rep face k: `*NSET, NSET=FACE_<k>` (every node of its triangles, mid-nodes
 *   included) and `*SURFACE, NAME=S_FACE_<k>, TYPE=ELEMENT` with lines `<element>, S<n>`;
 *   CalculiX's tet faces are S1 = {1,2,3}, S2 = {1,2,4}, S3 = {2,3,4}, S4 = {1,3,4} (its
 *   ifacet table), so VTK's local
 *   faces 0, 1, 2, 3 are S2, S3, S4, S1. A face between two solids is listed for the tets on
 *   both sides.
 *
 * The mesh is refused (an error, no file) when it holds anything but tets of one order, in
 * particular the triangles of an unfinished front (Operator -1). The file is written under a
 * temporary name and renamed, so a failed write leaves no partial file.
 */
#ifndef vtkCalculiXInpWriter_h
#define vtkCalculiXInpWriter_h

#include "afmIOSolverFormatsModule.h"

#include "vtkSolverMeshWriter.h"

class AFMIOSOLVERFORMATS_EXPORT vtkCalculiXInpWriter : public vtkSolverMeshWriter
{
public:
  static vtkCalculiXInpWriter* New();
  vtkTypeMacro(vtkCalculiXInpWriter, vtkSolverMeshWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkCalculiXInpWriter() = default;
  ~vtkCalculiXInpWriter() override = default;

  bool WriteMesh(std::ostream& out, const afm::SolverMesh& mesh) override;

private:
  vtkCalculiXInpWriter(const vtkCalculiXInpWriter&) = delete;
  void operator=(const vtkCalculiXInpWriter&) = delete;
};

#endif
