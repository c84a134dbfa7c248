// Meshes several solids at once: the advancing front and the optimization of each solid run on
// a pool of worker threads while the calling thread reports progress, polls for abort and
// watches the machine's free memory. Each solid is meshed by one worker from start to end, with
// the spare threads when there are fewer solids than threads (a big solid's front in boxes,
// ParallelFront.h, and its optimizer); the results do not depend on the number of threads.
#ifndef afm_ParallelSolidMesher_h
#define afm_ParallelSolidMesher_h

#include "TetMeshOptimizer.h"
#include "Tetrahedralizer.h"

#include <functional>
#include <string>
#include <vector>

namespace afm
{
struct SolidMeshingOptions
{
  double elementSize = 0;
  double growthRate = defaultVolumeGrowthRate;
  bool optimize = true;
  int optimizationPasses = defaultOptimizationPasses;
  int threads = 0;                                         // 0: one per core
  std::function<double(const Eigen::Vector3d&)> sizeField; // see TetrahedralizeOptions
  std::shared_ptr<const SizeSamples> sizeFieldSamples;     // see TetrahedralizeOptions
  std::function<void(double)> progress;                    // called on the calling thread only
  std::function<bool()> abortRequested;                    // called on the calling thread only
  // The memory watchdog: below memoryReserveBytes of availableMemoryBytes() (-1: unknown) the
  // run stops with a message rather than risk the OOM killer. No function: no watchdog.
  std::function<double()> availableMemoryBytes;
  double memoryReserveBytes = 0;
  double memoryTotalBytes = -1; // for the message
  // The advancing front's diagnostics (see TetrahedralizeOptions::verbosity), with the index of
  // the solid; called on the worker threads.
  int verbosity = 0;
  std::function<void(size_t solid, int level, const std::string&)> message;
};

struct MeshedSolid
{
  TetrahedralizeResult result;
  bool optimized = false;
  std::vector<int> origin; // when optimized: the AF tet of each tet, -1 if new
  // When optimized: the position before optimization of each output node (NaN for a node the
  // optimizer inserted), and nodeOrigin its index in the advancing-front mesh (-1 if inserted).
  // The optimizer removes nodes (edge collapse), so the output numbering differs after the
  // fixed surface nodes, which come first and keep their indices.
  std::vector<Eigen::Vector3d> pointsBefore;
  std::vector<int> nodeOrigin;
  double frontSeconds = 0, optimizationSeconds = 0; // wall time of the two steps
};

struct SolidMeshingRun
{
  std::vector<MeshedSolid> solids; // in the order of the input surfaces
  bool aborted = false;
  std::string memoryError; // set when meshing stopped because memory ran out (then no solid
                           // is complete enough to output)
};

SolidMeshingRun meshSolids(const std::vector<const SurfaceTriangulation*>& surfaces,
                           const SolidMeshingOptions& options);
}

#endif
