#include "vtkCalculiXInpWriter.h"

#include "SolverMesh.h"

#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkUnstructuredGrid.h"

#include <set>
#include <string>

vtkStandardNewMacro(vtkCalculiXInpWriter);

namespace
{
// CalculiX reads a field of at most 20 characters; 17 significant digits in E notation do not fit.
constexpr int CalculiXFieldWidth = 20;
// Lines of at most 132 characters: 8 ids of up to 10 digits per set line.
constexpr int IdsPerLine = 8;

// VTK's local face f (vtkTetra's order) as CalculiX's face S<n> (ccx's ifacet table:
// 1 = {1,2,3}, 2 = {1,2,4}, 3 = {2,3,4}, 4 = {1,3,4}, 1-based corners).
constexpr int CalculiXFace[4] = { 2, 3, 4, 1 };

void writeIdLines(std::ostream& out, const std::set<vtkIdType>& ids)
{
  int onLine = 0;
  for (vtkIdType id : ids)
  {
    out << id;
    if (++onLine == IdsPerLine)
    {
      out << ",\n";
      onLine = 0;
    }
    else
    {
      out << ", ";
    }
  }
  if (onLine != 0)
  {
    out << "\n";
  }
}

bool writeInp(std::ostream& out, const afm::SolverMesh& mesh)
{
  const bool quadratic = mesh.nodesPerTet == 10;
  out << "** CalculiX/Abaqus mesh of " << mesh.numberOfTets << " " << (quadratic ? "C3D10" : "C3D4")
      << " elements written by AdvancingFrontMesher (vtkCalculiXInpWriter).\n"
      << "** Model data only (no *STEP): *INCLUDE it from a deck. Node n is VTK point n-1,\n"
      << "** element e is VTK cell e-1. Sets: NALL, EALL, SOLID_<k> (SolidId k),\n"
      << "** FACE_<k> (nodes on B-Rep face k), surface S_FACE_<k> (element faces on face k).\n";
  if (mesh.boundaryComputed)
  {
    out << "** The mesh had no BoundaryFaceId: its whole boundary is face 0.\n";
  }
  out << "*NODE, NSET=NALL\n";
  for (vtkIdType p = 0; p < static_cast<vtkIdType>(mesh.usedPoints.size()); ++p)
  {
    if (mesh.usedPoints[static_cast<size_t>(p)])
    {
      double x[3];
      mesh.points->GetPoint(p, x);
      out << p + 1 << ", " << afm::formatDouble(x[0], CalculiXFieldWidth) << ", "
          << afm::formatDouble(x[1], CalculiXFieldWidth) << ", "
          << afm::formatDouble(x[2], CalculiXFieldWidth) << "\n";
    }
  }
  for (int solid : mesh.solids)
  {
    out << "*ELEMENT, TYPE=" << (quadratic ? "C3D10" : "C3D4") << ", ELSET=SOLID_" << solid << "\n";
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
        out << ", " << tet[k] + 1;
      }
      out << "\n";
    }
  }
  // Element ids are 1..number of tets: EALL as a range (set names in *ELSET data lines are
  // valid CalculiX, but simple deck parsers expect numbers there).
  out << "*ELSET, ELSET=EALL, GENERATE\n1, " << mesh.numberOfTets << ", 1\n";
  size_t begin = 0;
  while (begin < mesh.boundaryFaces.size())
  {
    const int faceId = mesh.boundaryFaces[begin].faceId;
    size_t end = begin;
    std::set<vtkIdType> nodes;
    while (end < mesh.boundaryFaces.size() && mesh.boundaryFaces[end].faceId == faceId)
    {
      for (vtkIdType p : mesh.faceNodes(mesh.boundaryFaces[end]))
      {
        nodes.insert(p + 1);
      }
      ++end;
    }
    out << "*NSET, NSET=FACE_" << faceId << "\n";
    writeIdLines(out, nodes);
    out << "*SURFACE, NAME=S_FACE_" << faceId << ", TYPE=ELEMENT\n";
    for (size_t i = begin; i < end; ++i)
    {
      out << mesh.boundaryFaces[i].tet + 1 << ", S" << CalculiXFace[mesh.boundaryFaces[i].localFace]
          << "\n";
    }
    begin = end;
  }
  return true;
}
}

bool vtkCalculiXInpWriter::WriteMesh(std::ostream& out, const afm::SolverMesh& mesh)
{
  return writeInp(out, mesh);
}

void vtkCalculiXInpWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
