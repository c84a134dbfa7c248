// Where the reader may fork its worker process (Readers/OCCT/IsolatedWorker.h): not in a rank of
// a multi-process MPI job (the load then runs here, its crashes still caught), and never while
// another thread of this process runs OCCT itself.
#include "OCCT/BRepModel.h"
#include "OCCT/IsolatedWorker.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <string>
#include <thread>

namespace
{
const std::string Cube = std::string(AFM_DATA_DIR) + "/cube.igs";
const std::string SegvInRead =
  std::string(AFM_FUZZ_REGRESSIONS) + "/segv-in-iges-read-bspline-init.igs";

// Sets an environment variable for the scope, as an MPI launcher would for each rank.
class ScopedEnvironment
{
public:
  ScopedEnvironment(const char* name, const char* value)
    : Name(name)
  {
    setenv(name, value, 1);
  }
  ~ScopedEnvironment() { unsetenv(Name); }

private:
  const char* Name;
};
}

TEST(WorkerForkSafety, AProcessOutsideMPIOrAloneInItMayFork)
{
  EXPECT_EQ(afm::forkUnsafeReason(), "");
  // ParaView's processes are MPI singletons: one process, the launcher's variables say 1.
  const ScopedEnvironment singleton("OMPI_COMM_WORLD_SIZE", "1");
  EXPECT_EQ(afm::forkUnsafeReason(), "");
  int records = 0;
  const afm::WorkerOutcome outcome =
    afm::runInWorker([](afm::WorkerChannel& channel) { channel.put('x', "y"); },
                     [&](char, std::string&) { ++records; },
                     {});
  EXPECT_TRUE(outcome.started);
  EXPECT_TRUE(outcome.completed);
  EXPECT_EQ(records, 1);
}

TEST(WorkerForkSafety, NoWorkerInARankOfAMultiProcessMPIJob)
{
  for (const char* variable : { "OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "MPI_LOCALNRANKS" })
  {
    const ScopedEnvironment rank(variable, "4");
    const std::string reason = afm::forkUnsafeReason();
    EXPECT_NE(reason.find("MPI job of 4 processes"), std::string::npos) << reason;
    EXPECT_NE(reason.find(variable), std::string::npos) << reason;
    int records = 0;
    const afm::WorkerOutcome outcome =
      afm::runInWorker([](afm::WorkerChannel& channel) { channel.put('x', "y"); },
                       [&](char, std::string&) { ++records; },
                       {});
    EXPECT_FALSE(outcome.started);
    EXPECT_EQ(outcome.notStartedReason, reason);
    EXPECT_EQ(records, 0);
  }
}

TEST(WorkerForkSafety, InAnMPIRankTheLoadRunsHereWithItsCrashesCaught)
{
  afm::BRepLoadOptions options; // isolate = true
  const afm::BRepLoadResult isolated = afm::loadBRepFile(Cube, options);
  ASSERT_TRUE(isolated.ok) << isolated.error;

  const ScopedEnvironment rank("OMPI_COMM_WORLD_SIZE", "2");
  const afm::BRepLoadResult here = afm::loadBRepFile(Cube, options);
  ASSERT_TRUE(here.ok) << here.error;
  EXPECT_EQ(here.summary.solids, isolated.summary.solids);
  EXPECT_EQ(here.summary.faces, isolated.summary.faces);
  EXPECT_DOUBLE_EQ(here.summary.volume, isolated.summary.volume);
  EXPECT_EQ(here.shapeText, isolated.shapeText);

  const afm::BRepLoadResult crashed = afm::loadBRepFile(SegvInRead, options);
  EXPECT_FALSE(crashed.ok);
  EXPECT_NE(crashed.error.find(SegvInRead + ": OCCT crashed while reading"), std::string::npos)
    << crashed.error;
}

TEST(WorkerForkSafety, WorkersStartWhileAnotherThreadLoadsHere)
{
  std::atomic<bool> done{ false };
  std::atomic<int> hereLoads{ 0 }, hereFailures{ 0 };
  std::thread other(
    [&]
    {
      afm::BRepLoadOptions here;
      here.isolate = false;
      while (!done || hereLoads == 0)
      {
        if (!afm::loadBRepFile(Cube, here).ok)
          ++hereFailures;
        ++hereLoads;
      }
    });
  afm::BRepLoadOptions isolated;
  isolated.timeBudgetSeconds = 60; // a worker stuck on a lock would end the test here
  for (int i = 0; i < 8; ++i)
  {
    const afm::BRepLoadResult r = afm::loadBRepFile(Cube, isolated);
    EXPECT_TRUE(r.ok) << r.error;
  }
  done = true;
  other.join();
  EXPECT_GT(hereLoads.load(), 0);
  EXPECT_EQ(hereFailures.load(), 0);
}
