// vtkAdvancingFrontTetrahedralize as a VTK algorithm: its ports, the arrays it promises, solids
// that share a face, and solids that only touch along an edge (their nodes are not shared).
#include "vtkAdvancingFrontTetrahedralize.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"

#include <gtest/gtest.h>

#include <array>
#include <map>
#include <set>
#include <vector>

namespace
{
// Unit cubes at `offsets`, n x n squares per side, cell array SolidId = index; every cube has
// its own points (the filter merges equal coordinates).
vtkSmartPointer<vtkPolyData> cubes(const std::vector<std::array<double, 3>>& offsets, int n = 3)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> solidIds;
  solidIds->SetName("SolidId");
  for (size_t solid = 0; solid < offsets.size(); ++solid)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      for (int side = 0; side < 2; ++side)
      {
        const vtkIdType base = points->GetNumberOfPoints();
        for (int i = 0; i <= n; ++i)
        {
          for (int j = 0; j <= n; ++j)
          {
            double p[3];
            p[axis] = side;
            p[(axis + 1) % 3] = double(i) / n;
            p[(axis + 2) % 3] = double(j) / n;
            points->InsertNextPoint(
              p[0] + offsets[solid][0], p[1] + offsets[solid][1], p[2] + offsets[solid][2]);
          }
        }
        for (int i = 0; i < n; ++i)
        {
          for (int j = 0; j < n; ++j)
          {
            const vtkIdType a = base + i * (n + 1) + j, b = a + n + 1;
            const std::array<std::array<vtkIdType, 3>, 2> quad{ { { a, b, b + 1 },
                                                                  { a, b + 1, a + 1 } } };
            for (auto t : quad)
            {
              if (!side)
              {
                std::swap(t[1], t[2]);
              }
              polys->InsertNextCell(3, t.data());
              solidIds->InsertNextValue(static_cast<int>(solid));
            }
          }
        }
      }
    }
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetPolys(polys);
  poly->GetCellData()->AddArray(solidIds);
  return poly;
}

// Output points per distinct input position.
std::map<std::array<double, 3>, int> pointsPerPosition(vtkUnstructuredGrid* mesh)
{
  std::map<std::array<double, 3>, int> count;
  vtkDataArray* input = mesh->GetPointData()->GetArray("InputPointId");
  for (vtkIdType i = 0; i < mesh->GetNumberOfPoints(); ++i)
  {
    if (input->GetTuple1(i) >= 0)
    {
      std::array<double, 3> p;
      mesh->GetPoint(i, p.data());
      ++count[p];
    }
  }
  return count;
}
} // namespace

TEST(AdvancingFrontTetrahedralize, PortsArraysAndFieldData)
{
  vtkNew<vtkAdvancingFrontTetrahedralize> filter;
  filter->SetInputData(cubes({ { 0, 0, 0 } }));
  filter->SetOrder(vtkAdvancingFrontTetrahedralize::ORDER_QUADRATIC);
  filter->Update();
  vtkUnstructuredGrid* mesh = vtkUnstructuredGrid::SafeDownCast(filter->GetOutputDataObject(0));
  vtkTable* histogram = vtkTable::SafeDownCast(filter->GetOutputDataObject(1));
  ASSERT_NE(mesh, nullptr);
  ASSERT_NE(histogram, nullptr);
  ASSERT_GT(mesh->GetNumberOfCells(), 0);
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    ASSERT_EQ(mesh->GetCellType(c), VTK_QUADRATIC_TETRA);
  }
  for (const char* name : { "NormalizedRadiusRatio",
                            "MinDihedralAngle",
                            "MaxDihedralAngle",
                            "Volume",
                            "Operator",
                            "Optimized",
                            "SolidId",
                            "ScaledJacobian" })
  {
    EXPECT_NE(mesh->GetCellData()->GetArray(name), nullptr) << name;
  }
  EXPECT_NE(mesh->GetPointData()->GetArray("InputPointId"), nullptr);
  auto* names =
    vtkStringArray::SafeDownCast(mesh->GetFieldData()->GetAbstractArray("OperatorNames"));
  ASSERT_NE(names, nullptr);
  EXPECT_EQ(names->GetValue(names->GetNumberOfValues() - 1), "Swap");
  EXPECT_EQ(histogram->GetNumberOfRows(), 10);
  double volume = 0;
  vtkDataArray* volumes = mesh->GetCellData()->GetArray("Volume");
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    volume += volumes->GetTuple1(c);
  }
  EXPECT_NEAR(volume, 1.0, 1e-9);
}

TEST(AdvancingFrontTetrahedralize, SolidsGluedAlongAFaceShareItsNodes)
{
  vtkNew<vtkAdvancingFrontTetrahedralize> filter;
  filter->SetInputData(cubes({ { 0, 0, 0 }, { 1, 0, 0 } }));
  filter->Update();
  vtkUnstructuredGrid* mesh = filter->GetOutput();
  for (const auto& [position, count] : pointsPerPosition(mesh))
  {
    EXPECT_EQ(count, 1) << position[0] << " " << position[1] << " " << position[2];
  }
  std::set<int> solids;
  vtkDataArray* solidIds = mesh->GetCellData()->GetArray("SolidId");
  for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
  {
    solids.insert(static_cast<int>(solidIds->GetTuple1(c)));
  }
  EXPECT_EQ(solids, (std::set<int>{ 0, 1 }));
}

TEST(AdvancingFrontTetrahedralize, SolidsTouchingAlongAnEdgeKeepTheirOwnNodes)
{
  vtkNew<vtkAdvancingFrontTetrahedralize> filter;
  filter->SetInputData(cubes({ { 0, 0, 0 }, { 1, 1, 0 } }));
  filter->Update();
  int doubled = 0;
  for (const auto& [position, count] : pointsPerPosition(filter->GetOutput()))
  {
    EXPECT_LE(count, 2);
    doubled += count == 2;
    if (count == 2)
    {
      EXPECT_DOUBLE_EQ(position[0], 1.0); // on the common edge x = y = 1
      EXPECT_DOUBLE_EQ(position[1], 1.0);
    }
  }
  EXPECT_EQ(doubled, 4); // the edge's 4 nodes (3 segments)
}
