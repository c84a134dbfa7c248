#include "VolumePipeline.h"

#include "ParallelFor.h"

namespace afm
{

VolumeMeshingResult meshVolume(const VolumeMeshingInput& input,
                               const SolidMeshingOptions& options,
                               bool quadratic)
{
  VolumeMeshingResult out;
  std::vector<const SurfaceTriangulation*> surfaces;
  for (const SolidInput& solid : input.solids)
  {
    surfaces.push_back(&solid.surface);
  }
  SolidMeshingRun run = meshSolids(surfaces, options);
  out.aborted = run.aborted;
  out.memoryError = run.memoryError;
  if (run.aborted || !run.memoryError.empty())
  {
    return out;
  }
  out.mesh = std::make_unique<TetMeshAssembly>(input.edgeMidNodes, quadratic);
  for (size_t i = 0; i < input.solids.size(); ++i)
  {
    const SolidInput& solid = input.solids[i];
    const MeshedSolid& meshed = run.solids[i];
    out.frontSeconds += meshed.frontSeconds;
    out.optimizationSeconds += meshed.optimizationSeconds;
    out.statistics.add(meshed.result.statistics);
    const std::string name = "solid " + std::to_string(solid.solidId) + ": ";
    if (meshed.result.status != TetrahedralizeResult::Status::Success)
    {
      out.failures += name + meshed.result.message + "\n";
    }
    else if (!meshed.result.warning.empty())
    {
      out.warnings.push_back(name + meshed.result.warning);
    }
    if (meshed.optimized)
    {
      out.mesh->addSolid(solid, meshed.result, meshed.origin, meshed.pointsBefore);
    }
    else
    {
      out.mesh->addSolid(solid, meshed.result);
    }
    run.solids[i] = MeshedSolid(); // copied into the mesh: free it now
  }
  if (quadratic)
  {
    out.mesh->repairCurvedElements(resolveThreadCount(options.threads));
  }
  return out;
}

} // namespace afm
