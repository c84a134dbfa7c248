// OCCT can crash (access violation) or run for a very long time inside its own code on
// malformed input. These helpers run one stage of work (reading, sewing, healing, ...) so that a
// crash inside it becomes a C++ exception naming the stage, and give the long stages a deadline.
#ifndef afm_OCCTGuard_h
#define afm_OCCTGuard_h

#include <Message_ProgressIndicator.hxx>
#include <Message_ProgressRange.hxx>

#include <chrono>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace afm
{
// What went wrong in a stage: "OCCT crashed while healing: SIGSEGV ..." or
// "timed out after 300 s while sewing".
class OCCTStageError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

// Runs `work` as the named stage. A signal raised inside it (access violation, bus error,
// illegal instruction, integer division by zero, bad system call) is turned by OCCT's handlers
// into an exception; that, any other OCCT exception and any std::exception is rethrown as an
// OCCTStageError naming the stage. Nested stages keep the innermost stage's error.
//
// OCCT's handlers are active only in the calling thread and only while `work` runs; signals in
// other threads, and all signals outside a stage, go to the handlers the process had before
// (ParaView's, a sanitizer's or the system default). Floating-point traps are left as they are.
void runOCCTStage(const char* stage, const std::function<void()>& work);

// Called with the stage's name whenever the calling thread enters a stage, and with the outer
// stage's name when a nested stage ends (for a worker process to say where it is).
void setOCCTStageListener(std::function<void(const char*)> listener);

// A wall-clock budget shared by the stages of one load. Ranges made by it stop OCCT algorithms
// that report progress (sewing, healing, Boolean operations, transfer) once the budget is spent.
class OCCTDeadline
{
public:
  explicit OCCTDeadline(double seconds); // seconds <= 0: no deadline
  OCCTDeadline(const OCCTDeadline&) = delete;
  OCCTDeadline& operator=(const OCCTDeadline&) = delete;
  bool expired() const;
  double secondsLeft() const; // 0 when expired or when there is no deadline
  double seconds() const { return Seconds; }
  // A fresh progress range whose UserBreak() becomes true at the deadline; valid while this
  // object lives.
  Message_ProgressRange range();
  // Throws OCCTStageError("timed out after N s while <stage>") if the deadline has passed.
  void check(const char* stage) const;

private:
  double Seconds;
  std::chrono::steady_clock::time_point End;
  std::vector<Handle(Message_ProgressIndicator)> Indicators;
};
}

#endif
