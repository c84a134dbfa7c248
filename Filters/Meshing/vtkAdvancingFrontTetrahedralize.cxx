#include "vtkAdvancingFrontTetrahedralize.h"

#include "DataSetSizeField.h"
#include "ParallelFor.h"
#include "SolidDistribution.h"
#include "SystemMemory.h"
#include "TetMeshOutput.h"
#include "TriangleSurfaceInput.h"

#include "vtkDataSet.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkTable.h"
#include "vtkUnstructuredGrid.h"

#include <chrono>
#include <cstdlib>
#include <memory>
#include <mutex>
#include <new>
#include <string>

vtkStandardNewMacro(vtkAdvancingFrontTetrahedralize);

namespace
{
struct LocalMesh
{
  afm::MeshQualitySummary summary;
  bool quadratic = false;
  std::string error;
  std::string openFaces; // the faces of no solid in this rank's input (TriangleSurfaceInput)
};

// Meshes the solids of this rank's `input` into `output` and its boundary triangles.
LocalMesh meshLocalSolids(vtkAdvancingFrontTetrahedralize* self,
                          vtkDataSet* input,
                          const afm::DataSetSizeField* sizeField,
                          vtkUnstructuredGrid* output,
                          vtkUnstructuredGrid* boundary)
{
  LocalMesh local;
  const afm::TriangleSurfaceInput surface = afm::extractTriangleSurface(input);
  const int order = self->GetOrder();
  local.quadratic =
    order == vtkAdvancingFrontTetrahedralize::ORDER_QUADRATIC ||
    (order == vtkAdvancingFrontTetrahedralize::ORDER_FROM_INPUT && surface.quadratic);
  if (!surface.ok)
  {
    local.error = "Invalid input surface: " + surface.error;
    return local;
  }
  local.openFaces = surface.openFaces;

  for (const std::string& warning : surface.warnings)
  {
    vtkWarningWithObjectMacro(self, << warning);
  }

  const auto start = std::chrono::steady_clock::now();
  afm::SolidMeshingOptions options;
  options.elementSize = self->GetElementSize();
  options.growthRate = self->GetGrowthRate();
  options.optimize = self->GetOptimize();
  options.optimizationPasses = self->GetOptimizationPasses();
  options.threads = self->GetNumberOfThreads();
  if (sizeField)
  {
    options.sizeField = [sizeField](const Eigen::Vector3d& x) { return sizeField->size(x); };
    options.sizeFieldSamples = sizeField->samples();
  }
  options.progress = [self](double f) { self->UpdateProgress(0.98 * f); };
  options.abortRequested = [self]() { return self->CheckAbort(); };
  // The advancing front's trace (totals and recovery steps) with Debug on or AFM_VOLUME_TRACE.
  if (self->GetDebug() || std::getenv("AFM_VOLUME_TRACE"))
  {
    options.verbosity = 2;
    options.message = [&surface](size_t solid, int, const std::string& text)
    {
      static std::mutex mutex;
      const std::lock_guard<std::mutex> lock(mutex);
      const std::string line =
        "solid " + std::to_string(surface.volume.solids[solid].solidId) + ": " + text + "\n";
      vtkOutputWindowDisplayText(line.c_str());
    };
  }
  options.availableMemoryBytes = afm::availableMemoryBytes;
  options.memoryTotalBytes = afm::totalMemoryBytes();
  options.memoryReserveBytes = self->GetMemoryReserve() >= 0
                                 ? self->GetMemoryReserve() * 1024 * 1024
                                 : afm::reservedMemoryBytes(options.memoryTotalBytes);
  const afm::VolumeMeshingResult run = afm::meshVolume(surface.volume, options, local.quadratic);
  if (run.aborted)
  {
    output->Initialize();
    return local;
  }
  if (!run.memoryError.empty())
  {
    output->Initialize();
    local.error = "Advancing front " + run.memoryError;
    return local;
  }
  for (const std::string& warning : run.warnings)
  {
    vtkWarningWithObjectMacro(self, << warning);
  }
  local.summary =
    afm::writeTetMesh(*run.mesh, output, boundary, afm::resolveThreadCount(options.threads));
  local.summary.frontSeconds = run.frontSeconds;
  local.summary.optimizationSeconds = run.optimizationSeconds;
  local.summary.addStatistics(run.statistics);
  local.summary.seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const afm::CurvedRepairReport& repair = run.mesh->repair;
  if (repair.straightenedEdges > 0)
  {
    vtkWarningWithObjectMacro(
      self,
      << repair.straightenedEdges
      << " curved boundary edge(s) had to be straightened to keep 10-node elements valid"
      << (repair.straightenedElements > 0
            ? "; " + std::to_string(repair.straightenedElements) +
                " element(s) were made straight-sided (field StraightSidedElements)"
            : std::string()));
  }
  else if (repair.straightenedElements > 0)
  {
    vtkWarningWithObjectMacro(
      self,
      << repair.straightenedElements
      << " 10-node element(s) were straightened (all mid-nodes "
         "at edge midpoints, field StraightSidedElements) to keep them valid");
  }
  if (repair.invalidAfter > 0)
  {
    local.error = std::to_string(repair.invalidAfter) +
                  " 10-node element(s) remain inverted after the curved-element repair (cell array "
                  "ScaledJacobian <= 0)";
  }
  else if (!run.failures.empty())
  {
    local.error =
      "Advancing front could not mesh every solid (the remaining front is in the output as "
      "triangles with Operator -1):\n" +
      run.failures;
  }
  return local;
}
}

