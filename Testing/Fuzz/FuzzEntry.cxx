#include "FuzzEntry.h"

#include "OCCT/BRepModel.h"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <unistd.h>

namespace afm
{
namespace
{
[[noreturn]] void contractBroken(const std::string& what)
{
  std::fprintf(stderr, "afm fuzz: reader contract broken: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

double budgetSeconds()
{
  const char* value = std::getenv("AFM_FUZZ_BUDGET");
  return value != nullptr ? std::atof(value) : 10.0;
}

void keepCaughtCrash(const uint8_t* data, size_t size)
{
  const char* dir = std::getenv("AFM_FUZZ_CAUGHT_DIR");
  if (dir == nullptr)
  {
    return;
  }
  const std::string name = std::to_string(
    std::hash<std::string>()(std::string(reinterpret_cast<const char*>(data), size)));
  std::ofstream(std::filesystem::path(dir) / ("caught-" + name + ".igs"), std::ios::binary)
    .write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}
}

FuzzOutcome runReadPath(const uint8_t* data, size_t size)
{
  static const std::string path =
    (std::filesystem::temp_directory_path() /
     ("afm_fuzz_" + std::to_string(static_cast<long>(getpid())) + ".igs"))
      .string();
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out)
    {
      contractBroken("cannot write the temporary file " + path);
    }
  }

  BRepLoadOptions options;
  options.timeBudgetSeconds = budgetSeconds();
  options.isolate = std::getenv("AFM_FUZZ_IN_PROCESS") == nullptr;
  const BRepLoadResult result = loadBRepFile(path, options);

  FuzzOutcome outcome;
  outcome.ok = result.ok;
  outcome.warnings = static_cast<int>(result.warnings.size());
  if (!result.ok)
  {
    if (result.error.empty())
    {
      contractBroken("ok=false with an empty error");
    }
    if (result.error.compare(0, path.size(), path) != 0)
    {
      contractBroken("the error does not name the file: " + result.error);
    }
    outcome.error = result.error.substr(path.size());
    if (outcome.error.find("crashed while") != std::string::npos)
    {
      keepCaughtCrash(data, size);
      const char* asCrash = std::getenv("AFM_FUZZ_CAUGHT_IS_CRASH");
      if (asCrash != nullptr &&
          (std::string(asCrash) == "1" || outcome.error.find(asCrash) != std::string::npos))
      {
        contractBroken("(AFM_FUZZ_CAUGHT_IS_CRASH) " + outcome.error);
      }
    }
    return outcome;
  }
  if (result.shape.IsNull())
  {
    contractBroken("ok=true without a shape");
  }

  BRepSummary summary;
  try
  {
    summary = summarizeShape(result.shape);
  }
  catch (const std::exception& e)
  {
    contractBroken(std::string("summarizeShape failed on a loaded shape: ") + e.what());
  }
  outcome.faces = summary.faces;
  outcome.solids = summary.solids;
  outcome.shells = summary.shells;
  outcome.freeEdges = summary.freeEdges;

  std::string text, error;
  if (!shapeToText(result.shape, text, error))
  {
    // Not a contract: report it as an outcome (the guard turned a crash into this error).
    outcome.error = "shapeToText: " + error;
    return outcome;
  }
  TopoDS_Shape back;
  if (!shapeFromText(text, back, error))
  {
    contractBroken("OCCT cannot read back the BRep text it wrote: " + error);
  }
  BRepSummary backSummary;
  try
  {
    backSummary = summarizeShape(back);
  }
  catch (const std::exception& e)
  {
    contractBroken(std::string("summarizeShape failed on the read-back shape: ") + e.what());
  }
  if (backSummary.faces != summary.faces || backSummary.solids != summary.solids)
  {
    contractBroken("the BRep text round trip changed the topology (" +
                   std::to_string(summary.faces) + " -> " + std::to_string(backSummary.faces) +
                   " faces)");
  }
  outcome.textRoundTrip = true;
  return outcome;
}
}
