#include "IsolatedWorker.h"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <mutex>

#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace afm
{
namespace
{
void putBytes(int fd, const void* data, size_t size)
{
  const char* p = static_cast<const char*>(data);
  while (size > 0)
  {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      _exit(3); // the caller has gone
    p += n;
    size -= static_cast<size_t>(n);
  }
}

std::recursive_mutex& inProcessOCCTMutex()
{
  static std::recursive_mutex mutex;
  return mutex;
}

using Clock = std::chrono::steady_clock;

Clock::time_point after(double seconds)
{
  return Clock::now() +
         std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

[[noreturn]] void runChild(int fd, const std::function<void(WorkerChannel&)>& work)
{
  // Die with the caller; keep the caller's signal handlers out of the worker's crashes.
  prctl(PR_SET_PDEATHSIG, SIGKILL);
  // OCCT's IGES parser prints with printf; the caller's console is not the worker's to use.
  const int devNull = ::open("/dev/null", O_WRONLY);
  if (devNull >= 0)
  {
    ::dup2(devNull, STDOUT_FILENO);
    ::close(devNull);
  }
  for (const int sig : { SIGSEGV, SIGBUS, SIGILL, SIGFPE, SIGABRT, SIGSYS })
    signal(sig, SIG_DFL);
  WorkerChannel channel(fd);
  work(channel);
  ::close(fd);
  _exit(0);
}
}

void WorkerChannel::put(char type, const std::string& payload)
{
  const uint64_t size = payload.size();
  putBytes(Fd, &type, 1);
  putBytes(Fd, &size, sizeof size);
  putBytes(Fd, payload.data(), payload.size());
}

std::string forkUnsafeReason()
{
  // The variables OpenMPI, MPICH/Intel MPI (Hydra, PMI) and MVAPICH launchers give each rank.
  for (const char* name :
       { "OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "MPI_LOCALNRANKS", "MV2_COMM_WORLD_SIZE" })
  {
    const char* value = std::getenv(name);
    if (value != nullptr && std::atoi(value) > 1)
      return std::string("this process is a rank of an MPI job of ") + value + " processes (" +
             name + "), where fork() is unsafe";
  }
  return std::string();
}

InProcessOCCTScope::InProcessOCCTScope()
{
  inProcessOCCTMutex().lock();
}

InProcessOCCTScope::~InProcessOCCTScope()
{
  inProcessOCCTMutex().unlock();
}

std::string WorkerOutcome::endDescription() const
{
  if (signal != 0)
    return signalName(signal);
  return "exit status " + std::to_string(exitStatus);
}

std::string signalName(int sig)
{
  switch (sig)
  {
    case SIGSEGV:
      return "access violation (SIGSEGV)";
    case SIGBUS:
      return "bus error (SIGBUS)";
    case SIGILL:
      return "illegal instruction (SIGILL)";
    case SIGFPE:
      return "arithmetic exception (SIGFPE)";
    case SIGABRT:
      return "abort (SIGABRT, e.g. heap corruption detected by the C library)";
    case SIGKILL:
      return "killed (SIGKILL, e.g. out of memory)";
    default:
      return std::string("signal ") + std::to_string(sig);
  }
}

WorkerOutcome runInWorker(const std::function<void(WorkerChannel&)>& work,
                          const std::function<void(char type, std::string& payload)>& onRecord,
                          const WorkerLimits& limits)
{
  WorkerOutcome outcome;
  outcome.notStartedReason = forkUnsafeReason();
  if (!outcome.notStartedReason.empty())
    return outcome;
  int fds[2];
  if (::pipe(fds) != 0)
  {
    outcome.notStartedReason = std::string("the pipe could not be made: ") + std::strerror(errno);
    return outcome;
  }
  // Buffered output would otherwise be written twice, once by the worker.
  std::fflush(nullptr);
  std::cout.flush();
  std::cerr.flush();
  // Not while another thread runs OCCT here (InProcessOCCTScope). The child's copy of the mutex
  // stays locked: it runs only its work, never such a scope.
  inProcessOCCTMutex().lock();
  const pid_t pid = ::fork();
  if (pid != 0)
    inProcessOCCTMutex().unlock();
  if (pid < 0)
  {
    outcome.notStartedReason = std::string("fork() failed: ") + std::strerror(errno);
    ::close(fds[0]);
    ::close(fds[1]);
    return outcome;
  }
  if (pid == 0)
  {
    ::close(fds[0]);
    runChild(fds[1], work);
  }
  ::close(fds[1]);
  outcome.started = true;
  const int fd = fds[0];

  const bool total = limits.totalSeconds > 0, stall = limits.stallSeconds > 0;
  const Clock::time_point end = after(total ? limits.totalSeconds : 0);
  Clock::time_point stallEnd = after(stall ? limits.stallSeconds : 0);
  std::string buffer;
  std::exception_ptr receiverError; // what onRecord threw: rethrown once the worker is gone
  char chunk[65536];
  while (true)
  {
    int waitMs = limits.cancelled ? 200 : -1;
    if (limits.cancelled && limits.cancelled())
    {
      outcome.cancelled = true;
      break;
    }
    if (total || stall)
    {
      const Clock::time_point now = Clock::now();
      if (total && now >= end)
      {
        outcome.timedOut = true;
        break;
      }
      if (stall && now >= stallEnd)
      {
        outcome.stalled = true;
        break;
      }
      const Clock::time_point next = total && stall ? std::min(end, stallEnd)
                                     : total        ? end
                                                    : stallEnd;
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(next - now).count();
      waitMs = static_cast<int>(std::clamp<long long>(left, 1, limits.cancelled ? 200 : 1000));
    }
    pollfd p{ fd, POLLIN, 0 };
    const int ready = ::poll(&p, 1, waitMs);
    if (ready < 0 && errno != EINTR)
      break;
    if (ready <= 0)
      continue;
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR)
      continue;
    if (n <= 0)
      break; // end of file: the worker finished or died
    buffer.append(chunk, static_cast<size_t>(n));
    // Hand over every complete record.
    size_t pos = 0;
    while (buffer.size() - pos >= 9)
    {
      uint64_t size = 0;
      std::memcpy(&size, buffer.data() + pos + 1, sizeof size);
      if (buffer.size() - pos - 9 < size)
        break;
      const char type = buffer[pos];
      std::string body = buffer.substr(pos + 9, size);
      pos += 9 + size;
      if (stall)
        stallEnd = after(limits.stallSeconds);
      try
      {
        onRecord(type, body);
      }
      catch (...)
      {
        receiverError = std::current_exception();
        break;
      }
    }
    buffer.erase(0, pos);
    if (receiverError)
      break;
  }
  if (outcome.timedOut || outcome.stalled || outcome.cancelled || receiverError)
    ::kill(pid, SIGKILL);
  ::close(fd);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR)
  {
  }
  if (WIFSIGNALED(status))
    outcome.signal = WTERMSIG(status);
  else if (WIFEXITED(status))
    outcome.exitStatus = WEXITSTATUS(status);
  outcome.completed = !outcome.timedOut && !outcome.stalled && !outcome.cancelled &&
                      WIFEXITED(status) && WEXITSTATUS(status) == 0;
  if (receiverError)
    std::rethrow_exception(receiverError);
  return outcome;
}
}
