#include "SolverMesh.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkSmartPointer.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <unistd.h>

namespace afm
{
int tetEdgeMidNode(int a, int b)
{
  if (a > b)
  {
    std::swap(a, b);
  }
  // VTK_QUADRATIC_TETRA: 4 = (0,1), 5 = (1,2), 6 = (2,0), 7 = (0,3), 8 = (1,3), 9 = (2,3).
  static const int mid[4][4] = {
    { -1, 4, 6, 7 }, { 4, -1, 5, 8 }, { 6, 5, -1, 9 }, { 7, 8, 9, -1 }
  };
  return mid[a][b];
}

std::vector<vtkIdType> SolverMesh::faceNodes(const SolverBoundaryFace& face) const
{
  const vtkIdType* tet = this->connectivity.data() + face.tet * this->nodesPerTet;
  const int* c = TetFaceCorners[face.localFace];
  std::vector<vtkIdType> nodes = { tet[c[0]], tet[c[1]], tet[c[2]] };
  if (this->nodesPerTet == 10)
  {
    for (int e = 0; e < 3; ++e)
    {
      nodes.push_back(tet[tetEdgeMidNode(c[e], c[(e + 1) % 3])]);
    }
  }
  return nodes;
}

namespace
{
std::string cellTypeName(int type)
{
  switch (type)
  {
    case VTK_VERTEX:
      return "vertex";
    case VTK_LINE:
      return "line";
    case VTK_TRIANGLE:
      return "triangle";
    case VTK_QUADRATIC_TRIANGLE:
      return "quadratic triangle";
    case VTK_QUAD:
      return "quad";
    case VTK_TETRA:
      return "tetrahedron";
    case VTK_QUADRATIC_TETRA:
      return "quadratic tetrahedron";
    case VTK_HEXAHEDRON:
      return "hexahedron";
    case VTK_WEDGE:
      return "wedge";
    case VTK_PYRAMID:
      return "pyramid";
    default:
      return "VTK cell type " + std::to_string(type);
  }
}

// An integer-valued cell array as ints; empty string or the reason it is unusable.
std::string readIntArray(vtkDataArray* array,
                         const char* name,
                         int components,
                         vtkIdType cells,
                         std::vector<int>& values)
{
  if (array->GetNumberOfComponents() != components)
  {
    return std::string("cell array ") + name + " has " +
           std::to_string(array->GetNumberOfComponents()) + " components, expected " +
           std::to_string(components);
  }
  if (array->GetNumberOfTuples() != cells)
  {
    return std::string("cell array ") + name + " has " +
           std::to_string(array->GetNumberOfTuples()) + " tuples for " + std::to_string(cells) +
           " cells";
  }
  values.resize(static_cast<size_t>(cells * components));
  for (vtkIdType i = 0; i < cells; ++i)
  {
    for (int c = 0; c < components; ++c)
    {
      const double v = array->GetComponent(i, c);
      if (!(v >= -2147483648.0 && v <= 2147483647.0) || v != std::floor(v))
      {
        return std::string("cell array ") + name + " holds " + formatDouble(v) + " at cell " +
               std::to_string(i) + ", not an integer";
      }
      values[static_cast<size_t>(i * components + c)] = static_cast<int>(v);
    }
  }
  return std::string();
}
}

std::string extractSolverMesh(vtkUnstructuredGrid* grid, SolverMesh& mesh)
{
  mesh = SolverMesh();
  if (!grid)
  {
    return "no input mesh (a vtkUnstructuredGrid of tetrahedra is needed)";
  }
  const vtkIdType cells = grid->GetNumberOfCells();
  if (cells == 0 || !grid->GetPoints())
  {
    return "the mesh is empty: no tetrahedra to write";
  }
  // Count what is there first, so the message says what is wrong with the mesh as a whole.
  std::map<int, vtkIdType> typeCounts;
  for (vtkIdType i = 0; i < cells; ++i)
  {
    ++typeCounts[grid->GetCellType(i)];
  }
  const vtkIdType triangles = typeCounts[VTK_TRIANGLE] + typeCounts[VTK_QUADRATIC_TRIANGLE];
  typeCounts.erase(VTK_TRIANGLE);
  typeCounts.erase(VTK_QUADRATIC_TRIANGLE);
  if (triangles > 0)
  {
    vtkDataArray* op = grid->GetCellData()->GetArray("Operator");
    const bool front = op && op->GetNumberOfComponents() == 1;
    vtkIdType unfinished = 0;
    for (vtkIdType i = 0; front && i < cells; ++i)
    {
      const int t = grid->GetCellType(i);
      unfinished += (t == VTK_TRIANGLE || t == VTK_QUADRATIC_TRIANGLE) && op->GetTuple1(i) == -1;
    }
    if (unfinished > 0)
    {
      return "the mesh is incomplete: it holds " + std::to_string(unfinished) +
             " triangles of an unfinished front (Operator -1), so a solid failed to mesh; a "
             "partial "
             "mesh is not written";
    }
    return "the mesh holds " + std::to_string(triangles) +
           " triangles; only 4-node or 10-node tetrahedra can be written";
  }
  for (const auto& tc : typeCounts)
  {
    if (tc.second > 0 && tc.first != VTK_TETRA && tc.first != VTK_QUADRATIC_TETRA)
    {
      return "the mesh holds " + std::to_string(tc.second) + " cells of type " +
             cellTypeName(tc.first) + "; only 4-node or 10-node tetrahedra can be written";
    }
  }
  if (typeCounts[VTK_TETRA] > 0 && typeCounts[VTK_QUADRATIC_TETRA] > 0)
  {
    return "the mesh mixes " + std::to_string(typeCounts[VTK_TETRA]) + " 4-node and " +
           std::to_string(typeCounts[VTK_QUADRATIC_TETRA]) +
           " 10-node tetrahedra; one order per file is written";
  }
  mesh.nodesPerTet = typeCounts[VTK_TETRA] > 0 ? 4 : 10;
  mesh.numberOfTets = cells;
  mesh.points = grid->GetPoints();
  const vtkIdType numberOfPoints = grid->GetNumberOfPoints();

  mesh.connectivity.reserve(static_cast<size_t>(cells * mesh.nodesPerTet));
  mesh.usedPoints.assign(static_cast<size_t>(numberOfPoints), 0);
  vtkNew<vtkIdList> ids;
  for (vtkIdType i = 0; i < cells; ++i)
  {
    grid->GetCellPoints(i, ids);
    if (ids->GetNumberOfIds() != mesh.nodesPerTet)
    {
      return "cell " + std::to_string(i) + " has " + std::to_string(ids->GetNumberOfIds()) +
             " points, expected " + std::to_string(mesh.nodesPerTet);
    }
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      const vtkIdType p = ids->GetId(k);
      if (p < 0 || p >= numberOfPoints)
      {
        return "cell " + std::to_string(i) + " refers to point " + std::to_string(p) +
               ", out of range";
      }
      mesh.connectivity.push_back(p);
      mesh.usedPoints[static_cast<size_t>(p)] = 1;
    }
  }
  for (vtkIdType p = 0; p < numberOfPoints; ++p)
  {
    if (mesh.usedPoints[static_cast<size_t>(p)])
    {
      double x[3];
      mesh.points->GetPoint(p, x);
      if (!std::isfinite(x[0]) || !std::isfinite(x[1]) || !std::isfinite(x[2]))
      {
        return "point " + std::to_string(p) + " has a non-finite coordinate";
      }
    }
  }

