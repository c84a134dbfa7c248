#include "ParallelSolidMesher.h"

#include "ParallelFor.h"
#include "TetMeshOptimizer.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <new>
#include <numeric>
#include <thread>

namespace afm
{
namespace
{
double secondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void meshOne(size_t index,
             const SurfaceTriangulation& surface,
             const SolidMeshingOptions& options,
             std::atomic<double>& progress,
             const std::atomic<bool>& stop,
             std::atomic<bool>& allocationFailed,
             int optimizerThreads,
             MeshedSolid& out)
{
  TetrahedralizeOptions af;
  af.elementSize = options.elementSize;
  af.growthRate = options.growthRate;
  af.sizeField = options.sizeField;
  af.sizeFieldSamples = options.sizeFieldSamples;
  af.threads = optimizerThreads; // the spare threads (the mesh does not depend on them)
  // The advancing front takes the larger share of a solid's time; optimization the rest.
  const double frontShare = options.optimize ? 0.7 : 1.0;
  af.progress = [&progress, frontShare](double f) { progress.store(frontShare * f); };
  af.abortRequested = [&stop]() { return stop.load(); };
  if (options.message)
  {
    af.verbosity = options.verbosity;
    af.message = [&options, index](int level, const std::string& text)
    { options.message(index, level, text); };
  }
  try
  {
    const auto start = std::chrono::steady_clock::now();
    out.result = tetrahedralize(surface, af);
    out.frontSeconds = secondsSince(start);
    if (options.optimize && out.result.status == TetrahedralizeResult::Status::Success &&
        !stop.load())
    {
      // Surface nodes stay where they are: the mesh keeps conforming to the input surface.
      out.pointsBefore = out.result.points;
      std::vector<bool> fixed(out.result.points.size(), false);
      std::fill(fixed.begin(), fixed.begin() + static_cast<long>(surface.points.size()), true);
      out.origin.resize(out.result.tets.size());
      std::iota(out.origin.begin(), out.origin.end(), 0);
      TetOptimizationOptions optimization;
      optimization.passes = options.optimizationPasses;
      optimization.threads = optimizerThreads;
      optimization.abortRequested = [&stop]() { return stop.load(); };
      optimization.progress = [&progress, frontShare](double f)
      { progress.store(frontShare + (1 - frontShare) * f); };
      const auto optimizationStart = std::chrono::steady_clock::now();
      const TetOptimizationReport report =
        optimizeTetMesh(out.result.points, out.result.tets, out.origin, fixed, optimization);
      // The optimizer may remove (and insert) nodes: pointsBefore follows the output numbering,
      // NaN for an inserted node (it compares unequal to any position, so it counts as moved).
      std::vector<Eigen::Vector3d> before(out.result.points.size(),
                                          Eigen::Vector3d::Constant(std::nan("")));
      for (std::size_t i = 0; i < before.size(); ++i)
      {
        const int from = report.nodeOrigin[i];
        if (from >= 0)
        {
          before[i] = out.pointsBefore[static_cast<std::size_t>(from)];
        }
      }
      out.pointsBefore.swap(before);
      out.nodeOrigin = report.nodeOrigin;
      out.optimizationSeconds = secondsSince(optimizationStart);
      out.optimized = true;
    }
  }
  catch (const std::bad_alloc&)
  {
    out = MeshedSolid();
    out.result.status = TetrahedralizeResult::Status::Failed;
    out.result.message = "out of memory";
    allocationFailed.store(true);
  }
  progress.store(1.0);
}
}

SolidMeshingRun meshSolids(const std::vector<const SurfaceTriangulation*>& surfaces,
                           const SolidMeshingOptions& options)
{
  SolidMeshingRun run;
  run.solids.resize(surfaces.size());
  const size_t n = surfaces.size();
  if (n == 0)
  {
    return run;
  }
  const size_t allThreads = static_cast<size_t>(resolveThreadCount(options.threads));
  const size_t threads = std::min(n, allThreads);
  // Fewer solids than threads: the front and the optimizer of each use the spare ones (same
  // result).
  const int optimizerThreads = static_cast<int>(std::max<size_t>(1, allThreads / threads));

  // Progress weighs each solid by its number of surface triangles.
  std::vector<double> weight(n);
  double total = 0;
  for (size_t i = 0; i < n; ++i)
  {
    weight[i] = static_cast<double>(std::max<size_t>(1, surfaces[i]->triangles.size()));
    total += weight[i];
  }
  std::unique_ptr<std::atomic<double>[]> progress(new std::atomic<double>[n]);
  for (size_t i = 0; i < n; ++i)
  {
    progress[i].store(0.0);
  }

  std::atomic<bool> stop{ false }, allocationFailed{ false };
  std::atomic<size_t> next{ 0 };
  std::mutex mutex;
  std::condition_variable done;
  size_t running = threads;
  std::vector<std::thread> pool;
  for (size_t t = 0; t < threads; ++t)
  {
    pool.emplace_back(
      [&]()
      {
        for (size_t i = next++; i < n; i = next++)
        {
          meshOne(i,
                  *surfaces[i],
                  options,
                  progress[i],
                  stop,
                  allocationFailed,
                  optimizerThreads,
                  run.solids[i]);
          if (allocationFailed)
          {
            stop = true;
          }
        }
        std::lock_guard<std::mutex> lock(mutex);
        --running;
        done.notify_one();
      });
  }

  const double memoryTotal = options.memoryTotalBytes;
  const double memoryReserve = options.memoryReserveBytes;
  std::unique_lock<std::mutex> lock(mutex);
  while (running > 0)
  {
    done.wait_for(lock, std::chrono::milliseconds(50));
    lock.unlock();
    if (options.progress)
    {
      double sum = 0;
      for (size_t i = 0; i < n; ++i)
      {
        sum += weight[i] * progress[i].load();
      }
      options.progress(sum / total);
    }
    if (!stop && options.abortRequested && options.abortRequested())
    {
      run.aborted = true;
      stop = true;
    }
    const double available = options.availableMemoryBytes ? options.availableMemoryBytes() : -1.0;
    if (!stop && available >= 0 && available < memoryReserve)
    {
      const auto mb = [](double bytes) { return std::to_string(std::llround(bytes / 1048576)); };
      run.memoryError = "stopped because the machine is running out of memory (" + mb(available) +
                        " MB of " + mb(memoryTotal) + " MB free, below the reserve of " +
                        mb(memoryReserve) +
                        " MB); use a larger ElementSize or a machine with more memory";
      stop = true;
    }
    lock.lock();
  }
  lock.unlock();
  for (std::thread& t : pool)
  {
    t.join();
  }
  if (allocationFailed && run.memoryError.empty())
  {
    run.memoryError = "ran out of memory (an allocation failed); use a larger ElementSize or a "
                      "machine with more memory";
  }
  return run;
}
}
