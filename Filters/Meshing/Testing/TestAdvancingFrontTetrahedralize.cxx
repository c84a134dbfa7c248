// vtkAdvancingFrontTetrahedralize as a VTK algorithm: its ports, the arrays it promises, the
// boundary port, solids that share a face, and solids that only touch along an edge (their nodes
// are not shared).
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

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <vector>

namespace
{
// Unit cubes at `offsets`, n x n squares per side, cell arrays SolidId = index and FaceId =
// 6 * index + 2 * axis + side; every cube has its own points (the filter merges equal
// coordinates).
vtkSmartPointer<vtkPolyData> cubes(const std::vector<std::array<double, 3>>& offsets, int n = 3)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> solidIds;
  solidIds->SetName("SolidId");
  vtkNew<vtkIntArray> faceIds;
  faceIds->SetName("FaceId");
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
              faceIds->InsertNextValue(static_cast<int>(6 * solid) + 2 * axis + side);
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
  poly->GetCellData()->AddArray(faceIds);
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
// The FaceId cubes() gives the side of cube `solid` that `p` lies on, -1 if none.
int cubeFaceAt(const double p[3], const std::array<double, 3>& offset, int solid)
{
  for (int axis = 0; axis < 3; ++axis)
  {
    for (int side = 0; side < 2; ++side)
    {
      if (std::abs(p[axis] - offset[axis] - side) < 1e-12)
      {
        return 6 * solid + 2 * axis + side;
      }
    }
  }
  return -1;
}

// Checks port 2 against port 0 and the cubes at `offsets`: every boundary triangle is the local
// face ElementFace of tet ElementId (same nodes, mid-nodes too), lies on side FaceId of cube
// SolidId, points out of its tet, and is the tet's BoundaryFaceId there. Returns the count.
vtkIdType checkBoundary(vtkAdvancingFrontTetrahedralize* filter,
                        const std::vector<std::array<double, 3>>& offsets,
                        bool faceIdsGiven)
{
  vtkUnstructuredGrid* mesh = filter->GetOutput();
  auto* boundary = vtkUnstructuredGrid::SafeDownCast(filter->GetOutputDataObject(2));
  EXPECT_NE(boundary, nullptr);
  if (!boundary)
  {
    return 0;
  }
  EXPECT_EQ(boundary->GetPoints(), mesh->GetPoints());
  vtkDataArray* faceId = boundary->GetCellData()->GetArray("FaceId");
  vtkDataArray* solidId = boundary->GetCellData()->GetArray("SolidId");
  vtkDataArray* elementId = boundary->GetCellData()->GetArray("ElementId");
  vtkDataArray* elementFace = boundary->GetCellData()->GetArray("ElementFace");
  vtkDataArray* faceOfTet = mesh->GetCellData()->GetArray("BoundaryFaceId");
  EXPECT_TRUE(faceId && solidId && elementId && elementFace && faceOfTet);
  if (!(faceId && solidId && elementId && elementFace && faceOfTet))
  {
    return 0;
  }
  EXPECT_EQ(faceOfTet->GetNumberOfComponents(), 4);
  const int faces[4][3] = { { 0, 1, 3 }, { 1, 2, 3 }, { 2, 0, 3 }, { 0, 2, 1 } };
  const bool quadratic = mesh->GetCellType(0) == VTK_QUADRATIC_TETRA;
  std::set<std::pair<vtkIdType, int>> seen;
  for (vtkIdType b = 0; b < boundary->GetNumberOfCells(); ++b)
  {
    const vtkIdType tet = static_cast<vtkIdType>(elementId->GetTuple1(b));
    const int f = static_cast<int>(elementFace->GetTuple1(b));
    const int solid = static_cast<int>(solidId->GetTuple1(b));
    EXPECT_TRUE(seen.insert({ tet, f }).second) << "tet face listed twice";
    EXPECT_EQ(boundary->GetCellType(b), quadratic ? VTK_QUADRATIC_TRIANGLE : VTK_TRIANGLE);
    EXPECT_EQ(mesh->GetCellData()->GetArray("SolidId")->GetTuple1(tet), solid);
    vtkIdType nt = 0, nb = 0;
    const vtkIdType *t = nullptr, *tri = nullptr;
    mesh->GetCellPoints(tet, nt, t);
    boundary->GetCellPoints(b, nb, tri);
    double centroid[3] = { 0, 0, 0 }, c[3] = { 0, 0, 0 }, p[3][3];
    for (int k = 0; k < 4; ++k)
    {
      double q[3];
      mesh->GetPoint(t[k], q);
      for (int i = 0; i < 3; ++i)
      {
        centroid[i] += q[i] / 4;
      }
    }
    for (int k = 0; k < 3; ++k)
    {
      EXPECT_EQ(tri[k], t[faces[f][k]]);
      boundary->GetPoint(tri[k], p[k]);
      for (int i = 0; i < 3; ++i)
      {
        c[i] += p[k][i] / 3;
      }
    }
    for (int k = 0; quadratic && k < 3; ++k)
    {
      // Flat sides: mid-node k halves the triangle's edge (k, k + 1), and is one of the tet's.
      double m[3];
      boundary->GetPoint(tri[3 + k], m);
      for (int i = 0; i < 3; ++i)
      {
        EXPECT_NEAR(m[i], 0.5 * (p[k][i] + p[(k + 1) % 3][i]), 1e-12);
      }
      EXPECT_NE(std::find(t + 4, t + 10, tri[3 + k]), t + 10);
    }
    const double u[3] = { p[1][0] - p[0][0], p[1][1] - p[0][1], p[1][2] - p[0][2] };
    const double v[3] = { p[2][0] - p[0][0], p[2][1] - p[0][1], p[2][2] - p[0][2] };
    const double n[3] = { u[1] * v[2] - u[2] * v[1],
                          u[2] * v[0] - u[0] * v[2],
                          u[0] * v[1] - u[1] * v[0] };
    EXPECT_GT(
      n[0] * (c[0] - centroid[0]) + n[1] * (c[1] - centroid[1]) + n[2] * (c[2] - centroid[2]), 0)
      << "boundary triangle " << b << " points into its tet";
    const int expected = faceIdsGiven ? cubeFaceAt(c, offsets[solid], solid) : 0;
    EXPECT_EQ(faceId->GetTuple1(b), expected) << "boundary triangle " << b;
    EXPECT_EQ(faceOfTet->GetComponent(tet, f), expected);
  }
  vtkIdType marked = 0;
  for (vtkIdType tet = 0; tet < mesh->GetNumberOfCells(); ++tet)
  {
    for (int f = 0; f < 4; ++f)
    {
      marked += faceOfTet->GetComponent(tet, f) >= 0;
    }
  }
  EXPECT_EQ(marked, boundary->GetNumberOfCells());
  return boundary->GetNumberOfCells();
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
                            "ScaledJacobian",
                            "BoundaryFaceId" })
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

