#include "vtkGmshMeshWriter.h"

#include "SolverMesh.h"

#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <set>
#include <string>

vtkStandardNewMacro(vtkGmshMeshWriter);

namespace
{
// Gmsh's 10-node tet (MTetrahedron10) has mid-nodes on edges 01 12 20 30 32 31; VTK's are on
// 01 12 20 03 13 23: the last two swap.
constexpr int GmshFromVTKTet10[10] = { 0, 1, 2, 3, 4, 5, 6, 7, 9, 8 };

struct Box
{
  double lo[3] = { std::numeric_limits<double>::max(),
                   std::numeric_limits<double>::max(),
                   std::numeric_limits<double>::max() };
  double hi[3] = { std::numeric_limits<double>::lowest(),
                   std::numeric_limits<double>::lowest(),
                   std::numeric_limits<double>::lowest() };
  void add(const double x[3])
  {
    for (int i = 0; i < 3; ++i)
    {
      lo[i] = std::min(lo[i], x[i]);
      hi[i] = std::max(hi[i], x[i]);
    }
  }
};

std::ostream& operator<<(std::ostream& out, const Box& box)
{
  for (double v : box.lo)
  {
    out << afm::formatDouble(v) << " ";
  }
  for (double v : box.hi)
  {
    out << afm::formatDouble(v) << " ";
  }
  return out;
}

struct Triangle
{
  std::vector<vtkIdType> nodes;
  int solidId; // the solid it faces out of
};

bool writeMsh(std::ostream& out, const afm::SolverMesh& mesh)
{
  const bool quadratic = mesh.nodesPerTet == 10;
  // The triangles of each face, once each (a face between two solids is seen from both).
  std::map<int, std::vector<Triangle>> faceTriangles;
  {
    std::set<std::pair<int, std::array<vtkIdType, 3>>> seen;
    for (const afm::SolverBoundaryFace& face : mesh.boundaryFaces)
    {
      std::vector<vtkIdType> nodes = mesh.faceNodes(face);
      std::array<vtkIdType, 3> key = { nodes[0], nodes[1], nodes[2] };
      std::sort(key.begin(), key.end());
      if (seen.insert({ face.faceId, key }).second)
      {
        faceTriangles[face.faceId].push_back({ std::move(nodes), face.solidId });
      }
    }
  }
  // Node classification: the lowest face holding the node, else the lowest solid using it.
  const size_t numberOfPoints = mesh.usedPoints.size();
  std::vector<int> nodeFace(numberOfPoints, -1);
  std::vector<int> nodeSolid(numberOfPoints, -1);
  std::map<int, Box> faceBoxes, solidBoxes;
  std::map<int, std::map<int, int>> solidFaces; // solid -> face -> orientation sign
  for (const auto& ft : faceTriangles)
  {
    Box& box = faceBoxes[ft.first];
    for (const Triangle& t : ft.second)
    {
      for (vtkIdType p : t.nodes)
      {
        if (nodeFace[static_cast<size_t>(p)] < 0)
        {
          nodeFace[static_cast<size_t>(p)] = ft.first;
        }
        double x[3];
        mesh.points->GetPoint(p, x);
        box.add(x);
      }
    }
  }
  for (const afm::SolverBoundaryFace& face : mesh.boundaryFaces)
  {
    // The surface bounds the solid; positive when its triangles face out of this solid.
    const int sign = faceTriangles[face.faceId].front().solidId == face.solidId ? 1 : -1;
    solidFaces[face.solidId].emplace(face.faceId, sign);
  }
  for (vtkIdType e = 0; e < mesh.numberOfTets; ++e)
  {
    const int solid = mesh.solidIds[static_cast<size_t>(e)];
    Box& box = solidBoxes[solid];
    for (int k = 0; k < mesh.nodesPerTet; ++k)
    {
      const vtkIdType p = mesh.connectivity[static_cast<size_t>(e * mesh.nodesPerTet + k)];
      int& s = nodeSolid[static_cast<size_t>(p)];
      s = s < 0 ? solid : std::min(s, solid);
      double x[3];
      mesh.points->GetPoint(p, x);
      box.add(x);
    }
  }

  out << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  out << "$PhysicalNames\n" << mesh.solids.size() + faceTriangles.size() << "\n";
  for (int solid : mesh.solids)
  {
    out << "3 " << solid + 1 << " \"SOLID_" << solid << "\"\n";
  }
  for (const auto& ft : faceTriangles)
  {
    out << "2 " << ft.first + 1 << " \"FACE_" << ft.first << "\"\n";
  }
  out << "$EndPhysicalNames\n";

  out << "$Entities\n0 0 " << faceTriangles.size() << " " << mesh.solids.size() << "\n";
  for (const auto& ft : faceTriangles)
  {
    out << ft.first + 1 << " " << faceBoxes[ft.first] << "1 " << ft.first + 1 << " 0\n";
  }
  for (int solid : mesh.solids)
  {
    const std::map<int, int>& bounding = solidFaces[solid];
    out << solid + 1 << " " << solidBoxes[solid] << "1 " << solid + 1 << " " << bounding.size();
    for (const auto& fs : bounding)
    {
      out << " " << fs.second * (fs.first + 1);
    }
    out << "\n";
  }
  out << "$EndEntities\n";

  // Nodes: surface blocks, then volume blocks.
  std::map<std::pair<int, int>, std::vector<vtkIdType>> blocks; // (dim, tag) -> point ids
  vtkIdType numberOfNodes = 0, minTag = 0, maxTag = 0;
  for (size_t p = 0; p < numberOfPoints; ++p)
  {
    if (!mesh.usedPoints[p])
    {
      continue;
    }
    const vtkIdType tag = static_cast<vtkIdType>(p) + 1;
    minTag = numberOfNodes == 0 ? tag : minTag;
    maxTag = tag;
    ++numberOfNodes;
    if (nodeFace[p] >= 0)
    {
      blocks[{ 2, nodeFace[p] + 1 }].push_back(static_cast<vtkIdType>(p));
    }
    else
    {
      blocks[{ 3, nodeSolid[p] + 1 }].push_back(static_cast<vtkIdType>(p));
    }
  }
  out << "$Nodes\n"
      << blocks.size() << " " << numberOfNodes << " " << minTag << " " << maxTag << "\n";
  for (const auto& block : blocks)
  {
    out << block.first.first << " " << block.first.second << " 0 " << block.second.size() << "\n";
    for (vtkIdType p : block.second)
    {
      out << p + 1 << "\n";
    }
    for (vtkIdType p : block.second)
    {
      double x[3];
      mesh.points->GetPoint(p, x);
      out << afm::formatDouble(x[0]) << " " << afm::formatDouble(x[1]) << " "
          << afm::formatDouble(x[2]) << "\n";
    }
  }
  out << "$EndNodes\n";

  // Elements: tets keep their VTK cell id + 1; triangles are numbered after them.
  vtkIdType numberOfTriangles = 0;
  for (const auto& ft : faceTriangles)
  {
    numberOfTriangles += static_cast<vtkIdType>(ft.second.size());
  }
  const vtkIdType numberOfElements = mesh.numberOfTets + numberOfTriangles;
  out << "$Elements\n"
      << mesh.solids.size() + faceTriangles.size() << " " << numberOfElements << " 1 "
      << numberOfElements << "\n";
  for (int solid : mesh.solids)
  {
    vtkIdType count = 0;
    for (vtkIdType e = 0; e < mesh.numberOfTets; ++e)
    {
      count += mesh.solidIds[static_cast<size_t>(e)] == solid;
    }
    out << "3 " << solid + 1 << " " << (quadratic ? 11 : 4) << " " << count << "\n";
    for (vtkIdType e = 0; e < mesh.numberOfTets; ++e)
    {
      if (mesh.solidIds[static_cast<size_t>(e)] != solid)
      {
        continue;
      }
      out << e + 1;
      const vtkIdType* tet = mesh.connectivity.data() + e * mesh.nodesPerTet;
      for (int k = 0; k < mesh.nodesPerTet; ++k)
      {
        out << " " << tet[quadratic ? GmshFromVTKTet10[k] : k] + 1;
      }
      out << "\n";
    }
  }
  vtkIdType tag = mesh.numberOfTets;
  for (const auto& ft : faceTriangles)
  {
    out << "2 " << ft.first + 1 << " " << (quadratic ? 9 : 2) << " " << ft.second.size() << "\n";
    for (const Triangle& t : ft.second)
    {
      out << ++tag;
      for (vtkIdType p : t.nodes)
      {
        out << " " << p + 1;
      }
      out << "\n";
    }
  }
  out << "$EndElements\n";
  return true;
}
}

bool vtkGmshMeshWriter::WriteMesh(std::ostream& out, const afm::SolverMesh& mesh)
{
  return writeMsh(out, mesh);
}

void vtkGmshMeshWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
