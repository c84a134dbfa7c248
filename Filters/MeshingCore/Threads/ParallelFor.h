// The core's one way of running work on threads, and of choosing how many. Results must not
// depend on how a range is split: every caller's items are independent. The VTK layer may back
// parallelFor with vtkSMPTools (setParallelBackend); the default splits the range into equal
// chunks on std::threads, the calling thread taking the first.
#pragma once

#include <cstddef>
#include <functional>

namespace afm
{

// body(begin, end) handles items [begin, end).
using RangeBody = std::function<void(std::size_t begin, std::size_t end)>;
// Runs body over [0, n) on at most `threads` threads (>= 1), returning when all is done.
using ParallelBackend = std::function<void(std::size_t n, int threads, const RangeBody& body)>;

// Threads to use for a request: `requested` when > 0, else one per core (at least 1).
int resolveThreadCount(int requested);

// Runs body over [0, n) on up to `threads` threads, fewer when there are fewer than
// `minItemsPerThread` items per thread (starting threads costs more than small chunks gain).
// An exception thrown by body on any thread (std::bad_alloc) is rethrown here once every range
// is done; a thread that cannot be started leaves its range to the calling thread.
void parallelFor(std::size_t n, int threads, std::size_t minItemsPerThread, const RangeBody& body);

// Runs item(i) for every i in [0, n) on up to `threads` threads, each taking the next item when
// done with its last: for a few items of very unequal cost (faces, boxes). Items run in no fixed
// order, so item(i) writes only what belongs to i. Once `stop` (when given; asked before each
// item) returns true, no further item starts.
void parallelForEachItem(std::size_t n,
                         int threads,
                         const std::function<void(std::size_t)>& item,
                         const std::function<bool()>& stop = {});

// Replaces the default backend (an empty function restores it). Not thread-safe: set it before
// meshing starts.
void setParallelBackend(ParallelBackend backend);

} // namespace afm
