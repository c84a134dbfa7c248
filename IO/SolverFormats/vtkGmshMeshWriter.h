/**
 * @class vtkGmshMeshWriter
 * @brief Writes a mesh of 4- or 10-node tetrahedra as a Gmsh MSH 4.1 ASCII file (.msh) with
 * physical groups per solid and per B-Rep face.
 *
 * Input: as vtkCalculiXInpWriter (port 0 of vtkAdvancingFrontTetrahedralize; cell arrays
 * SolidId and BoundaryFaceId optional, with the same defaults). Written:
 * - `$PhysicalNames`: dimension 3 `SOLID_<k>` with tag k+1 for each SolidId k, dimension 2
 *   `FACE_<k>` with tag k+1 for each B-Rep face k (Gmsh tags are positive).
 * - `$Entities`: one volume (tag k+1, physical tag k+1) per solid, bounded by the surfaces of
 *   its faces (negative where the surface's triangles face into it); one surface (tag k+1,
 *   physical tag k+1) per B-Rep face; no points or curves.
 * - `$Nodes` in entity blocks: a node on a boundary triangle belongs to the surface of the
 *   lowest face it lies on, any other to the volume of the lowest solid using it; node tag n =
 *   VTK point n-1 (unused points left out); coordinates in the shortest form that reads back
 *   exactly.
 * - `$Elements` in entity blocks: the tets of each solid (type 4, or 11 for 10-node: Gmsh's
 *   order is VTK's with the last two mid-nodes swapped, edges 01 12 20 30 32 31), tag = VTK cell
 *   id + 1; then each face's triangles (type 2, or 9 for 6-node, mid-nodes on edges 01 12 20),
 *   once per face even where two solids share it, oriented outward from the lowest solid.
 *
 * Refused (an error, no file) like vtkCalculiXInpWriter; written under a temporary name and
 * renamed.
 */
#ifndef vtkGmshMeshWriter_h
#define vtkGmshMeshWriter_h

#include "afmIOSolverFormatsModule.h"

#include "vtkSolverMeshWriter.h"

class AFMIOSOLVERFORMATS_EXPORT vtkGmshMeshWriter : public vtkSolverMeshWriter
{
public:
  static vtkGmshMeshWriter* New();
  vtkTypeMacro(vtkGmshMeshWriter, vtkSolverMeshWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  vtkGmshMeshWriter() = default;
  ~vtkGmshMeshWriter() override = default;

  bool WriteMesh(std::ostream& out, const afm::SolverMesh& mesh) override;

private:
  vtkGmshMeshWriter(const vtkGmshMeshWriter&) = delete;
  void operator=(const vtkGmshMeshWriter&) = delete;
};

#endif
