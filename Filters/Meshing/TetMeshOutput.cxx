#include "TetMeshOutput.h"

#include "ParallelFor.h"
#include "Quality.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <limits>

namespace afm
{
namespace
{
vtkSmartPointer<vtkDoubleArray> doubleArray(const char* name, vtkIdType n)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfTuples(n);
  return a;
}

vtkSmartPointer<vtkIntArray> intArray(const char* name, vtkIdType n, int components = 1)
{
  auto a = vtkSmartPointer<vtkIntArray>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  a->SetNumberOfTuples(n);
  return a;
}

// The boundary triangles on the points of the volume mesh, and per tet the face id of each of
// its local faces (-1 inside) on `tetCells`.
void writeBoundary(const TetMeshAssembly& mesh,
                   vtkIdType nCells,
                   vtkCellData* tetCells,
                   vtkUnstructuredGrid* boundary)
{
  const bool quadratic = mesh.quadratic();
  auto faceOfTet = intArray("BoundaryFaceId", nCells, 4);
  faceOfTet->Fill(-1);
  const vtkIdType n = static_cast<vtkIdType>(mesh.boundaryFaces.size());
  boundary->Allocate(n);
  auto faceId = intArray("FaceId", n);
  auto solidId = intArray("SolidId", n);
  auto elementId = vtkSmartPointer<vtkIdTypeArray>::New();
  elementId->SetName("ElementId");
  elementId->SetNumberOfTuples(n);
  auto elementFace = intArray("ElementFace", n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const BoundaryFace& b = mesh.boundaryFaces[i];
    const auto& cell = mesh.tets[b.tet];
    vtkIdType ids[6];
    for (int k = 0; k < 3; ++k)
    {
      ids[k] = cell[TetFaces[b.face][k]];
      ids[3 + k] = cell[TetFaceMidNodes[b.face][k]];
    }
    boundary->InsertNextCell(
      quadratic ? VTK_QUADRATIC_TRIANGLE : VTK_TRIANGLE, quadratic ? 6 : 3, ids);
    faceId->SetValue(i, b.faceId);
    solidId->SetValue(i, mesh.tetSolid[b.tet]);
    elementId->SetValue(i, b.tet);
    elementFace->SetValue(i, b.face);
    faceOfTet->SetTypedComponent(b.tet, b.face, b.faceId);
  }
  vtkCellData* cd = boundary->GetCellData();
  cd->AddArray(faceId);
  cd->AddArray(solidId);
  cd->AddArray(elementId);
  cd->AddArray(elementFace);
  tetCells->AddArray(faceOfTet);
}
}

