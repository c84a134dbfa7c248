#include "SolidDistribution.h"

#include "vtkCellData.h"
#include "vtkCommunicator.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkExtractCells.h"
#include "vtkIdList.h"
#include "vtkMultiProcessController.h"
#include "vtkNew.h"
#include "vtkUnstructuredGrid.h"

#include <algorithm>
#include <map>
#include <numeric>

namespace afm
{
namespace
{
constexpr int SolidsTag = 841207;

vtkSmartPointer<vtkDataSet> extractCells(vtkDataSet* input, vtkIdList* cells)
{
  vtkNew<vtkExtractCells> extract;
  extract->SetInputData(input);
  extract->SetCellList(cells);
  extract->Update();
  vtkSmartPointer<vtkDataSet> part = extract->GetOutput();
  part->GetFieldData()->ShallowCopy(input->GetFieldData());
  return part;
}
}

std::vector<int> assignSolidsToRanks(const std::vector<long long>& triangles, int ranks)
{
  std::vector<size_t> order(triangles.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(
    order.begin(), order.end(), [&](size_t a, size_t b) { return triangles[a] > triangles[b]; });
  std::vector<long long> load(static_cast<size_t>(std::max(1, ranks)), 0);
  std::vector<int> rank(triangles.size(), 0);
  for (size_t s : order)
  {
    const auto least = std::min_element(load.begin(), load.end());
    rank[s] = static_cast<int>(least - load.begin());
    *least += triangles[s];
  }
  return rank;
}

vtkSmartPointer<vtkDataSet> distributeSolids(vtkMultiProcessController* controller,
                                             vtkDataSet* input)
{
  const int ranks = controller ? controller->GetNumberOfProcesses() : 1;
  if (ranks < 2)
  {
    return input;
  }
  const int me = controller->GetLocalProcessId();
  long long elsewhere = me > 0 ? static_cast<long long>(input->GetNumberOfCells()) : 0, any = 0;
  controller->AllReduce(&elsewhere, &any, 1, vtkCommunicator::MAX_OP);
  if (any > 0)
  {
    return input; // already distributed: each rank meshes what it holds
  }
  if (me > 0)
  {
    vtkSmartPointer<vtkDataObject> received;
    received.TakeReference(controller->ReceiveDataObject(0, SolidsTag));
    vtkDataSet* part = vtkDataSet::SafeDownCast(received);
    return part ? vtkSmartPointer<vtkDataSet>(part) : vtkSmartPointer<vtkDataSet>(input);
  }

  // Rank 0: group the cells by SolidId (faces of no solid, SolidId < 0, stay here).
  vtkDataArray* solidIds = input->GetCellData()->GetArray("SolidId");
  std::map<int, std::vector<vtkIdType>> cellsOfSolid;
  std::vector<vtkIdType> unassigned;
  for (vtkIdType c = 0; c < input->GetNumberOfCells(); ++c)
  {
    const int id = solidIds ? static_cast<int>(solidIds->GetTuple1(c)) : 0;
    (id < 0 ? unassigned : cellsOfSolid[id]).push_back(c);
  }
  std::vector<long long> sizes;
  for (const auto& entry : cellsOfSolid)
  {
    sizes.push_back(static_cast<long long>(entry.second.size()));
  }
  const std::vector<int> owner = assignSolidsToRanks(sizes, ranks);
  std::vector<vtkNew<vtkIdList>> cells(static_cast<size_t>(ranks));
  size_t s = 0;
  for (const auto& entry : cellsOfSolid)
  {
    for (vtkIdType c : entry.second)
    {
      cells[static_cast<size_t>(owner[s])]->InsertNextId(c);
    }
    ++s;
  }
  for (vtkIdType c : unassigned)
  {
    cells[0]->InsertNextId(c);
  }
  for (int r = 1; r < ranks; ++r)
  {
    vtkSmartPointer<vtkDataSet> part = extractCells(input, cells[static_cast<size_t>(r)]);
    controller->Send(part, r, SolidsTag);
  }
  if (cells[0]->GetNumberOfIds() == input->GetNumberOfCells())
  {
    return input;
  }
  return extractCells(input, cells[0]);
}

void combineSummary(vtkMultiProcessController* controller, MeshQualitySummary& summary)
{
  if (!controller || controller->GetNumberOfProcesses() < 2)
  {
    return;
  }
  using R = MeshQualitySummary::Reduction;
  const std::pair<R, int> reductions[] = { { R::Sum, vtkCommunicator::SUM_OP },
                                           { R::Min, vtkCommunicator::MIN_OP },
                                           { R::Max, vtkCommunicator::MAX_OP } };
  for (const auto& [reduction, op] : reductions)
  {
    std::vector<double> local = summary.values(reduction), all(local.size());
    controller->AllReduce(local.data(), all.data(), static_cast<vtkIdType>(local.size()), op);
    summary.setValues(reduction, all);
  }
}
}
