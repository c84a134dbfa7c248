// Running OCCT work in a forked worker process, so that what OCCT does wrong on a malformed file
// (heap corruption, an abort, a loop that never ends inside one call) ends the worker, not the
// caller. The worker sends typed records back through a pipe as it goes; the caller receives
// them as they arrive and kills the worker when it runs past its time limits.
#ifndef afm_IsolatedWorker_h
#define afm_IsolatedWorker_h

#include <functional>
#include <string>

namespace afm
{
// What the worker writes to: records of one type byte and a payload, in order.
class WorkerChannel
{
public:
  explicit WorkerChannel(int fd)
    : Fd(fd)
  {
  }
  // Ends the worker (exit status 3) if the caller has gone.
  void put(char type, const std::string& payload);

private:
  int Fd;
};

struct WorkerLimits
{
  double totalSeconds = 0;         // the whole run; <= 0: no limit
  double stallSeconds = 0;         // the longest time without a record; <= 0: no limit
  std::function<bool()> cancelled; // polled a few times a second; true kills the worker
};

struct WorkerOutcome
{
  bool started = false;   // false: no worker was started (see notStartedReason)
  bool completed = false; // the worker returned from its work and exited normally
  bool timedOut = false;  // killed after totalSeconds
  bool stalled = false;   // killed after stallSeconds without a record
  bool cancelled = false; // killed because limits.cancelled() said so
  int signal = 0;         // the signal that ended the worker, if one did
  int exitStatus = -1;    // when it exited
  // When !started: why ("the pipe could not be made", "fork() failed", forkUnsafeReason()).
  std::string notStartedReason;
  // How the worker ended when it did not complete: "access violation (SIGSEGV)", "exit status 3".
  std::string endDescription() const;
};

// Why this process must not start a worker by fork(), or "" when it may. A rank of an MPI job
// of more than one process must not: fork() there is unsafe with the RDMA networks MPI uses on
// clusters (pages the network card writes into become copy-on-write, and the parent's data can
// be corrupted), so the launcher's environment (OMPI_COMM_WORLD_SIZE, PMI_SIZE, ...) decides.
// Threads alone do not forbid it: ParaView's processes all have some (MPI's and VTK's), the
// worker has only the forking thread, and it runs nothing but OCCT and the C library (whose
// malloc glibc keeps usable after fork). What keeps OCCT itself usable there is
// InProcessOCCTScope.
std::string forkUnsafeReason();

// Held while this process runs OCCT itself (instead of in a worker): runInWorker does not fork
// while another thread is inside such a scope, so a worker never starts with an OCCT lock held
// by a thread that does not exist in it. Scopes nest.
class InProcessOCCTScope
{
public:
  InProcessOCCTScope();
  ~InProcessOCCTScope();
  InProcessOCCTScope(const InProcessOCCTScope&) = delete;
  InProcessOCCTScope& operator=(const InProcessOCCTScope&) = delete;
};

// Unless forkUnsafeReason() says no, forks; the child runs `work` with its standard output sent to
// /dev/null, the default crash handlers, and SIGKILL when the caller dies, then exits. The caller's
// `onRecord` receives each record, in order, as it arrives. Returns when the child has exited or
// has been killed; if `onRecord` throws, the child is killed and the exception rethrown.
WorkerOutcome runInWorker(const std::function<void(WorkerChannel&)>& work,
                          const std::function<void(char type, std::string& payload)>& onRecord,
                          const WorkerLimits& limits);

// "access violation (SIGSEGV)", "abort (SIGABRT, ...)", "signal 7".
std::string signalName(int sig);
}

#endif