  if (vtkDataArray* solid = grid->GetCellData()->GetArray("SolidId"))
  {
    const std::string why = readIntArray(solid, "SolidId", 1, cells, mesh.solidIds);
    if (!why.empty())
    {
      return why;
    }
    for (vtkIdType i = 0; i < cells; ++i)
    {
      if (mesh.solidIds[static_cast<size_t>(i)] < 0)
      {
        return "cell array SolidId is negative (" +
               std::to_string(mesh.solidIds[static_cast<size_t>(i)]) + ") at cell " +
               std::to_string(i);
      }
    }
  }
  else
  {
    mesh.solidIds.assign(static_cast<size_t>(cells), 0);
  }
  const std::set<int> solids(mesh.solidIds.begin(), mesh.solidIds.end());
  mesh.solids.assign(solids.begin(), solids.end());

  if (vtkDataArray* boundary = grid->GetCellData()->GetArray("BoundaryFaceId"))
  {
    std::vector<int> faceIds;
    const std::string why = readIntArray(boundary, "BoundaryFaceId", 4, cells, faceIds);
    if (!why.empty())
    {
      return why;
    }
    for (vtkIdType i = 0; i < cells; ++i)
    {
      for (int f = 0; f < 4; ++f)
      {
        const int id = faceIds[static_cast<size_t>(4 * i + f)];
        if (id < -1)
        {
          return "cell array BoundaryFaceId holds " + std::to_string(id) + " at cell " +
                 std::to_string(i) + " (a B-Rep face id >= 0, or -1 inside the solid)";
        }
        if (id >= 0)
        {
          mesh.boundaryFaces.push_back({ i, f, id, mesh.solidIds[static_cast<size_t>(i)] });
        }
      }
    }
  }
  else
  {
    // Faces used by exactly one tet, by their sorted corners.
    mesh.boundaryComputed = true;
    std::map<std::array<vtkIdType, 3>, std::pair<int, SolverBoundaryFace>> uses;
    for (vtkIdType i = 0; i < cells; ++i)
    {
      const vtkIdType* tet = mesh.connectivity.data() + i * mesh.nodesPerTet;
      for (int f = 0; f < 4; ++f)
      {
        std::array<vtkIdType, 3> key = { tet[TetFaceCorners[f][0]],
                                         tet[TetFaceCorners[f][1]],
                                         tet[TetFaceCorners[f][2]] };
        std::sort(key.begin(), key.end());
        auto& use = uses[key];
        if (use.first++ == 0)
        {
          use.second = { i, f, 0, mesh.solidIds[static_cast<size_t>(i)] };
        }
      }
    }
    for (const auto& use : uses)
    {
      if (use.second.first == 1)
      {
        mesh.boundaryFaces.push_back(use.second.second);
      }
    }
  }
  std::sort(mesh.boundaryFaces.begin(),
            mesh.boundaryFaces.end(),
            [](const SolverBoundaryFace& a, const SolverBoundaryFace& b)
            {
              if (a.faceId != b.faceId)
              {
                return a.faceId < b.faceId;
              }
              if (a.solidId != b.solidId)
              {
                return a.solidId < b.solidId;
              }
              return a.tet != b.tet ? a.tet < b.tet : a.localFace < b.localFace;
            });
  for (const SolverBoundaryFace& face : mesh.boundaryFaces)
  {
    if (mesh.faces.empty() || mesh.faces.back() != face.faceId)
    {
      mesh.faces.push_back(face.faceId);
    }
  }
  return std::string();
}

