// Benchmark of the optimization (not a test): advancing-front meshes of the synthetic surfaces,
// surface nodes fixed, quality before and after and the time of both steps.
// Usage: afm_optimization_benchmark [passes] [threads] [surface name filter]; passes defaults to
// 8 (testOptimizationPasses, as the README's tables were measured), not the filter's 3. One
// summary line per surface goes to stderr. AFM_SWAP_CUTOFF, AFM_MIN_GAIN, AFM_SMOOTHING_ITERATIONS,
// AFM_COLLAPSES (0/1), AFM_COLLAPSE_CUTOFF, AFM_WORST_SWEEPS (0: no worst-elements phase),
// AFM_WORST_CUTOFF and AFM_WORST_SUM_LOSS override options.
#include "MeshChecks.h"
#include "SyntheticSurfaces.h"
#include "TetMeshOptimizer.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <numeric>
#include <string>

using namespace afm;
using namespace afm::testing;

namespace
{

double seconds(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void printRow(const char* label, std::size_t tets, const Stats& s, double time)
{
  std::printf(
    "  %-7s tets %7zu  minS %.4f  meanS %.4f  S>=0.8 %5.1f%%  minDihedral %5.2f  %.3f s\n",
    label,
    tets,
    s.minS,
    s.meanS,
    100 * s.fractionAbove08,
    s.minDihedral,
    time);
}

// The best S any apex can give a tet on triangle (a,b,c) (pattern search from above the
// centroid): a bound on the tets of a fixed boundary face.
double bestApexS(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  Eigen::Vector3d n = (b - a).cross(c - a);
  const double edge = ((b - a).norm() + (c - b).norm() + (a - c).norm()) / 3;
  n.normalize();
  // Try both sides: the caller does not know which one the mesh is on.
  double best = 0;
  for (double side : { 1.0, -1.0 })
  {
    Eigen::Vector3d p = (a + b + c) / 3 + side * 0.8165 * edge * n;
    auto score = [&](const Eigen::Vector3d& q)
    { return std::max(tetRadiusRatio(a, b, c, q), tetRadiusRatio(b, a, c, q)); };
    double s = score(p);
    for (double step = 0.2 * edge; step > 1e-4 * edge; step *= 0.5)
    {
      bool improved = true;
      while (improved)
      {
        improved = false;
        for (int d = 0; d < 3; ++d)
          for (double sign : { 1.0, -1.0 })
          {
            Eigen::Vector3d q = p;
            q[d] += sign * step;
            double sq = score(q);
            if (sq > s)
            {
              s = sq;
              p = q;
              improved = true;
            }
          }
      }
    }
    best = std::max(best, s);
  }
  return best;
}

void run(const std::string& name,
         const SurfaceTriangulation& surface,
         const TetOptimizationOptions& options)
{
  auto start = std::chrono::steady_clock::now();
  std::clock_t cpuStart = std::clock();
  TetrahedralizeResult mesh = tetrahedralize(surface, {});
  const double afTime = seconds(start);
  const double afCpu = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
  if (mesh.status != TetrahedralizeResult::Status::Success)
  {
    std::printf("%s: meshing failed: %s\n", name.c_str(), mesh.message.c_str());
    return;
  }
  std::vector<bool> fixed(mesh.points.size(), false);
  std::fill(fixed.begin(), fixed.begin() + static_cast<long>(surface.points.size()), true);
  std::vector<int> origin(mesh.tets.size());
  std::iota(origin.begin(), origin.end(), 0);
  std::printf("%s\n", name.c_str());
  printRow("before", mesh.tets.size(), stats(mesh.points, mesh.tets), afTime);
  std::printf("  meshing CPU %.3f s\n", afCpu);
  start = std::chrono::steady_clock::now();
  cpuStart = std::clock();
  TetOptimizationReport r = optimizeTetMesh(mesh.points, mesh.tets, origin, fixed, options);
  const double optTime = seconds(start);
  const double optCpu = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
  const Stats after = stats(mesh.points, mesh.tets);
  printRow("after", mesh.tets.size(), after, optTime);
  std::fprintf(stderr,
               "%-24s tets %6zu minS %.3f mean %.4f >=0.8 %5.1f%% dihedral %5.2f  passes %d  "
               "collapses %d  worst sweeps %d  CPU AF %.3f opt %.3f  wall AF %.3f opt %.3f\n",
               name.c_str(),
               mesh.tets.size(),
               after.minS,
               after.meanS,
               100 * after.fractionAbove08,
               after.minDihedral,
               r.passes,
               r.collapses,
               r.worstElementSweeps,
               afCpu,
               optCpu,
               afTime,
               optTime);
  std::printf("  mean S after each pass:");
  for (double m : r.passMeanS)
    std::printf(" %.4f", m);
  std::printf("\n");
  // Where the poor tets are: by the number of fixed (surface) nodes.
  {
    int count[5] = {}, below[5] = {};
    double sum[5] = {};
    for (const auto& t : mesh.tets)
    {
      int f = 0;
      for (int v : t)
        f += fixed[static_cast<std::size_t>(v)] ? 1 : 0;
      const auto& p = mesh.points;
      double q = tetRadiusRatio(p[static_cast<std::size_t>(t[0])],
                                p[static_cast<std::size_t>(t[1])],
                                p[static_cast<std::size_t>(t[2])],
                                p[static_cast<std::size_t>(t[3])]);
      ++count[f];
      sum[f] += q;
      below[f] += q < 0.8 ? 1 : 0;
    }
    // What the fixed surface forces: tets with four fixed nodes (only swaps change them), and
    // tets on a fixed triangle (three fixed nodes) that no apex could bring to S >= 0.8, or to
    // S >= 0.5. The minimum S and dihedral are also given over the tets not forced below 0.5.
    int allFixed = 0, capped08 = 0, capped05 = 0;
    double freeMinS = 1, freeMinDihedral = 180;
    for (const auto& t : mesh.tets)
    {
      const auto& p = mesh.points;
      std::array<Eigen::Vector3d, 4> x;
      int f = 0, free = -1;
      for (int k = 0; k < 4; ++k)
      {
        x[static_cast<std::size_t>(k)] =
          p[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])];
        if (fixed[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])])
          ++f;
        else
          free = k;
      }
      double cap = 1;
      if (f == 4)
      {
        ++allFixed;
        cap = 0;
      }
      else if (f == 3)
      {
        std::array<Eigen::Vector3d, 3> tri;
        for (int k = 0, m = 0; k < 4; ++k)
          if (k != free)
            tri[static_cast<std::size_t>(m++)] = x[static_cast<std::size_t>(k)];
        cap = bestApexS(tri[0], tri[1], tri[2]);
        capped08 += cap < 0.8 ? 1 : 0;
        capped05 += cap < 0.5 ? 1 : 0;
      }
      if (cap >= 0.5)
      {
        freeMinS = std::min(freeMinS, tetRadiusRatio(x[0], x[1], x[2], x[3]));
        freeMinDihedral =
          std::min(freeMinDihedral, dihedralAngles(x[0], x[1], x[2], x[3]).minDegrees);
      }
    }
    std::printf("    forced: %d tets with 4 fixed nodes, %d on a fixed triangle capped below S 0.8 "
                "(%d below 0.5); the others: min S %.4f, min dihedral %.2f\n",
                allFixed,
                capped08,
                capped05,
                freeMinS,
                freeMinDihedral);
    for (int f = 0; f < 5; ++f)
      if (count[f])
        std::printf("    %d fixed nodes: %6d tets, mean S %.4f, %5.1f%% below 0.8\n",
                    f,
                    count[f],
                    sum[f] / count[f],
                    100.0 * below[f] / count[f]);
  }
  std::printf("  passes %d, nodes moved %d, swaps %d, collapses %d, smoothing %.3f s, swaps %.3f "
              "s, collapses %.3f s, worst elements %.4f s (%d sweeps), CPU %.3f s, valid %d\n",
              r.passes,
              r.nodesMoved,
              r.swaps,
              r.collapses,
              r.smoothingSeconds,
              r.swapSeconds,
              r.collapseSeconds,
              r.worstElementSeconds,
              r.worstElementSweeps,
              optCpu,
              allPositive(mesh.points, mesh.tets) ? 1 : 0);
}

} // namespace

