#include "BRepToPolyData.h"

#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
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

// The face's display triangles, oriented by the face's orientation in its shell.
vtkSmartPointer<vtkPolyData> facePolyData(const TopoDS_Face& face,
                                          const DisplayFaceMesh* mesh,
                                          int faceId,
                                          int solidId)
{
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> triangles;
  if (mesh)
  {
    for (size_t i = 0; i + 2 < mesh->points.size(); i += 3)
    {
      points->InsertNextPoint(mesh->points.data() + i);
    }
    const bool reversed = face.Orientation() == TopAbs_REVERSED;
    for (size_t i = 0; i + 2 < mesh->triangles.size(); i += 3)
    {
      const int* t = mesh->triangles.data() + i;
      const vtkIdType ids[3] = { t[0], reversed ? t[2] : t[1], reversed ? t[1] : t[2] };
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

vtkSmartPointer<vtkPolyData> edgesPolyData(const std::vector<DisplayEdgeLine>& edges)
{
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> edgeIds;
  edgeIds->SetName("EdgeId");
  for (size_t i = 0; i < edges.size(); ++i)
  {
    const std::vector<double>& p = edges[i].points;
    if (p.size() < 6)
    {
      continue;
    }
    lines->InsertNextCell(static_cast<vtkIdType>(p.size() / 3));
    for (size_t k = 0; k + 2 < p.size(); k += 3)
    {
      lines->InsertCellPoint(points->InsertNextPoint(p.data() + k));
    }
    edgeIds->InsertNextValue(static_cast<int>(i));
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

DisplayBlocksResult buildDisplayBlocks(const TopoDS_Shape& shape,
                                       const DisplayBlocksOptions& options,
                                       vtkMultiBlockDataSet* output)
{
  DisplayBlocksResult result;
  DisplayTessellation display;
  if (options.tessellate)
  {
    DisplayTessellationOptions tessellation;
    tessellation.deflection = options.deflection;
    tessellation.isolate = options.isolate;
    tessellation.progress = [&](double f)
    {
      if (options.progress)
        options.progress(0.9 * f);
    };
    tessellation.abortRequested = options.abortRequested;
    display = tessellateForDisplay(shape, tessellation);
    result.aborted = display.aborted;
    result.warnings.insert(result.warnings.end(), display.warnings.begin(), display.warnings.end());
  }
  auto faceMesh = [&](int faceId) -> const DisplayFaceMesh*
  {
    return faceId >= 0 && faceId < static_cast<int>(display.faces.size()) ? &display.faces[faceId]
                                                                          : nullptr;
  };

  TopTools_IndexedMapOfShape faces, solids;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  TopExp::MapShapes(shape, TopAbs_SOLID, solids);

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
      solidBlock->SetBlock(f - 1, facePolyData(face, faceMesh(faceId), faceId, s - 1));
      solidBlock->GetMetaData(f - 1)->Set(vtkCompositeDataSet::NAME(),
                                          ("Face " + std::to_string(faceId)).c_str());
    }
    solidsBlock->SetBlock(s - 1, solidBlock);
    solidsBlock->GetMetaData(s - 1)->Set(vtkCompositeDataSet::NAME(),
                                         ("Solid " + std::to_string(s - 1)).c_str());
    if (options.progress)
    {
      options.progress(0.9 + 0.1 * s / solids.Extent());
    }
  }

  vtkNew<vtkMultiBlockDataSet> openBlock;
  unsigned int openCount = 0;
  for (TopExp_Explorer ex(shape, TopAbs_FACE, TopAbs_SOLID); ex.More(); ex.Next())
  {
    const TopoDS_Face& face = TopoDS::Face(ex.Current());
    const int faceId = faces.FindIndex(face) - 1;
    openBlock->SetBlock(openCount, facePolyData(face, faceMesh(faceId), faceId, -1));
    openBlock->GetMetaData(openCount)->Set(vtkCompositeDataSet::NAME(),
                                           ("Face " + std::to_string(faceId)).c_str());
    ++openCount;
  }

  output->SetNumberOfBlocks(3);
  output->SetBlock(0, solidsBlock);
  output->GetMetaData(0u)->Set(vtkCompositeDataSet::NAME(), "Solids");
  output->SetBlock(1, openBlock);
  output->GetMetaData(1u)->Set(vtkCompositeDataSet::NAME(), "Open Faces");
  output->SetBlock(2, edgesPolyData(display.edges));
  output->GetMetaData(2u)->Set(vtkCompositeDataSet::NAME(), "Edges");
  return result;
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
