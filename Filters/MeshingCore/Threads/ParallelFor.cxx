#include "ParallelFor.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace afm
{
namespace
{
// An exception in a worker (std::bad_alloc when memory runs out) would end the process: it is
// kept, the others finish, and the first one is rethrown on the calling thread. A thread that
// cannot be started (no memory for its stack) leaves its range to the calling thread.
void stdThreads(std::size_t n, int threads, const RangeBody& body)
{
  const std::size_t t = static_cast<std::size_t>(threads);
  std::exception_ptr failure;
  std::mutex failureMutex;
  auto guarded = [&](std::size_t begin, std::size_t end)
  {
    try
    {
      body(begin, end);
    }
    catch (...)
    {
      const std::lock_guard<std::mutex> lock(failureMutex);
      if (!failure)
        failure = std::current_exception();
    }
  };
  std::vector<std::thread> pool;
  std::size_t started = 1;
  try
  {
    pool.reserve(t - 1);
    for (; started < t; ++started)
      pool.emplace_back(guarded, n * started / t, n * (started + 1) / t);
  }
  catch (...)
  {
  }
  guarded(0, n / t);
  for (std::size_t k = started; k < t; ++k)
    guarded(n * k / t, n * (k + 1) / t);
  for (std::thread& thread : pool)
    thread.join();
  if (failure)
    std::rethrow_exception(failure);
}

ParallelBackend& backend()
{
  static ParallelBackend installed;
  return installed;
}
} // namespace

int resolveThreadCount(int requested)
{
  return requested > 0 ? requested
                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

void parallelFor(std::size_t n, int threads, std::size_t minItemsPerThread, const RangeBody& body)
{
  const std::size_t useful =
    std::max<std::size_t>(1, n / std::max<std::size_t>(1, minItemsPerThread));
  const int use =
    static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(std::max(1, threads)), useful));
  if (use <= 1 || n < 2)
  {
    body(0, n);
    return;
  }
  if (backend())
    backend()(n, use, body);
  else
    stdThreads(n, use, body);
}

void parallelForEachItem(std::size_t n,
                         int threads,
                         const std::function<void(std::size_t)>& item,
                         const std::function<bool()>& stop)
{
  std::atomic<std::size_t> next{ 0 };
  const std::size_t workers =
    std::min<std::size_t>(static_cast<std::size_t>(std::max(1, threads)), n);
  parallelFor(workers,
              static_cast<int>(workers),
              1,
              [&](std::size_t begin, std::size_t end)
              {
                for (std::size_t k = begin; k < end; ++k)
                  for (std::size_t i = next++; i < n && !(stop && stop()); i = next++)
                    item(i);
              });
}

void setParallelBackend(ParallelBackend b)
{
  backend() = std::move(b);
}

} // namespace afm
