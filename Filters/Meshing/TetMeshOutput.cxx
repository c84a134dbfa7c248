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
#include <cstdlib>
#include <limits>
#include <new>

namespace afm
{
namespace
{
// Every array's memory is allocated here, once, and handed to VTK: a failed allocation throws
// std::bad_alloc, which the filter reports as running out of memory. VTK's own allocation
// aborts the process when the address space runs out (seen under RLIMIT_AS).
template<typename Array>
vtkSmartPointer<Array> sizedArray(const char* name, vtkIdType n, int components = 1)
{
  using Value = typename Array::ValueType;
  auto a = vtkSmartPointer<Array>::New();
  a->SetName(name);
  a->SetNumberOfComponents(components);
  const vtkIdType values = n * components;
  if (values > 0)
  {
    auto* memory = static_cast<Value*>(std::malloc(sizeof(Value) * static_cast<size_t>(values)));
    if (!memory)
    {
      throw std::bad_alloc();
    }
    a->SetArray(memory, values, 0, vtkAbstractArray::VTK_DATA_ARRAY_FREE);
  }
  return a;
}

vtkSmartPointer<vtkDoubleArray> doubleArray(const char* name, vtkIdType n)
{
  return sizedArray<vtkDoubleArray>(name, n);
}

vtkSmartPointer<vtkIntArray> intArray(const char* name, vtkIdType n, int components = 1)
{
  return sizedArray<vtkIntArray>(name, n, components);
}

// A grid's cells in VTK's own arrays, each allocated once, filled cell by cell in order.
struct CellArrays
{
  vtkSmartPointer<vtkUnsignedCharArray> types;
  vtkSmartPointer<vtkIdTypeArray> offsets, connectivity;

  CellArrays(vtkIdType cells, vtkIdType connectivitySize)
    : types(sizedArray<vtkUnsignedCharArray>(nullptr, cells))
    , offsets(sizedArray<vtkIdTypeArray>(nullptr, cells + 1))
    , connectivity(sizedArray<vtkIdTypeArray>(nullptr, connectivitySize))
  {
    offsets->SetValue(0, 0);
  }

  // Cell `c` of `type` with `n` nodes, written by `fill(ids)`.
  template<typename Fill>
  void set(vtkIdType c, unsigned char type, int n, Fill fill)
  {
    types->SetValue(c, type);
    const vtkIdType begin = offsets->GetValue(c);
    fill(connectivity->GetPointer(begin));
    offsets->SetValue(c + 1, begin + n);
  }

  void setOn(vtkUnstructuredGrid* grid) const
  {
    vtkNew<vtkCellArray> cells;
    cells->SetData(offsets, connectivity);
    grid->SetCells(types, cells);
  }
};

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
  const int nodes = quadratic ? 6 : 3;
  CellArrays cells(n, n * nodes);
  auto faceId = intArray("FaceId", n);
  auto solidId = intArray("SolidId", n);
  auto elementId = sizedArray<vtkIdTypeArray>("ElementId", n);
  auto elementFace = intArray("ElementFace", n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    const BoundaryFace& b = mesh.boundaryFaces[i];
    const auto& cell = mesh.tets[b.tet];
    cells.set(i,
              quadratic ? VTK_QUADRATIC_TRIANGLE : VTK_TRIANGLE,
              nodes,
              [&](vtkIdType* ids)
              {
                for (int k = 0; k < 3; ++k)
                {
                  ids[k] = cell[TetFaces[b.face][k]];
                  if (quadratic)
                  {
                    ids[3 + k] = cell[TetFaceMidNodes[b.face][k]];
                  }
                }
              });
    faceId->SetValue(i, b.faceId);
    solidId->SetValue(i, mesh.tetSolid[b.tet]);
    elementId->SetValue(i, b.tet);
    elementFace->SetValue(i, b.face);
    faceOfTet->SetTypedComponent(b.tet, b.face, b.faceId);
  }
  cells.setOn(boundary);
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
  points->SetData(
    sizedArray<vtkDoubleArray>("Points", static_cast<vtkIdType>(mesh.points.size()), 3));
  for (size_t i = 0; i < mesh.points.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), mesh.points[i].data());
  }
  output->SetPoints(points);
  boundary->SetPoints(points);
  auto inputIds =
    sizedArray<vtkIdTypeArray>("InputPointId", static_cast<vtkIdType>(mesh.inputPointIds.size()));
  for (size_t i = 0; i < mesh.inputPointIds.size(); ++i)
  {
    inputIds->SetValue(static_cast<vtkIdType>(i), mesh.inputPointIds[i]);
  }
  output->GetPointData()->AddArray(inputIds);
  boundary->GetPointData()->AddArray(inputIds);

  const vtkIdType nTets = static_cast<vtkIdType>(mesh.tets.size());
  const vtkIdType nFront = static_cast<vtkIdType>(mesh.frontTriangles.size());
  const vtkIdType nCells = nTets + nFront;
  const int nodes = quadratic ? 10 : 4;
  CellArrays cells(nCells, nTets * nodes + nFront * 3);
  for (vtkIdType c = 0; c < nTets; ++c)
  {
    cells.set(c,
              quadratic ? VTK_QUADRATIC_TETRA : VTK_TETRA,
              nodes,
              [&](vtkIdType* ids) { std::copy_n(mesh.tets[c].begin(), nodes, ids); });
  }
  for (vtkIdType f = 0; f < nFront; ++f)
  {
    cells.set(nTets + f,
              VTK_TRIANGLE,
              3,
              [&](vtkIdType* ids) { std::copy_n(mesh.frontTriangles[f].begin(), 3, ids); });
  }
  cells.setOn(output);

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
