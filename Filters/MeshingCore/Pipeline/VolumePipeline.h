// The whole volume step in one call, without VTK: the closed surface of every solid ->
// advancing-front tets -> optimization (solids on a thread pool, ParallelSolidMesher) -> one
// mesh with shared interface nodes (TetMeshAssembly) -> 10-node elements with the input's
// curved boundary mid-nodes -> the repair of curved elements.
#pragma once

#include "ParallelSolidMesher.h"
#include "TetMeshAssembly.h"

#include <memory>
#include <string>
#include <vector>

namespace afm
{

struct VolumeMeshingInput
{
  std::vector<SolidInput> solids;
  EdgeMidNodes edgeMidNodes; // quadratic input only
};

struct VolumeMeshingResult
{
  std::unique_ptr<TetMeshAssembly> mesh; // null when aborted or out of memory
  bool aborted = false;
  std::string memoryError;           // set when meshing stopped for lack of memory
  std::string failures;              // "solid N: why" per failed solid, one per line
  std::vector<std::string> warnings; // "solid N: what", per solid meshed with a warning
  double frontSeconds = 0, optimizationSeconds = 0; // summed over solids
  AdvancingFrontStatistics statistics;              // summed over solids
};

// `quadratic`: 10-node tets, then their repair. `input` must outlive the result's mesh.
VolumeMeshingResult meshVolume(const VolumeMeshingInput& input,
                               const SolidMeshingOptions& options,
                               bool quadratic);

} // namespace afm
