#include "Tetrahedralizer.h"

#include "AdvancingFrontDriver.h"
#include "MeshState.h"
#include "ParallelFront.h"
#include "SurfaceValidation.h"
#include "VolumeSizeField.h"

#include <algorithm>
#include <sstream>

namespace afm
{

const char* operatorName(Operator op)
{
  switch (op)
  {
    case Operator::Trimming:
      return "Trimming";
    case Operator::Wedging:
      return "Wedging";
    case Operator::Digging:
      return "Digging";
    case Operator::Splitting:
      return "Splitting";
    case Operator::LocalFinishing:
      return "LocalFinishing";
    case Operator::Octahedral:
      return "Octahedral";
    case Operator::Recovery:
      return "Recovery";
  }
  return "Unknown";
}

namespace
{
// Copies the live tetrahedra (and, on failure, the front) out, keeping the input points at
// their indices and numbering only the new nodes that are still used.
void collectResult(const MeshState& state, int inputPointCount, TetrahedralizeResult& result)
{
  std::vector<int> newIndex(state.points.size(), -1);
  result.points.assign(state.points.begin(), state.points.begin() + inputPointCount);
  for (int i = 0; i < inputPointCount; ++i)
    newIndex[i] = i;
  auto map = [&](int n)
  {
    if (newIndex[n] < 0)
    {
      newIndex[n] = static_cast<int>(result.points.size());
      result.points.push_back(state.points[n]);
    }
    return newIndex[n];
  };
  for (std::size_t t = 0; t < state.tets.size(); ++t)
  {
    if (!state.tetAlive[t])
      continue;
    const Tet& tet = state.tets[t];
    result.tets.push_back({ map(tet[0]), map(tet[1]), map(tet[2]), map(tet[3]) });
    result.tetOperator.push_back(state.tetOperator[t]);
  }
  for (int f : state.front.liveFaces())
  {
    const Face& face = state.front.face(f);
    result.remainingFront.push_back({ map(face[0]), map(face[1]), map(face[2]) });
  }
}

// The size field decides where the front puts its new nodes, so another field is another path
// through the same region: a front stuck in a thin or steeply graded region usually gets through
// with faster grading (fewer, larger interior elements), and in thin tubes with interior
// elements no larger than the surface's. Measured on the property test's failures from three
// seeds: 6 of 8 mesh with the first fallback, the other 2 with the second.
struct FallbackSizing
{
  double growthRate;
  double elementSize;
  std::string description;
};

std::vector<FallbackSizing> fallbackSizings(const SurfaceTriangulation& surface,
                                            const ValidatedSurface& valid,
                                            const TetrahedralizeOptions& options)
{
  std::vector<FallbackSizing> attempts{ { options.growthRate, options.elementSize, "" } };
  if (!options.fallbackSizings)
    return attempts;
  const double fasterGrowth = std::max(1.4, options.growthRate + 0.2);
  std::ostringstream growth;
  growth << "with growth rate " << fasterGrowth;
  attempts.push_back({ fasterGrowth, options.elementSize, growth.str() });
  double edgeSum = 0;
  for (const auto& t : valid.triangles)
    for (int i = 0; i < 3; ++i)
      edgeSum += (surface.points[t[i]] - surface.points[t[(i + 1) % 3]]).norm();
  const double cap = 0.75 * edgeSum / (3.0 * static_cast<double>(valid.triangles.size()));
  if (options.elementSize <= 0 || cap < options.elementSize)
  {
    std::ostringstream size;
    size << "with interior elements no larger than " << cap << " (3/4 of the mean surface edge)";
    attempts.push_back({ options.growthRate, cap, size.str() });
  }
  return attempts;
}
} // namespace

void AdvancingFrontStatistics::add(const AdvancingFrontStatistics& other)
{
  for (int level = 0; level < checkLevelCount; ++level)
    elementsAtLevel[level] += other.elementsAtLevel[level];
  steps += other.steps;
  boxes += other.boxes;
  boxElements += other.boxElements;
  recoveries += other.recoveries;
  fallbackRuns += other.fallbackRuns;
}

TetrahedralizeResult tetrahedralize(const SurfaceTriangulation& surface,
                                    const TetrahedralizeOptions& options)
{
  TetrahedralizeResult result;
  if (surface.triangles.empty())
  {
    result.status = TetrahedralizeResult::Status::InvalidInput;
    result.message = "empty input: the surface has no triangles (" +
                     std::to_string(surface.points.size()) + " points)";
    return result;
  }
  const SurfaceValidation validation = validateSurface(surface);
  if (!validation.surface)
  {
    result.status = TetrahedralizeResult::Status::InvalidInput;
    result.message = validation.error;
    return result;
  }
  const ValidatedSurface& valid = *validation.surface;

  // Progress over the attempts never goes back.
  double reported = 0;
  TetrahedralizeOptions attemptOptions = options;
  if (options.progress)
    attemptOptions.progress = [&reported, &options](double f)
    {
      reported = std::max(reported, f);
      options.progress(reported);
    };
  const std::vector<FallbackSizing> attempts = fallbackSizings(surface, valid, options);
  std::string firstFailure, retries;
  for (std::size_t a = 0; a < attempts.size(); ++a)
  {
    attemptOptions.growthRate = attempts[a].growthRate;
    attemptOptions.elementSize = attempts[a].elementSize;
    result = TetrahedralizeResult();
    const VolumeSizeField sizes(surface.points,
                                valid.triangles,
                                attemptOptions.elementSize,
                                attemptOptions.growthRate,
                                options.sizeField,
                                options.sizeFieldSamples.get());
    MeshState state(surface.points);
    for (const auto& t : valid.triangles)
      state.front.addFace(t);
    const ParallelFrontReport boxes =
      advanceInBoxes(state, sizes, attemptOptions, valid.enclosedVolume);
    AdvancingFrontDriver driver(state, sizes, attemptOptions, valid.enclosedVolume);
    result.status = boxes.aborted ? TetrahedralizeResult::Status::Aborted : driver.run();
    result.statistics = driver.statistics();
    result.statistics.add(boxes.statistics);
    result.statistics.boxes = boxes.boxes;
    result.statistics.boxElements = boxes.tets;
    result.statistics.fallbackRuns = static_cast<int>(a);
    const bool success = result.status == TetrahedralizeResult::Status::Success;
    result.message = success         ? std::to_string(state.liveTetCount()) + " tetrahedra"
                     : boxes.aborted ? std::string("aborted on request")
                                     : driver.message();
    collectResult(state, static_cast<int>(surface.points.size()), result);
    if (success)
    {
      result.remainingFront.clear();
      if (a > 0)
        result.warning = "the advancing front got stuck with the requested sizing (" +
                         firstFailure + "); meshed " + attempts[a].description + " instead";
      return result;
    }
    if (result.status != TetrahedralizeResult::Status::Failed)
      return result; // aborted: no retry
    if (a == 0)
      firstFailure = result.message;
    else
    {
      retries += "; retried " + attempts[a].description + ": " + result.message;
      result.message = firstFailure + retries;
    }
  }
  return result;
}

} // namespace afm
