#include "BRepToPolyData.h"

#include <BRepAdaptor_Curve.hxx>
#include <BRepBndLib.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GCPnts_TangentialDeflection.hxx>
#include <Poly_Triangulation.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkIntArray.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <cmath>
#include <string>

namespace afm
{
namespace
{
vtkSmartPointer<vtkIntArray> constantIntArray(const char* name, vtkIdType n, int value)
{
  auto array = vtkSmartPointer<vtkIntArray>::New();
  array->SetName(name);
  array->SetNumberOfTuples(n);
  array->FillValue(value);
  return array;
}

// The face's display triangulation, oriented by the face's orientation in the shell.
vtkSmartPointer<vtkPolyData> facePolyData(const TopoDS_Face& face, int faceId, int solidId)
{
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> triangles;
  TopLoc_Location location;
  const Handle(Poly_Triangulation) triangulation = BRep_Tool::Triangulation(face, location);
  if (!triangulation.IsNull())
  {
    const gp_Trsf trsf = location.Transformation();
    for (int i = 1; i <= triangulation->NbNodes(); ++i)
    {
      const gp_Pnt p = triangulation->Node(i).Transformed(trsf);
      points->InsertNextPoint(p.X(), p.Y(), p.Z());
    }
    const bool reversed = face.Orientation() == TopAbs_REVERSED;
    for (int i = 1; i <= triangulation->NbTriangles(); ++i)
    {
      int n1, n2, n3;
      triangulation->Triangle(i).Get(n1, n2, n3);
      if (reversed)
      {
        std::swap(n2, n3);
      }
      const vtkIdType ids[3] = { n1 - 1, n2 - 1, n3 - 1 };
      triangles->InsertNextCell(3, ids);
    }
  }
  poly->SetPoints(points);
  poly->SetPolys(triangles);
  const vtkIdType n = triangles->GetNumberOfCells();
  poly->GetCellData()->AddArray(constantIntArray("FaceId", n, faceId));
  poly->GetCellData()->AddArray(constantIntArray("SolidId", n, solidId));
  return poly;
}

vtkSmartPointer<vtkPolyData> edgesPolyData(const TopTools_IndexedMapOfShape& edges,
                                           double deflection)
{
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> edgeIds;
  edgeIds->SetName("EdgeId");
  for (int i = 1; i <= edges.Extent(); ++i)
  {
    const TopoDS_Edge& edge = TopoDS::Edge(edges(i));
    if (BRep_Tool::Degenerated(edge) || !BRep_Tool::IsGeometric(edge))
    {
      continue;
    }
    BRepAdaptor_Curve curve(edge);
    GCPnts_TangentialDeflection sampler(curve, 0.3, deflection, 2);
    if (sampler.NbPoints() < 2)
    {
      continue;
    }
    lines->InsertNextCell(sampler.NbPoints());
    for (int k = 1; k <= sampler.NbPoints(); ++k)
    {
      const gp_Pnt p = sampler.Value(k);
      lines->InsertCellPoint(points->InsertNextPoint(p.X(), p.Y(), p.Z()));
    }
    edgeIds->InsertNextValue(i - 1);
  }
  poly->SetPoints(points);
  poly->SetLines(lines);
  poly->GetCellData()->AddArray(edgeIds);
  return poly;
}

void addInt(vtkFieldData* fd, const char* name, int value)
{
  vtkNew<vtkIntArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

void addString(vtkFieldData* fd, const char* name, const std::string& value)
{
  vtkNew<vtkStringArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

void addDoubles(vtkFieldData* fd, const char* name, const double* values, int n)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->SetNumberOfComponents(n);
  a->InsertNextTuple(values);
  fd->AddArray(a);
}
}

void buildDisplayBlocks(const TopoDS_Shape& shape,
                        double relativeDeflection,
                        vtkMultiBlockDataSet* output,
                        const std::function<void(double)>& progress)
{
  Bnd_Box box;
  BRepBndLib::Add(shape, box, Standard_False);
  const double diagonal = box.IsVoid() ? 1.0 : std::sqrt(box.SquareExtent());
  const double deflection = relativeDeflection * diagonal;
  BRepMesh_IncrementalMesh(shape, deflection, Standard_False, 0.35, Standard_False);

  TopTools_IndexedMapOfShape faces, solids, edges;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  TopExp::MapShapes(shape, TopAbs_SOLID, solids);
  TopExp::MapShapes(shape, TopAbs_EDGE, edges);

  vtkNew<vtkMultiBlockDataSet> solidsBlock;
  solidsBlock->SetNumberOfBlocks(solids.Extent());
  for (int s = 1; s <= solids.Extent(); ++s)
  {
    vtkNew<vtkMultiBlockDataSet> solidBlock;
    TopTools_IndexedMapOfShape solidFaces;
    TopExp::MapShapes(solids(s), TopAbs_FACE, solidFaces);
    solidBlock->SetNumberOfBlocks(solidFaces.Extent());
    for (int f = 1; f <= solidFaces.Extent(); ++f)
    {
      const TopoDS_Face& face = TopoDS::Face(solidFaces(f));
      const int faceId = faces.FindIndex(face) - 1;
      solidBlock->SetBlock(f - 1, facePolyData(face, faceId, s - 1));
      solidBlock->GetMetaData(f - 1)->Set(vtkCompositeDataSet::NAME(),
                                          ("Face " + std::to_string(faceId)).c_str());
    }
    solidsBlock->SetBlock(s - 1, solidBlock);
    solidsBlock->GetMetaData(s - 1)->Set(vtkCompositeDataSet::NAME(),
                                         ("Solid " + std::to_string(s - 1)).c_str());
    if (progress)
    {
      progress(0.8 * s / solids.Extent());
    }
  }

  vtkNew<vtkMultiBlockDataSet> openBlock;
  unsigned int openCount = 0;
  for (TopExp_Explorer ex(shape, TopAbs_FACE, TopAbs_SOLID); ex.More(); ex.Next())
  {
    const TopoDS_Face& face = TopoDS::Face(ex.Current());
    const int faceId = faces.FindIndex(face) - 1;
    openBlock->SetBlock(openCount, facePolyData(face, faceId, -1));
    openBlock->GetMetaData(openCount)->Set(vtkCompositeDataSet::NAME(),
                                           ("Face " + std::to_string(faceId)).c_str());
    ++openCount;
  }

  output->SetNumberOfBlocks(3);
  output->SetBlock(0, solidsBlock);
  output->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), "Solids");
  output->SetBlock(1, openBlock);
  output->GetMetaData(1u)->Set(vtkCompositeDataSet::NAME(), "Open Faces");
  output->SetBlock(2, edgesPolyData(edges, deflection));
  output->GetMetaData(2u)->Set(vtkCompositeDataSet::NAME(), "Edges");
}

void addShapeFieldData(const std::string& shapeText,
                       const BRepSummary& summary,
                       const std::string& fileName,
                       vtkFieldData* fd)
{
  addString(fd, "BRep", shapeText);
  addString(fd, "FileName", fileName);
  addInt(fd, "NumberOfSolids", summary.solids);
  addInt(fd, "NumberOfShells", summary.shells);
  addInt(fd, "NumberOfClosedShells", summary.closedShells);
  addInt(fd, "NumberOfFaces", summary.faces);
  addInt(fd, "NumberOfEdges", summary.edges);
  addInt(fd, "NumberOfFreeEdges", summary.freeEdges);
  addDoubles(fd, "Volume", &summary.volume, 1);
  addDoubles(fd, "Bounds", summary.bounds.data(), 6);
  addDoubles(fd, "SewingToleranceUsed", &summary.sewingToleranceUsed, 1);
  addString(fd, "LengthUnit", summary.unit);
  addString(fd, "FileLengthUnit", summary.fileUnit);
}
}