vtkAdvancingFrontTetrahedralize::vtkAdvancingFrontTetrahedralize()
  : GrowthRate(afm::defaultVolumeGrowthRate)
  , OptimizationPasses(afm::defaultOptimizationPasses)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(3);
  this->SetSizeArray("Size");
}

vtkAdvancingFrontTetrahedralize::~vtkAdvancingFrontTetrahedralize()
{
  this->SetSizeArray(nullptr);
}

int vtkAdvancingFrontTetrahedralize::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    return afm::fillSizeFieldPortInformation(info);
  }
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

int vtkAdvancingFrontTetrahedralize::FillOutputPortInformation(int port, vtkInformation* info)
{
  if (port == 1)
  {
    info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkTable");
    return 1;
  }
  return this->Superclass::FillOutputPortInformation(port, info);
}

int vtkAdvancingFrontTetrahedralize::RequestData(vtkInformation*,
                                                 vtkInformationVector** inputVector,
                                                 vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkUnstructuredGrid* output = vtkUnstructuredGrid::GetData(outputVector, 0);
  vtkTable* histogram = vtkTable::GetData(outputVector, 1);
  vtkUnstructuredGrid* boundary = vtkUnstructuredGrid::GetData(outputVector, 2);
  if (!input || !output || !histogram || !boundary)
  {
    vtkErrorMacro(<< "missing input or output");
    return 0;
  }
  // Every rank goes through the same collective steps (distribution, summary), errors or not.
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  const vtkSmartPointer<vtkDataSet> local = afm::distributeSolids(controller, input);
  LocalMesh mesh;
  std::unique_ptr<afm::DataSetSizeField> sizeField;
  if (const vtkSmartPointer<vtkDataSet> sizeData =
        afm::gatherSizeField(controller, vtkDataSet::GetData(inputVector[1], 0)))
  {
    sizeField =
      std::make_unique<afm::DataSetSizeField>(sizeData, this->SizeArray ? this->SizeArray : "");
  }
  try
  {
    if (sizeField && !sizeField->error().empty())
    {
      mesh.error = "SizeField input: " + sizeField->error();
    }
    else
    {
      mesh = meshLocalSolids(this, local, sizeField.get(), output, boundary);
    }
  }
  catch (const std::bad_alloc&)
  {
    output->Initialize();
    boundary->Initialize();
    mesh = LocalMesh();
    mesh.error = "Advancing front ran out of memory (an allocation failed); use a larger "
                 "ElementSize or a machine with more memory";
  }
  afm::combineSummary(controller, mesh.summary);
  // Faces of no solid stay on the first rank: it sees here whether any rank had a solid.
  if (mesh.error.empty() && !mesh.openFaces.empty() && mesh.summary.elements > 0)
  {
    vtkWarningMacro(<< "the triangles of faces that bound no solid (SolidId < 0) are ignored: "
                    << mesh.openFaces);
  }
  else if (mesh.error.empty() && !mesh.openFaces.empty())
  {
    mesh.error = "no closed solid to fill with tetrahedra: the input's triangles all bound no "
                 "solid (SolidId < 0): " +
                 mesh.openFaces +
                 ". Close the model (the reader's SewingTolerance), or give a closed surface";
  }
  mesh.summary.writeFieldData(output->GetFieldData(), mesh.quadratic);
  if (!controller || controller->GetLocalProcessId() == 0)
  {
    mesh.summary.writeHistogram(histogram); // once: a fetch appends the tables of all ranks
  }
  this->UpdateProgress(1.0);
  if (!mesh.error.empty())
  {
    vtkErrorMacro(<< mesh.error);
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
  os << indent << "NumberOfThreads: " << this->NumberOfThreads << "\n";
  os << indent << "MemoryReserve: " << this->MemoryReserve << "\n";
  os << indent << "SizeArray: " << (this->SizeArray ? this->SizeArray : "(none)") << "\n";
}