TEST(AdvancingFrontTetrahedralize, BoundaryPortListsEveryInputTriangleOncePerSolid)
{
  const std::vector<std::array<double, 3>> offsets = { { 0, 0, 0 }, { 1, 0, 0 } };
  for (int order : { vtkAdvancingFrontTetrahedralize::ORDER_LINEAR,
                     vtkAdvancingFrontTetrahedralize::ORDER_QUADRATIC })
  {
    vtkNew<vtkAdvancingFrontTetrahedralize> filter;
    filter->SetInputData(cubes(offsets));
    filter->SetOrder(order);
    filter->Update();
    // 2 cubes x 6 sides x 18 triangles: the glued side is listed once for each cube.
    EXPECT_EQ(checkBoundary(filter, offsets, true), 216) << "order " << order;
  }
}

TEST(AdvancingFrontTetrahedralize, BoundaryOfASurfaceWithoutFaceIdIsFaceZero)
{
  vtkSmartPointer<vtkPolyData> cube = cubes({ { 0, 0, 0 } });
  cube->GetCellData()->RemoveArray("FaceId");
  vtkNew<vtkAdvancingFrontTetrahedralize> filter;
  filter->SetInputData(cube);
  filter->Update();
  EXPECT_EQ(checkBoundary(filter, { { 0, 0, 0 } }, false), 108);
}

TEST(AdvancingFrontTetrahedralize, StatisticsCountWhatMadeTheElements)
{
  for (bool optimize : { false, true })
  {
    vtkNew<vtkAdvancingFrontTetrahedralize> filter;
    filter->SetInputData(cubes({ { 0, 0, 0 }, { 1, 0, 0 } }));
    filter->SetOptimize(optimize);
    filter->Update();
    vtkUnstructuredGrid* mesh = filter->GetOutput();
    vtkFieldData* fd = mesh->GetFieldData();
    vtkDataArray* perOperator = fd->GetArray("ElementsPerOperator");
    vtkDataArray* perLevel = fd->GetArray("ElementsPerCheckLevel");
    ASSERT_NE(perOperator, nullptr);
    ASSERT_NE(perLevel, nullptr);
    for (const char* name : { "AdvancingFrontSteps", "Recoveries", "FallbackRuns" })
    {
      ASSERT_NE(fd->GetArray(name), nullptr) << name;
    }
    // One count per OperatorNames entry, equal to the Operator cell array's.
    auto* names = vtkStringArray::SafeDownCast(fd->GetAbstractArray("OperatorNames"));
    ASSERT_EQ(perOperator->GetNumberOfTuples(), names->GetNumberOfValues());
    std::vector<vtkIdType> counted(static_cast<size_t>(names->GetNumberOfValues()), 0);
    vtkDataArray* op = mesh->GetCellData()->GetArray("Operator");
    for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
    {
      ++counted[static_cast<size_t>(op->GetTuple1(c))];
    }
    for (vtkIdType i = 0; i < perOperator->GetNumberOfTuples(); ++i)
    {
      EXPECT_EQ(perOperator->GetTuple1(i), counted[static_cast<size_t>(i)]) << names->GetValue(i);
    }
    // Without optimization or recovery every element was built by the front at some level.
    double built = 0;
    for (vtkIdType level = 0; level < perLevel->GetNumberOfTuples(); ++level)
    {
      built += perLevel->GetTuple1(level);
    }
    EXPECT_GT(fd->GetArray("AdvancingFrontSteps")->GetTuple1(0), 0);
    if (!optimize && fd->GetArray("Recoveries")->GetTuple1(0) == 0)
    {
      EXPECT_EQ(built, mesh->GetNumberOfCells());
    }
    EXPECT_GT(perLevel->GetTuple1(0), 0.9 * built) << "the strict checks did most of it";
  }
}
