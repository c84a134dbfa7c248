// Benchmark of the volume step (not a test): tets per CPU second (the machine may be shared) on
// icospheres and tori of growing size, and on a cube with an interior element size.
// Usage: afm_volume_benchmark [max icosphere level, default 5] [threads, default 1]
//        [tets per box, default TetrahedralizeOptions' (0: one solid on one thread)]
#include "MeshValidation.h"
#include "SyntheticSurfaces.h"

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <iostream>

using namespace afm;
using namespace afm::testing;

namespace
{
TetrahedralizeOptions defaults;

void run(const std::string& name,
         const SurfaceTriangulation& surface,
         const TetrahedralizeOptions& options = defaults)
{
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpuStart = std::clock();
  const TetrahedralizeResult result = tetrahedralize(surface, options);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpuSeconds = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
  const MeshReport report = checkMesh(surface, result);
  std::cout << name << ": " << surface.triangles.size() << " triangles -> " << report.tets
            << " tets in " << seconds << " s wall, " << cpuSeconds
            << " s CPU = " << static_cast<long>(report.tets / cpuSeconds)
            << " tets per CPU second, " << static_cast<long>(report.tets / seconds)
            << " per second; " << result.statistics.boxElements << " tets in "
            << result.statistics.boxes << " boxes; "
            << (result.status == TetrahedralizeResult::Status::Success ? "ok" : result.message)
            << "; " << report.summary() << std::endl;
}
} // namespace

int main(int argc, char** argv)
{
  const int maxLevel = argc > 1 ? std::atoi(argv[1]) : 5;
  if (argc > 2)
    defaults.threads = std::atoi(argv[2]);
  if (argc > 3)
    defaults.tetsPerBox = std::atof(argv[3]);
  for (int level = 2; level <= maxLevel; ++level)
    run("icosphere-" + std::to_string(level), icosphere(level));
  for (int n : { 24, 48, 96 })
    run("torus-" + std::to_string(n), torus(2.0, 0.7, 2 * n, n / 2));
  for (double size : { 0.25, 0.125 })
  {
    TetrahedralizeOptions options = defaults;
    options.elementSize = size;
    run("cube-8-elementSize-" + std::to_string(size), subdividedCube(8), options);
  }
  return 0;
}
