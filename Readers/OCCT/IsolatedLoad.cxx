#include "IsolatedLoad.h"

#include "IsolatedWorker.h"
#include "OCCTGuard.h"
#include "ShapeText.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace afm
{
namespace
{
// The worker process sends its progress, stages and result as records (IsolatedWorker.h).
void putField(std::string& out, const std::string& field)
{
  out += std::to_string(field.size());
  out += ':';
  out += field;
}

std::string exactText(double value)
{
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%a", value);
  return buffer;
}

std::string encodeResult(const BRepLoadResult& r, const std::string& text)
{
  std::string out;
  putField(out, r.ok ? "1" : "0");
  putField(out, r.error);
  putField(out, std::to_string(r.warnings.size()));
  for (const auto& w : r.warnings)
    putField(out, w);
  const BRepSummary& s = r.summary;
  for (const int n : { s.solids, s.shells, s.closedShells, s.faces, s.edges, s.freeEdges })
    putField(out, std::to_string(n));
  putField(out, exactText(s.volume));
  for (const double b : s.bounds)
    putField(out, exactText(b));
  putField(out, s.unit);
  putField(out, s.fileUnit);
  putField(out, exactText(s.sewingToleranceUsed));
  putField(out, text);
  return out;
}

class FieldReader
{
public:
  explicit FieldReader(const std::string& data)
    : Data(data)
  {
  }
  std::string next()
  {
    const size_t colon = Data.find(':', Pos);
    if (colon == std::string::npos)
      throw std::runtime_error("the worker's result is cut short");
    const size_t size = std::stoul(Data.substr(Pos, colon - Pos));
    if (colon + 1 + size > Data.size())
      throw std::runtime_error("the worker's result is cut short");
    std::string field = Data.substr(colon + 1, size);
    Pos = colon + 1 + size;
    return field;
  }
  int integer() { return std::stoi(next()); }
  double real() { return std::strtod(next().c_str(), nullptr); }

private:
  const std::string& Data;
  size_t Pos = 0;
};

void loadInWorkerProcess(WorkerChannel& channel,
                         const std::string& fileName,
                         const BRepLoadOptions& options,
                         const BRepLoader& load)
{
  setOCCTStageListener([&channel](const char* stage) { channel.put('S', stage); });
  BRepLoadOptions here = options;
  here.progress = [&channel](double f) { channel.put('P', exactText(f)); };
  BRepLoadResult result = load(fileName, here);
  std::string text, error;
  if (result.ok && !shapeToText(result.shape, text, error))
  {
    result.ok = false;
    result.error = error;
  }
  channel.put('R', encodeResult(result, text));
}
}

// A worker started, so `result` says how the load went.
bool loadInWorker(const std::string& fileName,
                  const BRepLoadOptions& options,
                  const BRepLoader& load,
                  BRepLoadResult& result)
{
  std::string stage = "starting", payload;
  bool haveResult = false;
  WorkerLimits limits;
  // The worker stops its interruptible stages itself at the budget; this is for the others.
  if (options.timeBudgetSeconds > 0)
    limits.totalSeconds = options.timeBudgetSeconds + 30;
  const WorkerOutcome outcome = runInWorker(
    [&](WorkerChannel& channel) { loadInWorkerProcess(channel, fileName, options, load); },
    [&](char type, std::string& body)
    {
      if (type == 'S')
        stage = body;
      else if (type == 'P' && options.progress)
        options.progress(std::strtod(body.c_str(), nullptr));
      else if (type == 'R')
      {
        payload = std::move(body);
        haveResult = true;
      }
    },
    limits);
  if (!outcome.started)
    return false;

  result = BRepLoadResult();
  if (outcome.timedOut)
  {
    std::ostringstream out;
    out << "timed out after " << options.timeBudgetSeconds << " s while " << stage
        << " (the worker process was stopped)";
    result.error = out.str();
    return true;
  }
  if (!haveResult)
  {
    if (outcome.signal != 0)
      result.error = "OCCT crashed while " + stage + ": " + signalName(outcome.signal) +
                     " in the reader's worker process";
    else
      result.error = "the reader's worker process stopped while " + stage + " (" +
                     outcome.endDescription() + ")";
    return true;
  }
  try
  {
    FieldReader in(payload);
    result.ok = in.integer() == 1;
    result.error = in.next();
    const int warnings = in.integer();
    for (int i = 0; i < warnings; ++i)
      result.warnings.push_back(in.next());
    BRepSummary& s = result.summary;
    for (int* n : { &s.solids, &s.shells, &s.closedShells, &s.faces, &s.edges, &s.freeEdges })
      *n = in.integer();
    s.volume = in.real();
    for (double& b : s.bounds)
      b = in.real();
    s.unit = in.next();
    s.fileUnit = in.next();
    s.sewingToleranceUsed = in.real();
    result.shapeText = in.next();
    if (result.ok)
    {
      std::string error;
      if (!shapeFromText(result.shapeText, result.shape, error))
      {
        result.ok = false;
        result.error = "the worker's shape could not be read back: " + error;
      }
    }
  }
  catch (const std::exception& e)
  {
    result = BRepLoadResult();
    result.error = e.what();
  }
  return true;
}
}
