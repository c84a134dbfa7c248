// A size field given as data: any VTK dataset with a point array of wanted element sizes,
// interpolated inside its cells (a probe). Where no cell holds a point, or the value there is
// not a positive number, it asks for nothing (infinity). Thread-safe queries.
#ifndef afm_DataSetSizeField_h
#define afm_DataSetSizeField_h

#include "SizeFunction.h"
#include "Tetrahedralizer.h" // SizeSamples

#include "vtkSmartPointer.h"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <utility>
#include <vector>

class vtkAbstractCellLocator;
class vtkDataArray;
class vtkDataSet;
class vtkInformation;
class vtkMultiProcessController;

namespace afm
{
class DataSetSizeField : public SizeFunction
{
public:
  // Empty error(): ready. Otherwise error() says what is wrong with `data` or `arrayName`.
  DataSetSizeField(vtkDataSet* data, const std::string& arrayName);
  ~DataSetSizeField() override;

  const std::string& error() const { return this->Error; }
  double size(const Eigen::Vector3d& x) const override;
  // The dataset's points with a positive size, for grading from them (shared with the meshing
  // options, not copied).
  const std::shared_ptr<const SizeSamples>& samples() const { return this->Samples; }

private:
  vtkSmartPointer<vtkDataSet> Data;
  vtkSmartPointer<vtkAbstractCellLocator> Locator;
  vtkDataArray* Sizes = nullptr;
  int MaxCellSize = 0;
  std::string Error;
  std::shared_ptr<const SizeSamples> Samples;
};

// The filters' optional SizeField input port: any vtkDataSet.
int fillSizeFieldPortInformation(vtkInformation* info);
// The whole size field on every rank: the pieces of all ranks (ParaView splits a parallel
// source's output) appended into one. Collective: every rank of `controller` must call it, with
// null where a rank has no field (then all return null). Without MPI: `piece` itself.
vtkSmartPointer<vtkDataSet> gatherSizeField(vtkMultiProcessController* controller,
                                            vtkDataSet* piece);
}

#endif
