#include "TetMeshOutput.h"

#include "CurvedMeshRepair.h"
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
// VTK's 10-node tetrahedron: mid-nodes 4..9 on edges (0,1),(1,2),(2,0),(0,3),(1,3),(2,3).
constexpr int TetEdges[6][2] = { { 0, 1 }, { 1, 2 }, { 2, 0 }, { 0, 3 }, { 1, 3 }, { 2, 3 } };

vtkSmartPointer<vtkDoubleArray> doubleArray(const char* name, vtkIdType n)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfTuples(n);
  return a;
}

}

TetMeshOutput::TetMeshOutput(vtkDataSet* input, const TriangleSurfaceInput& surface, bool quadratic)
  : Input(input)
  , Surface(surface)
  , Quadratic(quadratic)
{
}

// The output point of copy `copy` of input point `inputId` (see SolidSurface::pointCopies).
vtkIdType TetMeshOutput::outputPoint(vtkIdType inputId, int copy)
{
  const auto key = std::make_pair(inputId, copy);
  auto it = this->FromInput.find(key);
  if (it != this->FromInput.end())
  {
    return it->second;
  }
  const vtkIdType id = this->newPoint(inputId);
  this->FromInput.emplace(key, id);
  return id;
}

vtkIdType TetMeshOutput::newPoint(vtkIdType inputId)
{
  double p[3];
  this->Input->GetPoint(inputId, p);
  const vtkIdType id = static_cast<vtkIdType>(this->Points.size());
  this->Points.emplace_back(p[0], p[1], p[2]);
  this->InputPointIds.push_back(inputId);
  return id;
}

// The mid-node of edge (a, b) of output points: the input's curved mid-node where the edge is
// a quadratic surface edge, else a straight midpoint shared by every tet on the edge.
vtkIdType TetMeshOutput::midNode(vtkIdType a, vtkIdType b)
{
  const auto key = std::make_pair(std::min(a, b), std::max(a, b));
  auto it = this->EdgeMid.find(key);
  if (it != this->EdgeMid.end())
  {
    return it->second;
  }
  vtkIdType mid = -1;
  const vtkIdType ia = this->InputPointIds[a], ib = this->InputPointIds[b];
  if (ia >= 0 && ib >= 0)
  {
    auto m = this->Surface.edgeMidNodes.find({ std::min(ia, ib), std::max(ia, ib) });
    if (m != this->Surface.edgeMidNodes.end())
    {
      // One per output edge: solids with their own copies of the corners get their own mid too.
      mid = this->newPoint(m->second);
    }
  }
  if (mid < 0)
  {
    mid = static_cast<vtkIdType>(this->Points.size());
    this->Points.push_back(0.5 * (this->Points[a] + this->Points[b]));
    this->InputPointIds.push_back(-1);
  }
  this->EdgeMid.emplace(key, mid);
  return mid;
}

// The Operator value of tets made by the optimizer (a swap or a node removal): one past the
// core's operators. Named "Swap" in OperatorNames.
constexpr int SwapOperator = operatorCount;

void TetMeshOutput::addSolid(const SolidSurface& solid, const TetrahedralizeResult& result)
{
  std::vector<int> origin(result.tets.size());
  for (size_t t = 0; t < origin.size(); ++t)
  {
    origin[t] = static_cast<int>(t);
  }
  this->addSolid(solid, result, origin, result.points);
}

void TetMeshOutput::addSolid(const SolidSurface& solid,
                             const TetrahedralizeResult& result,
                             const std::vector<int>& origin,
                             const std::vector<Eigen::Vector3d>& pointsBefore)
{
  // Core point i -> output point: surface points are the input's, new nodes are appended.
  std::vector<vtkIdType> out(result.points.size());
  for (size_t i = 0; i < result.points.size(); ++i)
  {
    if (i < solid.inputIds.size())
    {
      out[i] = this->outputPoint(solid.inputIds[i], solid.pointCopies[i]);
    }
    else
    {
      out[i] = static_cast<vtkIdType>(this->Points.size());
      this->Points.push_back(result.points[i]);
      this->InputPointIds.push_back(-1);
    }
  }
  for (size_t t = 0; t < result.tets.size(); ++t)
  {
    std::array<vtkIdType, 10> cell{};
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
    this->Tets.push_back(cell);
    const int from = origin[t];
    this->TetOperator.push_back(from >= 0 ? static_cast<int>(result.tetOperator[from])
                                          : SwapOperator);
    bool moved = from < 0;
    for (int k = 0; k < 4; ++k)
    {
      const int n = result.tets[t][k];
      // NaN (an inserted node) compares unequal: moved.
      moved = moved || !(result.points[n] == pointsBefore[n]);
    }
    this->TetOptimized.push_back(moved ? 1 : 0);
    this->TetSolid.push_back(solid.solidId);
  }
  for (const auto& f : result.remainingFront)
  {
    this->FrontTriangles.push_back({ out[f[0]], out[f[1]], out[f[2]] });
    this->FrontSolid.push_back(solid.solidId);
  }
}

