#include "vtkAdvancingFrontTetrahedralize.h"

#include "TetMeshOptimizer.h"
#include "TetMeshOutput.h"
#include "TriangleSurfaceInput.h"

#include "vtkDataSet.h"
#include "vtkDemandDrivenPipeline.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <chrono>
#include <numeric>

vtkStandardNewMacro(vtkAdvancingFrontTetrahedralize);

vtkAdvancingFrontTetrahedralize::vtkAdvancingFrontTetrahedralize()
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(2);
}

int vtkAdvancingFrontTetrahedralize::FillInputPortInformation(int, vtkInformation* info)
{
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

int vtkAdvancingFrontTetrahedralize::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkUnstructuredGrid" : "vtkTable");
  return 1;
}

int vtkAdvancingFrontTetrahedralize::ProcessRequest(vtkInformation* request,
                                                    vtkInformationVector** inputVector,
                                                    vtkInformationVector* outputVector)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    return this->RequestData(request, inputVector, outputVector);
  }
  return this->Superclass::ProcessRequest(request, inputVector, outputVector);
}

int vtkAdvancingFrontTetrahedralize::RequestData(vtkInformation*,
                                                 vtkInformationVector** inputVector,
                                                 vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkTable* histogram = vtkTable::GetData(outputVector, 1);
  if (!input || !output || !histogram)
  {
    vtkErrorMacro(<< "missing input or output");
    return 0;
  }

  const afm::TriangleSurfaceInput surface = afm::extractTriangleSurface(input);
  if (!surface.ok)
  {
    vtkErrorMacro(<< "Invalid input surface: " << surface.error);
    return 0;
  }
  if (surface.skippedOpenTriangles > 0)
  {
    vtkWarningMacro(
      << surface.skippedOpenTriangles
      << " triangles with a negative SolidId (faces that bound no solid) are ignored");
  }
  const bool quadratic =
    this->Order == ORDER_QUADRATIC || (this->Order == ORDER_FROM_INPUT && surface.quadratic);

  const auto start = std::chrono::steady_clock::now();
  afm::TetMeshOutput mesh(input, surface, quadratic);
  std::string failures;
  const double solidCount = static_cast<double>(std::max<size_t>(1, surface.solids.size()));
  for (size_t i = 0; i < surface.solids.size(); ++i)
  {
    const afm::SolidSurface& solid = surface.solids[i];
    afm::TetrahedralizeOptions options;
    options.elementSize = this->ElementSize;
    options.growthRate = this->GrowthRate;
    options.progress = [this, i, solidCount](double f)
    { this->UpdateProgress((static_cast<double>(i) + f) / solidCount); };
    options.abortRequested = [this]() { return this->CheckAbort(); };
    afm::TetrahedralizeResult result = afm::tetrahedralize(solid.surface, options);
    using Status = afm::TetrahedralizeResult::Status;
    if (result.status == Status::Aborted)
    {
      output->Initialize();
      return 1;
    }
    if (result.status != Status::Success)
    {
      failures += "solid " + std::to_string(solid.solidId) + ": " + result.message + "\n";
    }
    if (this->Optimize && result.status == Status::Success)
    {
      // Surface nodes stay where they are: the mesh keeps conforming to the input surface.
      const std::vector<Eigen::Vector3d> before = result.points;
      std::vector<bool> fixed(result.points.size(), false);
      std::fill(fixed.begin(), fixed.begin() + solid.surface.points.size(), true);
      std::vector<int> origin(result.tets.size());
      std::iota(origin.begin(), origin.end(), 0);
      afm::TetOptimizationOptions optimization;
      optimization.passes = this->OptimizationPasses;
      afm::optimizeTetMesh(result.points, result.tets, origin, fixed, optimization);
      mesh.addSolid(solid, result, origin, before);
    }
    else
    {
      mesh.addSolid(solid, result);
    }
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  mesh.finish(output, histogram, seconds);
  this->UpdateProgress(1.0);
  if (mesh.StraightenedEdges > 0)
  {
    vtkWarningMacro(
      << mesh.StraightenedEdges
      << " curved boundary edge(s) had to be straightened to keep 10-node elements valid");
  }
  if (mesh.InvalidCurvedAfter > 0)
  {
    vtkErrorMacro(<< mesh.InvalidCurvedAfter
                  << " 10-node element(s) remain inverted after the curved-element repair "
                     "(cell array ScaledJacobian <= 0)");
    return 0;
  }
  if (!failures.empty())
  {
    vtkErrorMacro(<< "Advancing front could not mesh every solid (the remaining front is in the "
                     "output as triangles with Operator -1):\n"
                  << failures);
    return 0;
  }
  return 1;
}

void vtkAdvancingFrontTetrahedralize::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Order: " << this->Order << "\n";
  os << indent << "ElementSize: " << this->ElementSize << "\n";
  os << indent << "GrowthRate: " << this->GrowthRate << "\n";
  os << indent << "Optimize: " << this->Optimize << "\n";
  os << indent << "OptimizationPasses: " << this->OptimizationPasses << "\n";
}
