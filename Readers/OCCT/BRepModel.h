// Loading a CAD file into an exact OCCT B-Rep shape: read, sew, build solids, heal, in a worker
// process where that is safe. Private to the project's VTK modules; OCCT types stay behind this
// header. The stages live in their own files: CADFileReaders (IGES, STEP, BRep), SolidBuilder
// (sewing, solids, orientation), LengthUnits, ShapeSummary, ShapeText (the shape as text) and
// IsolatedLoad (the worker's side of a load).
#ifndef afm_BRepModel_h
#define afm_BRepModel_h

#include "CADFileReaders.h"
#include "LengthUnits.h"
#include "ShapeSummary.h"
#include "ShapeText.h"

#include <TopoDS_Shape.hxx>

#include <functional>
#include <string>
#include <vector>

namespace afm
{
struct BRepLoadOptions
{
  CADFormat format = CADFormat::Auto;
  // Largest sewing tolerance, relative to the bounding-box diagonal. Sewing tries
  // tolerances from 1e-3 of it upwards and keeps the first that closes every shell.
  double sewingTolerance = 1e-3;
  bool heal = true;
  // Output length unit ("MM", "M", "IN", ...); empty keeps the file's own unit.
  std::string outputUnit;
  std::function<void(double)> progress; // 0..1
  // Wall-clock budget of one load in seconds (<= 0: none). The stages that report progress
  // (transfer, sewing, healing, gluing) stop when it is spent and the load fails with
  // "timed out after N s while sewing". Reading the file itself cannot be interrupted.
  double timeBudgetSeconds = 300;
  // Load in a forked worker process and take the shape back as BRep text, so that what OCCT
  // does wrong on a malformed file (heap corruption, an abort, a hang in a stage that cannot be
  // interrupted) ends the worker, not the caller: the load fails with "OCCT crashed while
  // transferring ..." or "timed out ..." (the worker is killed 30 s after the budget). Where no
  // worker can be started (fork() fails, or forkUnsafeReason() says this process must not fork,
  // as in a rank of a multi-process MPI job) the load runs in this process: crashes that raise
  // a signal are still caught there (OCCTGuard.h), memory corruption is not.
  bool isolate = true;
};

struct BRepLoadResult
{
  bool ok = false;
  // Set when !ok: "<file name>: what is wrong", e.g. "a.igs: OCCT crashed while healing: ...".
  std::string error;
  std::vector<std::string> warnings;
  TopoDS_Shape shape;    // compound of solids, then open shells / loose faces
  std::string shapeText; // when ok: `shape` as BRepTools text (what shapeToText gives)
  BRepSummary summary;
};

// Never throws and never lets a crash inside OCCT end the process (see OCCTGuard.h).
BRepLoadResult loadBRepFile(const std::string& fileName, const BRepLoadOptions& options);
}

#endif
