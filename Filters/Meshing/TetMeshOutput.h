// Converts the core's tetrahedral mesh (TetMeshAssembly) into a vtkUnstructuredGrid of 4- or
// 10-node tetrahedra with the quality arrays, and the summary of its quality.
#ifndef afm_TetMeshOutput_h
#define afm_TetMeshOutput_h

#include "MeshQualitySummary.h"
#include "TetMeshAssembly.h"

class vtkUnstructuredGrid;

namespace afm
{
// Cell arrays NormalizedRadiusRatio, MinDihedralAngle, MaxDihedralAngle, Volume, Operator,
// Optimized, SolidId, ScaledJacobian (of the curved element for 10-node cells), BoundaryFaceId
// (4 components: the FaceId each local face of the tet stands on in VTK's face order, -1 inside);
// point array InputPointId; field data OperatorNames. A failed solid's remaining front follows
// the tets as triangles (Operator -1). `boundary` gets the boundary triangles (3- or 6-node) on
// the same points with cell arrays FaceId, SolidId, ElementId (the tet's cell in `output`) and
// ElementFace (its local face). Returns the quality summary of the tetrahedra. The per-cell
// measures are computed on `threads` threads; the result does not depend on it.
MeshQualitySummary writeTetMesh(const TetMeshAssembly& mesh,
                                vtkUnstructuredGrid* output,
                                vtkUnstructuredGrid* boundary,
                                int threads = 1);
}

#endif