std::string formatDouble(double value, int maxChars)
{
  char buffer[64];
  auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  if (result.ec == std::errc() && result.ptr - buffer <= maxChars)
  {
    return std::string(buffer, result.ptr);
  }
  for (int precision = 16; precision > 0; --precision)
  {
    result = std::to_chars(
      buffer, buffer + sizeof(buffer), value, std::chars_format::scientific, precision);
    if (result.ec == std::errc() && result.ptr - buffer <= maxChars)
    {
      break;
    }
  }
  return std::string(buffer, result.ptr);
}

bool writeFileAtomically(const std::string& fileName,
                         const std::function<bool(std::ostream&, std::string&)>& write,
                         std::string& error)
{
  const std::string partial = fileName + ".partial-" + std::to_string(::getpid());
  {
    std::vector<char> buffer(1 << 20);
    std::ofstream out;
    out.rdbuf()->pubsetbuf(buffer.data(), static_cast<std::streamsize>(buffer.size()));
    out.open(partial, std::ios::out | std::ios::trunc | std::ios::binary);
    if (!out)
    {
      error = "cannot open " + partial + " for writing: " + std::strerror(errno);
      return false;
    }
    bool ok = write(out, error);
    out.flush();
    if (ok && !out)
    {
      error = "writing " + partial + " failed: " + std::strerror(errno);
      ok = false;
    }
    out.close();
    if (ok && out.fail())
    {
      error = "closing " + partial + " failed: " + std::strerror(errno);
      ok = false;
    }
    if (!ok)
    {
      std::remove(partial.c_str());
      return false;
    }
  }
  if (std::rename(partial.c_str(), fileName.c_str()) != 0)
  {
    error = "cannot rename " + partial + " to " + fileName + ": " + std::strerror(errno);
    std::remove(partial.c_str());
    return false;
  }
  return true;
}
}
