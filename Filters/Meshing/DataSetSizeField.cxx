#include "DataSetSizeField.h"

#include "vtkAlgorithm.h"
#include "vtkAppendFilter.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkGenericCell.h"
#include "vtkInformation.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkStaticCellLocator.h"
#include "vtkUnstructuredGrid.h"

#include <cmath>
#include <limits>

namespace afm
{
DataSetSizeField::DataSetSizeField(vtkDataSet* data, const std::string& arrayName)
  : Data(data)
{
  if (!data || data->GetNumberOfPoints() == 0)
  {
    this->Error = "the size field has no points";
    return;
  }
  this->Sizes = data->GetPointData()->GetArray(arrayName.c_str());
  if (!this->Sizes || this->Sizes->GetNumberOfComponents() != 1)
  {
    std::string names;
    for (int i = 0; i < data->GetPointData()->GetNumberOfArrays(); ++i)
    {
      const char* name = data->GetPointData()->GetArrayName(i);
      names += std::string(names.empty() ? "" : ", ") + (name ? name : "(unnamed)");
    }
    this->Error = "the size field has no one-component point array '" + arrayName +
                  "' (its point arrays: " + (names.empty() ? "none" : names) + ")";
    return;
  }
  auto samples = std::make_shared<SizeSamples>();
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
  {
    const double h = this->Sizes->GetComponent(i, 0);
    if (std::isfinite(h) && h > 0)
    {
      Eigen::Vector3d x;
      data->GetPoint(i, x.data());
      samples->emplace_back(x, h);
    }
  }
  this->Samples = samples;
  if (this->Samples->empty())
  {
    this->Error = "the size field's array '" + arrayName + "' has no positive value";
    return;
  }
  if (data->GetNumberOfCells() > 0)
  {
    this->MaxCellSize = data->GetMaxCellSize();
    auto locator = vtkSmartPointer<vtkStaticCellLocator>::New();
    locator->SetDataSet(data);
    locator->BuildLocator();
    this->Locator = locator;
  }
}

DataSetSizeField::~DataSetSizeField() = default;

double DataSetSizeField::size(const Eigen::Vector3d& x) const
{
  constexpr double none = std::numeric_limits<double>::infinity();
  if (!this->Locator)
  {
    return none; // points only: they act through samples()
  }
  // Per thread: FindCell is thread-safe with the caller's own cell and weights.
  thread_local vtkNew<vtkGenericCell> cell;
  thread_local std::vector<double> weights;
  weights.resize(static_cast<size_t>(std::max(this->MaxCellSize, 1)));
  double point[3] = { x[0], x[1], x[2] }, pcoords[3];
  int subId = 0;
  const vtkIdType id = this->Locator->FindCell(point, 0.0, cell, subId, pcoords, weights.data());
  if (id < 0)
  {
    return none;
  }
  double h = 0;
  for (vtkIdType k = 0; k < cell->GetNumberOfPoints(); ++k)
  {
    const double value = this->Sizes->GetComponent(cell->GetPointId(k), 0);
    if (!(std::isfinite(value) && value > 0))
    {
      return none;
    }
    h += weights[static_cast<size_t>(k)] * value;
  }
  return h > 0 ? h : none;
}

int fillSizeFieldPortInformation(vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataSet");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

vtkSmartPointer<vtkDataSet> gatherSizeField(vtkMultiProcessController* controller,
                                            vtkDataSet* piece)
{
  if (!controller || controller->GetNumberOfProcesses() < 2)
  {
    return piece;
  }
  int mine = piece ? 1 : 0, any = 0;
  controller->AllReduce(&mine, &any, 1, vtkCommunicator::MAX_OP);
  if (!any)
  {
    return nullptr;
  }
  vtkSmartPointer<vtkDataSet> local = piece;
  if (!local)
  {
    local = vtkSmartPointer<vtkUnstructuredGrid>::New(); // an empty piece
  }
  std::vector<vtkSmartPointer<vtkDataObject>> pieces;
  controller->AllGather(local, pieces);
  vtkNew<vtkAppendFilter> append;
  for (const auto& received : pieces)
  {
    if (auto* data = vtkDataSet::SafeDownCast(received))
    {
      if (data->GetNumberOfPoints() > 0)
      {
        append->AddInputData(data);
      }
    }
  }
  if (append->GetNumberOfInputConnections(0) == 0)
  {
    return local;
  }
  append->Update();
  return vtkSmartPointer<vtkDataSet>(append->GetOutput());
}
}
