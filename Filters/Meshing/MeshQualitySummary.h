// The quality summary of a tetrahedral mesh (counts, S statistics, histogram), computed per
// piece and combined over pieces, so every MPI rank can report the whole mesh's numbers.
#ifndef afm_MeshQualitySummary_h
#define afm_MeshQualitySummary_h

#include "Tetrahedralizer.h"

#include <array>
#include <vector>

class vtkFieldData;
class vtkTable;

namespace afm
{
struct MeshQualitySummary
{
  static constexpr int Bins = 10; // of S = 3r/R, 0.1 wide

  double elements = 0;
  double sumS = 0;
  double minS = 1.0;             // 1 when there are no elements, until written
  double smallestDihedral = 180; // degrees
  double goodElements = 0;       // S >= 0.8
  std::array<double, Bins> bins{};
  double invalidCurvedBefore = 0, straightenedEdges = 0, straightenedElements = 0,
         invalidCurvedAfter = 0;
  double seconds = 0; // wall time of the volume step (the slowest piece's when combined)
  // Thread time of the advancing front and of the optimization, summed over solids and pieces.
  double frontSeconds = 0, optimizationSeconds = 0;
  // What made the elements: per Operator value (the advancing front's operators, then the
  // optimizer's "Swap"), and the advancing front's statistics summed over solids.
  std::array<double, operatorCount + 1> elementsPerOperator{};
  std::array<double, checkLevelCount> elementsAtCheckLevel{};
  double frontSteps = 0, recoveries = 0, fallbackRuns = 0;
  double elementsInBoxes = 0; // built in boxes on several threads (afm::advanceInBoxes)

  void addStatistics(const AdvancingFrontStatistics& statistics);

  void addElement(double s, double minDihedralDegrees);

  // How pieces combine a field: counts and times add up, minima and the slowest wall time not.
  enum class Reduction
  {
    Sum,
    Min,
    Max
  };
  // Calls f(field, reduction) for every field, always in the same order: the one list that
  // values() and setValues() share.
  template<class Summary, class F>
  static void forEachField(Summary& s, F f)
  {
    for (auto* sum : { &s.elements,
                       &s.sumS,
                       &s.goodElements,
                       &s.invalidCurvedBefore,
                       &s.straightenedEdges,
                       &s.straightenedElements,
                       &s.invalidCurvedAfter,
                       &s.frontSeconds,
                       &s.optimizationSeconds,
                       &s.frontSteps,
                       &s.recoveries,
                       &s.fallbackRuns,
                       &s.elementsInBoxes })
      f(*sum, Reduction::Sum);
    for (auto& bin : s.bins)
      f(bin, Reduction::Sum);
    for (auto& count : s.elementsPerOperator)
      f(count, Reduction::Sum);
    for (auto& count : s.elementsAtCheckLevel)
      f(count, Reduction::Sum);
    f(s.minS, Reduction::Min);
    f(s.smallestDihedral, Reduction::Min);
    f(s.seconds, Reduction::Max);
  }

  // The fields combined by `r`, flattened for a reduction over ranks, and put back.
  std::vector<double> values(Reduction r) const;
  void setValues(Reduction r, const std::vector<double>& values);

  // Field arrays NumberOfElements, Min/MeanNormalizedRadiusRatio,
  // FractionNormalizedRadiusRatioAtLeast0.8, SmallestDihedralAngle, SecondsVolumeMeshing,
  // SecondsAdvancingFront, SecondsOptimization, ElementsPerOperator (one tuple per Operator
  // value, as OperatorNames), ElementsPerCheckLevel (one tuple per level, 0 strictest),
  // AdvancingFrontSteps, Recoveries, FallbackRuns and, for 10-node meshes, the curved-element
  // repair counts.
  void writeFieldData(vtkFieldData* fd, bool quadratic) const;

  // Columns BinStart, BinEnd, Count, Fraction.
  void writeHistogram(vtkTable* histogram) const;
};
}

#endif
