#include "OCCTGuard.h"

#include <Message_ProgressScope.hxx>
#include <OSD.hxx>
#include <OSD_Signal.hxx>
#include <Standard_ErrorHandler.hxx>
#include <Standard_Failure.hxx>

#include <algorithm>
#include <atomic>
#include <cfenv>
#include <cmath>
#include <csignal>
#include <memory>
#include <mutex>
#include <new>
#include <pthread.h>
#include <sstream>

#ifndef OCC_CONVERT_SIGNALS
#error "OCCTGuard.cxx needs OCC_CONVERT_SIGNALS (OCC_CATCH_SIGNALS is empty without it)"
#endif

// Why OCCT's handlers are not simply left installed: OSD::SetSignal() replaces the process-wide
// handlers of SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGSYS and also SIGHUP, SIGINT and SIGQUIT. In a
// ParaView process that would, for the rest of the session, turn every crash anywhere (Qt, VTK,
// the render thread) into "*** Abort *** ... exit(1)" instead of ParaView's crash handling or a
// core dump, and make Ctrl-C in pvpython only set an OCCT flag. So OSD::SetSignal(Standard_False)
// is called once, only to learn OCCT's handlers, and the previous handlers are put back at once.
// While a stage runs, a small dispatcher is installed for the crash signals only: it hands a
// signal to OCCT's handler (which jumps to the stage's OCC_CATCH_SIGNALS) when it comes from a
// thread inside a stage, and to the previous handler otherwise; when the last stage ends the
// previous handlers are restored. Standard_False: no floating-point traps (VTK and Qt compute
// with infinities and NaNs); the thread's FP exception mask is restored after the call.
//
// What a caught crash leaves behind: OCCT jumps out of the faulting code with longjmp, so objects
// on the abandoned frames are not destroyed (memory leaks) and OCCT state they were changing may
// be inconsistent. The caller gets an error instead of losing the session, which is the point.