// Curved boundary mid-nodes can invert thin boundary elements; move the free nodes (interior
// corners and interior mid-nodes) until every 10-node tet is valid everywhere, straightening a
// boundary edge only as the last resort. Surface nodes never move.
void TetMeshOutput::repairCurvedElements()
{
  std::vector<bool> fixed(this->Points.size());
  for (size_t i = 0; i < this->Points.size(); ++i)
  {
    fixed[i] = this->InputPointIds[i] >= 0;
  }
  std::vector<std::array<int, 10>> tets(this->Tets.size());
  for (size_t t = 0; t < this->Tets.size(); ++t)
  {
    for (int k = 0; k < 10; ++k)
    {
      tets[t][k] = static_cast<int>(this->Tets[t][k]);
    }
  }
  const CurvedRepairReport report = repairCurvedTets(this->Points, tets, fixed, true);
  this->InvalidCurvedBefore = report.invalidBefore;
  this->StraightenedEdges = report.straightenedEdges;
  this->StraightenedElements = report.straightenedElements;
  this->InvalidCurvedAfter = report.invalidAfter;
}

MeshQualitySummary TetMeshOutput::finish(vtkUnstructuredGrid* output)
{
  if (this->Quadratic)
  {
    this->repairCurvedElements();
  }
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(this->Points.size()));
  for (size_t i = 0; i < this->Points.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), this->Points[i].data());
  }
  output->SetPoints(points);
  vtkNew<vtkIdTypeArray> inputIds;
  inputIds->SetName("InputPointId");
  inputIds->SetNumberOfTuples(static_cast<vtkIdType>(this->InputPointIds.size()));
  for (size_t i = 0; i < this->InputPointIds.size(); ++i)
  {
    inputIds->SetValue(static_cast<vtkIdType>(i), this->InputPointIds[i]);
  }
  output->GetPointData()->AddArray(inputIds);

  const vtkIdType nTets = static_cast<vtkIdType>(this->Tets.size());
  const vtkIdType nFront = static_cast<vtkIdType>(this->FrontTriangles.size());
  const vtkIdType nCells = nTets + nFront;
  output->Allocate(nCells);
  const int nodes = this->Quadratic ? 10 : 4;
  for (const auto& cell : this->Tets)
  {
    output->InsertNextCell(this->Quadratic ? VTK_QUADRATIC_TETRA : VTK_TETRA, nodes, cell.data());
  }
  for (const auto& tri : this->FrontTriangles)
  {
    output->InsertNextCell(VTK_TRIANGLE, 3, tri.data());
  }

  auto s = doubleArray("NormalizedRadiusRatio", nCells);
  auto minDihedral = doubleArray("MinDihedralAngle", nCells);
  auto maxDihedral = doubleArray("MaxDihedralAngle", nCells);
  auto volume = doubleArray("Volume", nCells);
  auto jacobian = doubleArray("ScaledJacobian", nCells);
  vtkNew<vtkIntArray> op;
  op->SetName("Operator");
  op->SetNumberOfTuples(nCells);
  vtkNew<vtkIntArray> solid;
  solid->SetName("SolidId");
  solid->SetNumberOfTuples(nCells);
  vtkNew<vtkIntArray> optimized;
  optimized->SetName("Optimized");
  optimized->SetNumberOfTuples(nCells);

  MeshQualitySummary summary;
  for (vtkIdType c = 0; c < nTets; ++c)
  {
    const auto& cell = this->Tets[c];
    const Eigen::Vector3d &p0 = this->Points[cell[0]], &p1 = this->Points[cell[1]],
                          &p2 = this->Points[cell[2]], &p3 = this->Points[cell[3]];
    const double q = normalizedRadiusRatio(p0, p1, p2, p3);
    const DihedralRange d = dihedralAngles(p0, p1, p2, p3);
    s->SetValue(c, q);
    minDihedral->SetValue(c, d.minDegrees);
    maxDihedral->SetValue(c, d.maxDegrees);
    volume->SetValue(c, tetVolume(p0, p1, p2, p3));
    // Reported for 4-node tets too (straight mid-nodes), so every order and every MPI rank
    // has the same arrays.
    std::array<Eigen::Vector3d, 10> nodes10;
    for (int k = 0; k < 4; ++k)
    {
      nodes10[k] = this->Points[cell[k]];
    }
    for (int e = 0; e < 6; ++e)
    {
      nodes10[4 + e] = this->Quadratic ? this->Points[cell[4 + e]]
                                       : 0.5 * (nodes10[TetEdges[e][0]] + nodes10[TetEdges[e][1]]);
    }
    jacobian->SetValue(c, quadraticTetScaledJacobian(nodes10));
    op->SetValue(c, this->TetOperator[c]);
    optimized->SetValue(c, this->TetOptimized[c]);
    solid->SetValue(c, this->TetSolid[c]);
    summary.addElement(q, d.minDegrees);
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
    solid->SetValue(c, this->FrontSolid[f]);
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

  vtkFieldData* fd = output->GetFieldData();
  vtkNew<vtkStringArray> names;
  names->SetName("OperatorNames");
  for (int i = 0; i < operatorCount; ++i)
  {
    names->InsertNextValue(operatorName(static_cast<Operator>(i)));
  }
  names->InsertNextValue("Swap"); // SwapOperator
  fd->AddArray(names);
  summary.invalidCurvedBefore = this->InvalidCurvedBefore;
  summary.straightenedEdges = this->StraightenedEdges;
  summary.straightenedElements = this->StraightenedElements;
  summary.invalidCurvedAfter = this->InvalidCurvedAfter;
  return summary;
}
}
