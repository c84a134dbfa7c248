#include "Tetrahedralizer.h"

#include "AdvancingFrontDriver.h"
#include "MeshState.h"
#include "SurfaceValidation.h"
#include "VolumeSizeField.h"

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
} // namespace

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
  const VolumeSizeField sizes(
    surface.points, valid.triangles, options.elementSize, options.growthRate);
  MeshState state(surface.points);
  for (const auto& t : valid.triangles)
    state.front.addFace(t);
  AdvancingFrontDriver driver(state, sizes, options, valid.enclosedVolume);
  result.status = driver.run();
  result.message = result.status == TetrahedralizeResult::Status::Success
                     ? std::to_string(state.liveTetCount()) + " tetrahedra"
                     : driver.message();
  collectResult(state, static_cast<int>(surface.points.size()), result);
  if (result.status == TetrahedralizeResult::Status::Success)
    result.remainingFront.clear();
  return result;
}

} // namespace afm
