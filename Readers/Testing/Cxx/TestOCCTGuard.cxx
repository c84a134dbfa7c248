// The crash and time guards of the reader (Readers/OCCT/OCCTGuard.h): a crash inside a stage
// becomes an error naming the stage, the process's own signal handlers and FP traps are left as
// they were (also for crashes in other threads while a stage runs), deadlines stop the loader.
#include "OCCT/BRepModel.h"
#include "OCCT/OCCTGuard.h"

#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Writer.hxx>
#include <Message_ProgressScope.hxx>
#include <Standard_DomainError.hxx>

#include <gtest/gtest.h>

#include <atomic>
#include <cfenv>
#include <condition_variable>
#include <csetjmp>
#include <csignal>
#include <filesystem>
#include <mutex>
#include <thread>

namespace
{
std::atomic<int> ForeignSegv{ 0 };
thread_local sigjmp_buf* ForeignJump = nullptr;

void foreignHandler(int, siginfo_t*, void*)
{
  ++ForeignSegv;
  if (ForeignJump != nullptr)
    siglongjmp(*ForeignJump, 1);
  signal(SIGSEGV, SIG_DFL);
}

// Recurses until the stack overflows (n never gets back below zero).
int deepRecursion(int n)
{
  volatile char frame[4096];
  frame[0] = static_cast<char>(n);
  if (n < 0)
    return 0;
  return deepRecursion(n + 1) + frame[0];
}

void crash()
{
  volatile int* volatile pointer = nullptr;
  *pointer = 42;
}

std::string stageError(const char* stage, const std::function<void()>& work)
{
  try
  {
    afm::runOCCTStage(stage, work);
  }
  catch (const afm::OCCTStageError& e)
  {
    return e.what();
  }
  return "";
}

struct HandlerSnapshot
{
  struct sigaction segv, fpe, intr;
  HandlerSnapshot()
  {
    sigaction(SIGSEGV, nullptr, &segv);
    sigaction(SIGFPE, nullptr, &fpe);
    sigaction(SIGINT, nullptr, &intr);
  }
};

void installForeignHandler()
{
  struct sigaction action
  {
  };
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_SIGINFO;
  action.sa_sigaction = foreignHandler;
  sigaction(SIGSEGV, &action, nullptr);
}

std::string writeCylinder144()
{
  IGESControl_Controller::Init();
  IGESControl_Writer writer("MM", 0);
  writer.AddShape(BRepBuilderAPI_NurbsConvert(BRepPrimAPI_MakeCylinder(5, 10).Shape()).Shape());
  writer.ComputeModel();
  const std::string path =
    (std::filesystem::temp_directory_path() / "afm_guard_cyl144.igs").string();
  EXPECT_TRUE(writer.Write(path.c_str()));
  return path;
}
}

TEST(OCCTGuard, CrashInAStageBecomesAnErrorNamingTheStage)
{
  installForeignHandler();
  const HandlerSnapshot before;
  const int trapsBefore = fegetexcept();
  const std::string error = stageError("testing", crash);
  EXPECT_NE(error.find("OCCT crashed while testing"), std::string::npos) << error;
  EXPECT_NE(error.find("SIGSEGV"), std::string::npos) << error;
  const HandlerSnapshot after;
  EXPECT_EQ(after.segv.sa_sigaction, before.segv.sa_sigaction);
  EXPECT_EQ(after.fpe.sa_handler, before.fpe.sa_handler);
  EXPECT_EQ(after.intr.sa_handler, before.intr.sa_handler);
  EXPECT_EQ(fegetexcept(), trapsBefore);
  EXPECT_EQ(ForeignSegv.load(), 0);
}

TEST(OCCTGuard, ManyCrashesInARowAndIntegerDivisionByZero)
{
  for (int i = 0; i < 50; ++i)
  {
    ASSERT_NE(stageError("again", crash).find("crashed while again"), std::string::npos) << i;
  }
  const std::string error = stageError("dividing",
                                       []
                                       {
                                         volatile int zero = 0, seven = 7;
                                         volatile int x = seven / zero;
                                         (void)x;
                                       });
  EXPECT_NE(error.find("crashed while dividing"), std::string::npos) << error;
}