namespace afm
{
namespace
{
constexpr int CrashSignals[] = { SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGSYS };
constexpr int OCCTSignals[] = { SIGFPE, SIGHUP, SIGINT, SIGQUIT, SIGILL, SIGBUS, SIGSYS, SIGSEGV };

struct sigaction OCCTAction[NSIG];     // OCCT's handlers, learnt once
struct sigaction PreviousAction[NSIG]; // the process's handlers while stages run

std::mutex GuardMutex;
int ActiveGuards = 0; // stages running in all threads (GuardMutex)

// Threads inside a stage. Read from the signal handler, hence plain atomics, no allocation.
constexpr int MaxGuardedThreads = 64;
std::atomic<pthread_t> GuardedThreads[MaxGuardedThreads];
std::atomic<bool> GuardedSlotUsed[MaxGuardedThreads];
std::atomic<unsigned> GuardedSignals[MaxGuardedThreads]; // signals handed to OCCT per slot

thread_local int ThreadDepth = 0;
thread_local int ThreadSlot = -1;
thread_local bool ThreadOwnsAltStack = false;
constexpr size_t AltStackSize = 256 * 1024;
thread_local std::unique_ptr<char[]> ThreadAltStack;

// The slot of the calling thread if it is inside a stage, else -1.
int guardedSlot()
{
  const pthread_t self = pthread_self();
  for (int i = 0; i < MaxGuardedThreads; ++i)
  {
    if (GuardedSlotUsed[i].load() && pthread_equal(GuardedThreads[i].load(), self))
    {
      return i;
    }
  }
  return -1;
}

void callAction(const struct sigaction& action, int sig, siginfo_t* info, void* context)
{
  if ((action.sa_flags & SA_SIGINFO) != 0)
  {
    if (action.sa_sigaction != nullptr)
    {
      action.sa_sigaction(sig, info, context);
    }
    return;
  }
  if (action.sa_handler == SIG_IGN)
  {
    return;
  }
  if (action.sa_handler == SIG_DFL)
  {
    // Back to the default action: a fault re-executes the instruction and now terminates the
    // process as it would have without us; a signal sent by kill() is raised again.
    signal(sig, SIG_DFL);
    if (info == nullptr || info->si_code <= 0)
    {
      raise(sig);
    }
    return;
  }
  action.sa_handler(sig);
}

void dispatch(int sig, siginfo_t* info, void* context)
{
  const int slot = guardedSlot();
  if (slot >= 0)
  {
    ++GuardedSignals[slot];
    // OCCT's handler longjmps to the stage and does not restore the signal mask.
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, sig);
    pthread_sigmask(SIG_UNBLOCK, &set, nullptr);
    callAction(OCCTAction[sig], sig, info, context);
    return;
  }
  callAction(PreviousAction[sig], sig, info, context);
}

void learnOCCTHandlers()
{
  static std::once_flag once;
  std::call_once(once,
                 []
                 {
                   struct sigaction before[sizeof(OCCTSignals) / sizeof(int)];
                   for (size_t i = 0; i < sizeof(OCCTSignals) / sizeof(int); ++i)
                   {
                     sigaction(OCCTSignals[i], nullptr, &before[i]);
                   }
                   const int traps = fegetexcept();
                   OSD::SetSignal(Standard_False);
                   for (size_t i = 0; i < sizeof(OCCTSignals) / sizeof(int); ++i)
                   {
                     sigaction(OCCTSignals[i], nullptr, &OCCTAction[OCCTSignals[i]]);
                     sigaction(OCCTSignals[i], &before[i], nullptr);
                   }
                   if (traps != 0)
                   {
                     feenableexcept(traps);
                   }
                 });
}

// While alive, crash signals of this thread go to OCCT's handlers.
class ScopedSignalGuard
{
public:
  ScopedSignalGuard()
  {
    learnOCCTHandlers();
    if (ThreadDepth++ > 0)
    {
      return;
    }
    // A stack overflow (deep recursion on a cyclic file) can only be handled on another stack.
    stack_t current;
    if (sigaltstack(nullptr, &current) == 0 && (current.ss_flags & SS_DISABLE) != 0)
    {
      if (!ThreadAltStack)
      {
        ThreadAltStack.reset(new char[AltStackSize]);
      }
      stack_t alt{};
      alt.ss_sp = ThreadAltStack.get();
      alt.ss_size = AltStackSize;
      ThreadOwnsAltStack = sigaltstack(&alt, nullptr) == 0;
    }
    std::lock_guard<std::mutex> lock(GuardMutex);
    for (int i = 0; i < MaxGuardedThreads; ++i)
    {
      if (!GuardedSlotUsed[i].load())
      {
        GuardedThreads[i].store(pthread_self());
        GuardedSlotUsed[i].store(true);
        ThreadSlot = i;
        break;
      }
    }
    if (ActiveGuards++ == 0)
    {
      struct sigaction action
      {
      };
      sigemptyset(&action.sa_mask);
      action.sa_flags = SA_SIGINFO | SA_ONSTACK;
      action.sa_sigaction = dispatch;
      for (const int sig : CrashSignals)
      {
        sigaction(sig, &action, &PreviousAction[sig]);
      }
    }
  }

  ~ScopedSignalGuard()
  {
    if (--ThreadDepth > 0)
    {
      return;
    }
    {
      std::lock_guard<std::mutex> lock(GuardMutex);
      if (ThreadSlot >= 0)
      {
        GuardedSlotUsed[ThreadSlot].store(false);
        ThreadSlot = -1;
      }
      if (--ActiveGuards == 0)
      {
        for (const int sig : CrashSignals)
        {
          sigaction(sig, &PreviousAction[sig], nullptr);
        }
      }
    }
    if (ThreadOwnsAltStack)
    {
      stack_t off{};
      off.ss_flags = SS_DISABLE;
      sigaltstack(&off, nullptr);
      ThreadOwnsAltStack = false;
    }
  }

