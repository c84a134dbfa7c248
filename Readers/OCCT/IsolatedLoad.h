// Loading a CAD file in a forked worker process (IsolatedWorker.h): the worker runs the load and
// sends its stages, progress and result (the shape as BRep text) back as records; the caller
// rebuilds the result, or one that says how the worker ended.
#ifndef afm_IsolatedLoad_h
#define afm_IsolatedLoad_h

#include "BRepModel.h"

#include <functional>
#include <string>

namespace afm
{
// The load itself, run inside the worker.
using BRepLoader = std::function<BRepLoadResult(const std::string&, const BRepLoadOptions&)>;

// Runs `load` in a worker. False (and `result` left alone) when no worker could be started (a
// failed fork, or a process where forking is not safe: see forkUnsafeReason), so that the caller
// loads in its own process instead. The errors do not name the file yet.
bool loadInWorker(const std::string& fileName,
                  const BRepLoadOptions& options,
                  const BRepLoader& load,
                  BRepLoadResult& result);
}

#endif
