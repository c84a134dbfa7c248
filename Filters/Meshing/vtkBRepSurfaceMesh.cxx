#include "vtkBRepSurfaceMesh.h"

#include "BRepSurfaceMesher.h"
#include "DataSetSizeField.h"
#include "OCCT/BRepModel.h"
#include "SizeFunction.h"
#include "TriangleQuality.h"

#include "vtkCellData.h"
#include "vtkCellType.h"
#include "vtkDataObject.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <new>

vtkStandardNewMacro(vtkBRepSurfaceMesh);

vtkBRepSurfaceMesh::vtkBRepSurfaceMesh()
  : GrowthRate(afm::defaultSurfaceGrowthRate)
{
  this->SetNumberOfInputPorts(2);
  this->SetSizeArray("Size");
}

vtkBRepSurfaceMesh::~vtkBRepSurfaceMesh()
{
  this->SetSizeArray(nullptr);
}

int vtkBRepSurfaceMesh::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    return afm::fillSizeFieldPortInformation(info);
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  return 1;
}

int vtkBRepSurfaceMesh::RequestData(vtkInformation*,
                                    vtkInformationVector** inputVector,
                                    vtkInformationVector* outputVector)
{
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int piece = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
  vtkStringArray* brep =
    input ? vtkStringArray::SafeDownCast(input->GetFieldData()->GetAbstractArray("BRep")) : nullptr;
  if (!brep || brep->GetNumberOfValues() != 1)
  {
    vtkErrorMacro(<< "The input carries no exact B-Rep (field-data string array 'BRep'); "
                     "connect the output of the IGES B-Rep Reader.");
    return 0;
  }
  output->GetFieldData()->ShallowCopy(input->GetFieldData());
  // Collective (every rank, before piece 0 alone goes on): the size field's pieces joined.
  const vtkSmartPointer<vtkDataSet> sizeData = afm::gatherSizeField(
    vtkMultiProcessController::GetGlobalController(), vtkDataSet::GetData(inputVector[1], 0));
  if (piece > 0)
  {
    return 1; // the surface is meshed once, on piece 0
  }

  TopoDS_Shape shape;
  std::string error;
  if (!afm::shapeFromText(brep->GetValue(0), shape, error))
  {
    vtkErrorMacro(<< "Invalid 'BRep' field data: " << error);
    return 0;
  }

  afm::BRepSurfaceMeshOptions options;
  options.order = this->Order;
  options.elementSize = this->ElementSize;
  options.minElementSize = this->MinElementSize;
  options.curvatureElements = this->CurvatureElements;
  options.growthRate = this->GrowthRate;
  options.elementsAcrossThickness = this->ElementsAcrossThickness;
  options.threads = this->NumberOfThreads;
  for (const auto& [faceId, size] : this->FaceSizes)
  {
    // The smallest where a face is listed twice.
    auto it = options.faceSizes.emplace(faceId, size).first;
    it->second = std::min(it->second, size);
  }
  options.progress = [this](double f) { this->UpdateProgress(f); };
  options.abortRequested = [this]() { return this->CheckAbort(); };
  std::unique_ptr<afm::DataSetSizeField> sizeField;
  if (sizeData)
  {
    sizeField =
      std::make_unique<afm::DataSetSizeField>(sizeData, this->SizeArray ? this->SizeArray : "");
    if (!sizeField->error().empty())
    {
      vtkErrorMacro(<< "SizeField input: " << sizeField->error());
      return 0;
    }
    options.sizeField = sizeField.get();
    options.sizeFieldSamples = sizeField->samples().get();
  }
  afm::BRepSurfaceMeshResult mesh;
  try
  {
    mesh = afm::meshBRepSurface(shape, options);
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro(<< "Surface meshing ran out of memory (an allocation failed); use a larger "
                     "ElementSize or a machine with more memory");
    return 0;
  }
  if (mesh.aborted)
  {
    return 1;
  }

  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(mesh.points.size()));
  for (size_t i = 0; i < mesh.points.size(); ++i)
  {
    points->SetPoint(static_cast<vtkIdType>(i), mesh.points[i].data());
  }
  output->SetPoints(points);
  const vtkIdType n = static_cast<vtkIdType>(mesh.triangles.size());
  output->Allocate(n);
  vtkNew<vtkIntArray> faceIds, solidIds;
  faceIds->SetName("FaceId");
  solidIds->SetName("SolidId");
  vtkNew<vtkDoubleArray> radiusRatio, minAngle;
  radiusRatio->SetName("NormalizedRadiusRatio");
  minAngle->SetName("MinAngle");
  for (const afm::SurfaceMeshTriangle& t : mesh.triangles)
  {
    vtkIdType ids[6];
    for (int k = 0; k < 6; ++k)
    {
      ids[k] = t.nodes[k];
    }
    output->InsertNextCell(
      this->Order == 2 ? VTK_QUADRATIC_TRIANGLE : VTK_TRIANGLE, this->Order == 2 ? 6 : 3, ids);
    faceIds->InsertNextValue(t.faceId);
    solidIds->InsertNextValue(t.solidId);
    const Eigen::Vector3d &a = mesh.points[t.nodes[0]], &b = mesh.points[t.nodes[1]],
                          &c = mesh.points[t.nodes[2]];
    radiusRatio->InsertNextValue(afm::triangleRadiusRatio(a, b, c));
    minAngle->InsertNextValue(afm::minimumAngleDegrees(a, b, c));
  }
  output->GetCellData()->AddArray(faceIds);
  output->GetCellData()->AddArray(solidIds);
  output->GetCellData()->AddArray(radiusRatio);
  output->GetCellData()->AddArray(minAngle);

  vtkNew<vtkIntArray> failed;
  failed->SetName("FailedFaces");
  for (int f : mesh.failedFaces)
  {
    failed->InsertNextValue(f);
  }
  output->GetFieldData()->AddArray(failed);
  vtkNew<vtkDoubleArray> size;
  size->SetName("ElementSizeUsed");
  size->InsertNextValue(mesh.elementSize);
  output->GetFieldData()->AddArray(size);

  for (const std::string& warning : mesh.warnings)
  {
    vtkWarningMacro(<< warning);
  }
  if (!mesh.errors.empty())
  {
    std::string all;
    for (const std::string& e : mesh.errors)
    {
      all += "\n" + e;
    }
    vtkErrorMacro(
      << "Surface meshing of '"
      << (input->GetFieldData()->GetAbstractArray("FileName")
            ? input->GetFieldData()->GetAbstractArray("FileName")->GetVariantValue(0).ToString()
            : std::string("(unnamed model)"))
      << "' is incomplete:" << all);
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkBRepSurfaceMesh::AddFaceSize(double faceId, double size)
{
  this->FaceSizes.emplace_back(static_cast<int>(std::lround(faceId)), size);
  this->Modified();
}

void vtkBRepSurfaceMesh::RemoveAllFaceSizes()
{
  if (!this->FaceSizes.empty())
  {
    this->FaceSizes.clear();
    this->Modified();
  }
}

void vtkBRepSurfaceMesh::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Order: " << this->Order << "\n";
  os << indent << "ElementSize: " << this->ElementSize << "\n";
  os << indent << "MinElementSize: " << this->MinElementSize << "\n";
  os << indent << "CurvatureElements: " << this->CurvatureElements << "\n";
  os << indent << "GrowthRate: " << this->GrowthRate << "\n";
  os << indent << "ElementsAcrossThickness: " << this->ElementsAcrossThickness << "\n";
  os << indent << "FaceSizes:";
  for (const auto& [faceId, size] : this->FaceSizes)
  {
    os << " (" << faceId << ", " << size << ")";
  }
  os << "\n";
  os << indent << "SizeArray: " << (this->SizeArray ? this->SizeArray : "(none)") << "\n";
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
}