MeshQualitySummary writeTetMesh(const TetMeshAssembly& mesh,
                                vtkUnstructuredGrid* output,
                                vtkUnstructuredGrid* boundary,
                                int threads)
{
  const bool quadratic = mesh.quadratic();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.points.size()));
  for (size_t i = 0; i < mesh.points.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), mesh.points[i].data());
  }
  output->SetPoints(points);
  boundary->SetPoints(points);
  vtkNew<vtkIdTypeArray> inputIds;
  inputIds->SetName("InputPointId");
  inputIds->SetNumberOfTuples(static_cast<vtkIdType>(mesh.inputPointIds.size()));
  for (size_t i = 0; i < mesh.inputPointIds.size(); ++i)
  {
    inputIds->SetValue(static_cast<vtkIdType>(i), mesh.inputPointIds[i]);
  }
  output->GetPointData()->AddArray(inputIds);
  boundary->GetPointData()->AddArray(inputIds);

  const vtkIdType nTets = static_cast<vtkIdType>(mesh.tets.size());
  const vtkIdType nFront = static_cast<vtkIdType>(mesh.frontTriangles.size());
  const vtkIdType nCells = nTets + nFront;
  output->Allocate(nCells);
  const int nodes = quadratic ? 10 : 4;
  for (const auto& cell : mesh.tets)
  {
    std::array<vtkIdType, 10> ids;
    std::copy(cell.begin(), cell.end(), ids.begin());
    output->InsertNextCell(quadratic ? VTK_QUADRATIC_TETRA : VTK_TETRA, nodes, ids.data());
  }
  for (const auto& tri : mesh.frontTriangles)
  {
    const vtkIdType ids[3] = { tri[0], tri[1], tri[2] };
    output->InsertNextCell(VTK_TRIANGLE, 3, ids);
  }

  auto s = doubleArray("NormalizedRadiusRatio", nCells);
  auto minDihedral = doubleArray("MinDihedralAngle", nCells);
  auto maxDihedral = doubleArray("MaxDihedralAngle", nCells);
  auto volume = doubleArray("Volume", nCells);
  auto jacobian = doubleArray("ScaledJacobian", nCells);
  auto op = intArray("Operator", nCells);
  auto solid = intArray("SolidId", nCells);
  auto optimized = intArray("Optimized", nCells);

  // The per-tet measures on `threads` threads (each tet's own entries), the summary after them
  // in tet order: the same for any thread count.
  parallelFor(
    static_cast<std::size_t>(nTets),
    threads,
    4096,
    [&](std::size_t first, std::size_t last)
    {
      for (vtkIdType c = static_cast<vtkIdType>(first); c < static_cast<vtkIdType>(last); ++c)
      {
        const auto& cell = mesh.tets[c];
        const Eigen::Vector3d &p0 = mesh.points[cell[0]], &p1 = mesh.points[cell[1]],
                              &p2 = mesh.points[cell[2]], &p3 = mesh.points[cell[3]];
        const DihedralRange d = dihedralAngles(p0, p1, p2, p3);
        s->SetValue(c, tetRadiusRatio(p0, p1, p2, p3));
        minDihedral->SetValue(c, d.minDegrees);
        maxDihedral->SetValue(c, d.maxDegrees);
        volume->SetValue(c, tetVolume(p0, p1, p2, p3));
        // Reported for 4-node tets too (straight mid-nodes), so every order and every
        // MPI rank has the same arrays.
        std::array<Eigen::Vector3d, 10> nodes10;
        for (int k = 0; k < 4; ++k)
        {
          nodes10[k] = mesh.points[cell[k]];
        }
        for (int e = 0; e < 6; ++e)
        {
          nodes10[4 + e] = quadratic ? mesh.points[cell[4 + e]]
                                     : 0.5 * (nodes10[TetEdges[e][0]] + nodes10[TetEdges[e][1]]);
        }
        jacobian->SetValue(c, quadraticTetScaledJacobian(nodes10));
        op->SetValue(c, mesh.tetOperator[c]);
        optimized->SetValue(c, mesh.tetOptimized[c]);
        solid->SetValue(c, mesh.tetSolid[c]);
      }
    });
  MeshQualitySummary summary;
  for (vtkIdType c = 0; c < nTets; ++c)
  {
    summary.addElement(s->GetValue(c), minDihedral->GetValue(c));
    summary.elementsPerOperator[static_cast<size_t>(mesh.tetOperator[c])] += 1;
  }
  for (vtkIdType f = 0; f < nFront; ++f)
  {
    const vtkIdType c = nTets + f;
    s->SetValue(c, 0);
    minDihedral->SetValue(c, 0);
    maxDihedral->SetValue(c, 0);
    volume->SetValue(c, 0);
    jacobian->SetValue(c, 0);
    op->SetValue(c, -1); // not an element: the front left where meshing stopped
    optimized->SetValue(c, 0);
    solid->SetValue(c, mesh.frontSolid[f]);
  }
  vtkCellData* cd = output->GetCellData();
  cd->AddArray(s);
  cd->AddArray(minDihedral);
  cd->AddArray(maxDihedral);
  cd->AddArray(volume);
  cd->AddArray(op);
  cd->AddArray(optimized);
  cd->AddArray(solid);
  cd->AddArray(jacobian);
  writeBoundary(mesh, nCells, cd, boundary);

  vtkFieldData* fd = output->GetFieldData();
  vtkNew<vtkStringArray> names;
  names->SetName("OperatorNames");
  for (int i = 0; i < operatorCount; ++i)
  {
    names->InsertNextValue(operatorName(static_cast<Operator>(i)));
  }
  names->InsertNextValue("Swap"); // SwapOperator
  fd->AddArray(names);
  summary.invalidCurvedBefore = mesh.repair.invalidBefore;
  summary.straightenedEdges = mesh.repair.straightenedEdges;
  summary.straightenedElements = mesh.repair.straightenedElements;
  summary.invalidCurvedAfter = mesh.repair.invalidAfter;
  return summary;
}
}
