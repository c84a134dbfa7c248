#include "MeshQualitySummary.h"

#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkTable.h"

#include <algorithm>

namespace afm
{
namespace
{
void addValue(vtkFieldData* fd, const char* name, double value)
{
  vtkNew<vtkDoubleArray> a;
  a->SetName(name);
  a->InsertNextValue(value);
  fd->AddArray(a);
}

// One tuple per entry: the count of elements of each kind.
void addCounts(vtkFieldData* fd, const char* name, const double* counts, int n)
{
  vtkNew<vtkIdTypeArray> a;
  a->SetName(name);
  a->SetNumberOfTuples(n);
  for (int i = 0; i < n; ++i)
  {
    a->SetValue(i, static_cast<vtkIdType>(counts[i]));
  }
  fd->AddArray(a);
}

vtkSmartPointer<vtkDoubleArray> column(const char* name)
{
  auto a = vtkSmartPointer<vtkDoubleArray>::New();
  a->SetName(name);
  a->SetNumberOfTuples(MeshQualitySummary::Bins);
  return a;
}
}

void MeshQualitySummary::addStatistics(const AdvancingFrontStatistics& statistics)
{
  for (int level = 0; level < checkLevelCount; ++level)
  {
    this->elementsAtCheckLevel[level] += static_cast<double>(statistics.elementsAtLevel[level]);
  }
  this->frontSteps += static_cast<double>(statistics.steps);
  this->recoveries += statistics.recoveries;
  this->fallbackRuns += statistics.fallbackRuns;
  this->elementsInBoxes += static_cast<double>(statistics.boxElements);
}

void MeshQualitySummary::addElement(double s, double minDihedralDegrees)
{
  this->elements += 1;
  this->sumS += s;
  this->minS = std::min(this->minS, s);
  this->smallestDihedral = std::min(this->smallestDihedral, minDihedralDegrees);
  this->goodElements += s >= 0.8 ? 1 : 0;
  ++this->bins[std::min(Bins - 1, std::max(0, static_cast<int>(s * Bins)))];
}

std::vector<double> MeshQualitySummary::values(Reduction r) const
{
  std::vector<double> v;
  forEachField(*this,
               [&](const double& field, Reduction fieldReduction)
               {
                 if (fieldReduction == r)
                   v.push_back(field);
               });
  return v;
}

void MeshQualitySummary::setValues(Reduction r, const std::vector<double>& values)
{
  size_t next = 0;
  forEachField(*this,
               [&](double& field, Reduction fieldReduction)
               {
                 if (fieldReduction == r)
                   field = values.at(next++);
               });
}

void MeshQualitySummary::writeFieldData(vtkFieldData* fd, bool quadratic) const
{
  const bool any = this->elements > 0;
  addValue(fd, "NumberOfElements", this->elements);
  addValue(fd, "MinNormalizedRadiusRatio", any ? this->minS : 0.0);
  addValue(fd, "MeanNormalizedRadiusRatio", any ? this->sumS / this->elements : 0.0);
  addValue(
    fd, "FractionNormalizedRadiusRatioAtLeast0.8", any ? this->goodElements / this->elements : 0.0);
  addValue(fd, "SmallestDihedralAngle", any ? this->smallestDihedral : 0.0);
  addValue(fd, "SecondsVolumeMeshing", this->seconds);
  addValue(fd, "SecondsAdvancingFront", this->frontSeconds);
  addValue(fd, "SecondsOptimization", this->optimizationSeconds);
  addCounts(fd,
            "ElementsPerOperator",
            this->elementsPerOperator.data(),
            static_cast<int>(this->elementsPerOperator.size()));
  addCounts(fd,
            "ElementsPerCheckLevel",
            this->elementsAtCheckLevel.data(),
            static_cast<int>(this->elementsAtCheckLevel.size()));
  addValue(fd, "AdvancingFrontSteps", this->frontSteps);
  addValue(fd, "Recoveries", this->recoveries);
  addValue(fd, "FallbackRuns", this->fallbackRuns);
  addValue(fd, "ElementsInBoxes", this->elementsInBoxes);
  if (quadratic)
  {
    addValue(fd, "InvalidCurvedElementsBeforeRepair", this->invalidCurvedBefore);
    addValue(fd, "StraightenedBoundaryEdges", this->straightenedEdges);
    addValue(fd, "StraightSidedElements", this->straightenedElements);
    addValue(fd, "InvalidCurvedElements", this->invalidCurvedAfter);
  }
}

void MeshQualitySummary::writeHistogram(vtkTable* histogram) const
{
  auto lower = column("BinStart");
  auto upper = column("BinEnd");
  auto fraction = column("Fraction");
  vtkNew<vtkIdTypeArray> count;
  count->SetName("Count");
  count->SetNumberOfTuples(Bins);
  for (int b = 0; b < Bins; ++b)
  {
    lower->SetValue(b, static_cast<double>(b) / Bins);
    upper->SetValue(b, static_cast<double>(b + 1) / Bins);
    count->SetValue(b, static_cast<vtkIdType>(this->bins[b]));
    fraction->SetValue(b, this->elements > 0 ? this->bins[b] / this->elements : 0.0);
  }
  histogram->AddColumn(lower);
  histogram->AddColumn(upper);
  histogram->AddColumn(count);
  histogram->AddColumn(fraction);
}
}