  ScopedSignalGuard(const ScopedSignalGuard&) = delete;
  ScopedSignalGuard& operator=(const ScopedSignalGuard&) = delete;
};

// The guarded call proper: OCC_CATCH_SIGNALS sets the jump target in this frame.
void runCatchingSignals(const std::function<void()>& work)
{
  OCC_CATCH_SIGNALS
  work();
}

class DeadlineIndicator : public Message_ProgressIndicator
{
public:
  explicit DeadlineIndicator(const OCCTDeadline& deadline)
    : Deadline(deadline)
  {
  }
  Standard_Boolean UserBreak() override { return Deadline.expired(); }
  void Show(const Message_ProgressScope&, const Standard_Boolean) override {}

private:
  const OCCTDeadline& Deadline;
};

thread_local std::function<void(const char*)> StageListener;
thread_local const char* CurrentStage = nullptr;

// Tells the listener which stage the thread is in, for the lifetime of one stage.
class ScopedStage
{
public:
  explicit ScopedStage(const char* stage)
    : Outer(CurrentStage)
  {
    CurrentStage = stage;
    if (StageListener)
      StageListener(stage);
  }
  ~ScopedStage()
  {
    CurrentStage = Outer;
    if (StageListener && Outer != nullptr)
      StageListener(Outer);
  }
  ScopedStage(const ScopedStage&) = delete;
  ScopedStage& operator=(const ScopedStage&) = delete;

private:
  const char* Outer;
};
}

void setOCCTStageListener(std::function<void(const char*)> listener)
{
  StageListener = std::move(listener);
}

void runOCCTStage(const char* stage, const std::function<void()>& work)
{
  ScopedStage scopedStage(stage);
  ScopedSignalGuard guard;
  const unsigned signalsBefore = ThreadSlot >= 0 ? GuardedSignals[ThreadSlot].load() : 0;
  try
  {
    runCatchingSignals(work);
  }
  catch (const OCCTStageError&)
  {
    throw;
  }
  catch (const Standard_Failure& failure)
  {
    // A SIGFPE arrives as Standard_NumericError, so count the signals too.
    const bool crashed = failure.IsKind(STANDARD_TYPE(OSD_Signal)) ||
                         (ThreadSlot >= 0 && GuardedSignals[ThreadSlot].load() != signalsBefore);
    const char* message = failure.GetMessageString();
    std::ostringstream out;
    out << (crashed ? "OCCT crashed while " : "OCCT failed while ") << stage << ": "
        << failure.DynamicType()->Name();
    if (message != nullptr && *message != '\0')
    {
      out << ": " << message;
    }
    throw OCCTStageError(out.str());
  }
  catch (const std::bad_alloc&)
  {
    throw OCCTStageError(std::string("ran out of memory while ") + stage);
  }
  catch (const std::exception& e)
  {
    throw OCCTStageError(std::string("failed while ") + stage + ": " + e.what());
  }
}

OCCTDeadline::OCCTDeadline(double seconds)
  : Seconds(seconds)
  , End(std::chrono::steady_clock::now() +
        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(seconds > 0 ? seconds : 0)))
{
}

bool OCCTDeadline::expired() const
{
  return Seconds > 0 && std::chrono::steady_clock::now() >= End;
}

double OCCTDeadline::secondsLeft() const
{
  if (Seconds <= 0)
    return 0;
  return std::max(0.0,
                  std::chrono::duration<double>(End - std::chrono::steady_clock::now()).count());
}

Message_ProgressRange OCCTDeadline::range()
{
  Handle(Message_ProgressIndicator) indicator = new DeadlineIndicator(*this);
  Indicators.push_back(indicator);
  return indicator->Start();
}

void OCCTDeadline::check(const char* stage) const
{
  if (expired())
  {
    std::ostringstream out;
    out << "timed out after " << Seconds << " s while " << stage;
    throw OCCTStageError(out.str());
  }
}
}