int main(int argc, char** argv)
{
  TetOptimizationOptions options = testOptimizationOptions();
  if (argc > 1)
    options.passes = std::atoi(argv[1]);
  if (argc > 2)
    options.threads = std::atoi(argv[2]);
  if (const char* cutoff = std::getenv("AFM_SWAP_CUTOFF"))
    options.swapQualityCutoff = std::atof(cutoff);
  if (const char* gain = std::getenv("AFM_MIN_GAIN"))
    options.minMeanGain = std::atof(gain);
  if (const char* iterations = std::getenv("AFM_SMOOTHING_ITERATIONS"))
    options.smoothingIterations = std::atoi(iterations);
  if (const char* collapses = std::getenv("AFM_COLLAPSES"))
    options.collapses = std::atoi(collapses) != 0;
  if (const char* cutoff = std::getenv("AFM_COLLAPSE_CUTOFF"))
    options.collapseQualityCutoff = std::atof(cutoff);
  if (const char* sweeps = std::getenv("AFM_WORST_SWEEPS"))
    options.worstElementSweeps = std::atoi(sweeps);
  if (const char* cutoff = std::getenv("AFM_WORST_CUTOFF"))
    options.worstElementCutoff = std::atof(cutoff);
  if (const char* loss = std::getenv("AFM_WORST_SUM_LOSS"))
    options.worstElementSumLoss = std::atof(loss);
  const std::string filter = argc > 3 ? argv[3] : "";
  auto want = [&](const char* name) { return filter.empty() || filter == name; };
  if (want("icosphere"))
    run("icosphere(4)", icosphere(4), options);
  if (want("torus"))
    run("torus(2, 0.7, 48, 24)", torus(2.0, 0.7, 48, 24), options);
  if (want("boxWithHoles"))
    run("boxWithHoles(3)", boxWithHoles(3), options);
  if (want("subdividedCube"))
    run("subdividedCube(12)", subdividedCube(12), options);
  if (want("thinPlate"))
    run("thinPlate", thinPlate(), options);
  if (want("cubeWithPoorTriangles"))
    run("cubeWithPoorTriangles", cubeWithPoorTriangles(), options);
  return 0;
}