TEST(OCCTGuard, StackOverflowInAStageIsCaughtOnTheAlternateStack)
{
  for (int i = 0; i < 3; ++i)
  {
    const std::string error = stageError("recursing", [] { deepRecursion(0); });
    EXPECT_NE(error.find("OCCT crashed while recursing"), std::string::npos) << error;
  }
}

TEST(OCCTGuard, ExceptionsAndNestedStages)
{
  const std::string failed =
    stageError("checking", [] { throw Standard_DomainError("bad knots"); });
  EXPECT_NE(failed.find("OCCT failed while checking: Standard_DomainError: bad knots"),
            std::string::npos)
    << failed;
  const std::string std = stageError("parsing", [] { throw std::runtime_error("no digits"); });
  EXPECT_EQ(std, "failed while parsing: no digits");
  const std::string nested = stageError("outer", [] { afm::runOCCTStage("inner", crash); });
  EXPECT_NE(nested.find("crashed while inner"), std::string::npos) << nested;
}

TEST(OCCTGuard, CrashInAnotherThreadGoesToTheProcessHandler)
{
  installForeignHandler();
  ForeignSegv = 0;
  std::mutex mutex;
  std::condition_variable cv;
  bool inStage = false, otherDone = false;
  std::thread stageThread(
    [&]
    {
      afm::runOCCTStage("waiting",
                        [&]
                        {
                          std::unique_lock<std::mutex> lock(mutex);
                          inStage = true;
                          cv.notify_all();
                          cv.wait(lock, [&] { return otherDone; });
                        });
    });
  {
    std::unique_lock<std::mutex> lock(mutex);
    cv.wait(lock, [&] { return inStage; });
  }
  std::thread other(
    []
    {
      sigjmp_buf jump;
      ForeignJump = &jump;
      if (sigsetjmp(jump, 1) == 0)
        crash();
      ForeignJump = nullptr;
    });
  other.join();
  {
    std::lock_guard<std::mutex> lock(mutex);
    otherDone = true;
  }
  cv.notify_all();
  stageThread.join();
  EXPECT_EQ(ForeignSegv.load(), 1);
}

TEST(OCCTGuard, DeadlineBreaksProgressAndReportsTheStage)
{
  afm::OCCTDeadline deadline(0.001);
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_TRUE(deadline.expired());
  Message_ProgressScope scope(deadline.range(), "work", 1);
  EXPECT_TRUE(scope.UserBreak());
  try
  {
    deadline.check("sewing");
    ADD_FAILURE() << "no timeout";
  }
  catch (const afm::OCCTStageError& e)
  {
    EXPECT_STREQ(e.what(), "timed out after 0.001 s while sewing");
  }
  afm::OCCTDeadline none(0);
  EXPECT_FALSE(none.expired());
}

TEST(OCCTGuard, LoaderTimesOutWithTheStageInBothModes)
{
  const std::string path = writeCylinder144();
  for (const bool isolate : { true, false })
  {
    afm::BRepLoadOptions options;
    options.timeBudgetSeconds = 1e-6;
    options.isolate = isolate;
    const afm::BRepLoadResult r = afm::loadBRepFile(path, options);
    EXPECT_FALSE(r.ok) << isolate;
    EXPECT_NE(r.error.find(path + ": timed out after 1e-06 s while "), std::string::npos)
      << r.error;
  }
}

TEST(OCCTGuard, FuzzerFoundCrashInReadFileIsCaughtInBothModes)
{
  const std::string path =
    std::string(AFM_FUZZ_REGRESSIONS) + "/segv-in-iges-read-bspline-init.igs";
  for (const bool isolate : { true, false })
  {
    afm::BRepLoadOptions options;
    options.isolate = isolate;
    const afm::BRepLoadResult r = afm::loadBRepFile(path, options);
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.error.find(path + ": OCCT crashed while reading"), std::string::npos) << r.error;
  }
}
