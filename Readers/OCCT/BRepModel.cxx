#include "BRepModel.h"

#include "IsolatedLoad.h"
#include "IsolatedWorker.h"
#include "LengthUnits.h"
#include "OCCTMessages.h"
#include "SolidBuilder.h"

#include <BRepCheck_Analyzer.hxx>
#include <ShapeFix_Shape.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>

#include <cmath>
#include <fstream>

namespace afm
{
namespace
{
// The whole load in the calling process; the errors do not name the file yet.
BRepLoadResult loadHere(const std::string& fileName, const BRepLoadOptions& options)
{
  BRepLoadResult result;
  auto fail = [&](const std::string& why)
  {
    result.ok = false;
    result.error = why;
    result.shape.Nullify();
    return result;
  };
  auto progress = [&](double f)
  {
    if (options.progress)
      options.progress(f);
  };

  std::vector<std::string> occtMessages;
  OCCTDeadline deadline(options.timeBudgetSeconds);
  try
  {
    ScopedOCCTMessageCapture capture(occtMessages);
    TopoDS_Shape shape;
    std::string fileUnit, error;
    progress(0.05);
    if (!readCADFile(fileName, options.format, shape, fileUnit, error, deadline))
    {
      return fail(error);
    }
    progress(0.5);
    if (shape.IsNull() || !TopExp_Explorer(shape, TopAbs_FACE).More())
    {
      return fail("the file contains no surface geometry (no faces could be built from it)");
    }

    shape = buildSolids(shape,
                        options.sewingTolerance,
                        result.summary.sewingToleranceUsed,
                        result.warnings,
                        deadline);
    progress(0.8);
    if (options.heal)
    {
      runOCCTStage("healing",
                   [&]
                   {
                     if (BRepCheck_Analyzer(shape).IsValid())
                     {
                       return;
                     }
                     deadline.check("checking the shape");
                     ShapeFix_Shape fix(shape);
                     fix.Perform(deadline.range());
                     deadline.check("healing");
                     shape = fix.Shape();
                     result.warnings.emplace_back(
                       "the shape failed the B-Rep validity check and was healed");
                   });
    }
    // Sewing, Maker Volume, gluing and healing can each leave a solid inside out.
    runOCCTStage("checking the solids",
                 [&] { shape = orientAndCheckSolids(shape, result.warnings); });

    const std::string outputUnit = options.outputUnit.empty() ? fileUnit : options.outputUnit;
    const double outMM = millimetresPerUnit(outputUnit);
    if (outMM == 0)
    {
      return fail("unknown output unit '" + outputUnit + "'");
    }
    if (std::abs(outMM - 1.0) > 1e-12)
    {
      runOCCTStage("converting units", [&] { shape = scaledShape(shape, 1.0 / outMM); });
      result.summary.sewingToleranceUsed /= outMM;
    }

    const double sewTol = result.summary.sewingToleranceUsed;
    result.summary = summarizeShape(shape);
    result.summary.sewingToleranceUsed = sewTol;
    result.summary.unit = canonicalUnitName(outputUnit);
    result.summary.fileUnit = canonicalUnitName(fileUnit);
    result.shape = shape;
    progress(1.0);
  }
  catch (const OCCTStageError& e)
  {
    return fail(e.what());
  }
  catch (const Standard_Failure& failure)
  {
    return fail(std::string("OpenCASCADE failed on the file: ") + failure.GetMessageString());
  }
  catch (const std::exception& e)
  {
    return fail(std::string("reading failed: ") + e.what());
  }

  if (result.summary.freeEdges > 0)
  {
    result.warnings.push_back(
      "the model is not closed: " + std::to_string(result.summary.freeEdges) +
      " free edge(s) remain after sewing");
  }
  result.ok = true;
  return result;
}
}

BRepLoadResult loadBRepFile(const std::string& fileName, const BRepLoadOptions& options)
{
  BRepLoadResult result;
  auto fail = [&](const std::string& why)
  {
    result.ok = false;
    result.error = (fileName.empty() ? std::string("(no file name)") : fileName) + ": " + why;
    result.shape.Nullify();
    result.shapeText.clear();
    return result;
  };
  if (fileName.empty())
  {
    return fail("no file name given");
  }
  {
    std::ifstream probe(fileName, std::ios::binary | std::ios::ate);
    if (!probe)
    {
      return fail("the file does not exist or cannot be opened");
    }
    if (probe.tellg() <= 0)
    {
      return fail("the file is empty");
    }
  }
  if (!options.isolate || !loadInWorker(fileName, options, loadHere, result))
  {
    const InProcessOCCTScope inProcess;
    result = loadHere(fileName, options);
    std::string error;
    if (result.ok && !shapeToText(result.shape, result.shapeText, error))
    {
      result.ok = false;
      result.error = error;
    }
  }
  if (!result.ok)
  {
    return fail(result.error.empty() ? "the reader failed without saying why" : result.error);
  }
  return result;
}
}
