// parallelFor: every item exactly once for any thread count; small ranges stay on the calling
// thread; an installed backend is the one used; items on demand and their stop; an exception
// on a worker thread reaches the caller.
#include "ParallelFor.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <new>
#include <thread>
#include <vector>

using namespace afm;

TEST(ParallelFor, EveryItemExactlyOnceForAnyThreadCount)
{
  for (const std::size_t n : { 0u, 1u, 7u, 1000u })
  {
    for (const int threads : { 1, 2, 3, 8 })
    {
      std::vector<std::atomic<int>> seen(n);
      parallelFor(n,
                  threads,
                  1,
                  [&](std::size_t begin, std::size_t end)
                  {
                    for (std::size_t i = begin; i < end; ++i)
                      ++seen[i];
                  });
      for (std::size_t i = 0; i < n; ++i)
        EXPECT_EQ(seen[i].load(), 1) << "n " << n << " threads " << threads << " item " << i;
    }
  }
}

TEST(ParallelFor, AnExceptionOnAWorkerReachesTheCaller)
{
  // std::bad_alloc where memory runs out on a worker must not end the process: the caller gets
  // it (the filters turn it into their out-of-memory error) once every other range has run.
  for (const int threads : { 2, 3 })
  {
    std::vector<std::atomic<int>> seen(300);
    bool thrown = false;
    try
    {
      parallelFor(seen.size(),
                  threads,
                  1,
                  [&](std::size_t begin, std::size_t end)
                  {
                    for (std::size_t i = begin; i < end; ++i)
                      ++seen[i];
                    if (begin > 0 && end == seen.size())
                      throw std::bad_alloc();
                  });
    }
    catch (const std::bad_alloc&)
    {
      thrown = true;
    }
    EXPECT_TRUE(thrown) << threads;
    for (std::size_t i = 0; i < seen.size(); ++i)
      EXPECT_EQ(seen[i].load(), 1) << "threads " << threads << " item " << i;
  }
}

TEST(ParallelFor, SmallRangesStayOnTheCallingThread)
{
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<int> elsewhere{ 0 };
  parallelFor(100,
              4,
              256,
              [&](std::size_t, std::size_t)
              {
                if (std::this_thread::get_id() != caller)
                  ++elsewhere;
              });
  EXPECT_EQ(elsewhere.load(), 0);
}

TEST(ParallelFor, AnInstalledBackendIsUsed)
{
  int calls = 0;
  setParallelBackend(
    [&calls](std::size_t n, int, const RangeBody& body)
    {
      ++calls;
      body(0, n);
    });
  std::size_t covered = 0;
  parallelFor(1000, 2, 1, [&](std::size_t begin, std::size_t end) { covered += end - begin; });
  setParallelBackend({});
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(covered, 1000u);
}

TEST(ParallelFor, ThreadCountZeroMeansOnePerCore)
{
  EXPECT_EQ(resolveThreadCount(3), 3);
  EXPECT_GE(resolveThreadCount(0), 1);
}

TEST(ParallelFor, EachItemExactlyOnceOnDemand)
{
  for (const std::size_t n : { 0u, 1u, 7u, 300u })
    for (const int threads : { 1, 2, 3, 8 })
    {
      std::vector<std::atomic<int>> seen(n);
      std::atomic<int> onOthers{ 0 };
      const std::thread::id caller = std::this_thread::get_id();
      parallelForEachItem(n,
                          threads,
                          [&](std::size_t i)
                          {
                            ++seen[i];
                            if (std::this_thread::get_id() != caller)
                              ++onOthers;
                            // Unequal costs: the first items are slow.
                            if (i < 2)
                              std::this_thread::sleep_for(std::chrono::milliseconds(20));
                          });
      for (std::size_t i = 0; i < n; ++i)
        EXPECT_EQ(seen[i].load(), 1) << "n " << n << " threads " << threads << " item " << i;
      if (threads == 1 || n < 2)
      {
        EXPECT_EQ(onOthers.load(), 0);
      }
      else if (n == 300)
      {
        EXPECT_GT(onOthers.load(), 0); // the others took items while the first slept
      }
    }
}

TEST(ParallelFor, NoItemStartsOnceStopped)
{
  for (const int threads : { 1, 2, 3 })
  {
    std::atomic<int> started{ 0 };
    std::atomic<bool> stop{ false };
    parallelForEachItem(
      1000,
      threads,
      [&](std::size_t)
      {
        if (++started >= 10)
          stop = true;
      },
      [&]() { return stop.load(); });
    // Each thread may have asked just before another stopped it.
    EXPECT_GE(started.load(), 10);
    EXPECT_LE(started.load(), 10 + threads - 1) << threads;
  }
}
