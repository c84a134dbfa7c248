// One input through the reader's whole read path, shared by the libFuzzer target and the
// plain regression runner: bytes -> temporary .igs file -> loadBRepFile -> summarizeShape ->
// shapeToText -> shapeFromText -> summarizeShape.
#ifndef afm_FuzzEntry_h
#define afm_FuzzEntry_h

#include <cstddef>
#include <cstdint>
#include <string>

namespace afm
{
struct FuzzOutcome
{
  bool ok = false;
  std::string error; // without the temporary file's name
  int faces = 0;
  int solids = 0;
  int shells = 0;
  int freeEdges = 0;
  int warnings = 0;
  bool textRoundTrip = false; // shapeToText and shapeFromText succeeded
};

// Runs the read path on `data`. Calls abort() when the reader breaks its contract: ok without a
// shape, an empty error, an error that does not name the file, a summary that throws for a
// loaded shape, or a BRep text that OCCT wrote but cannot read back with the same faces.
// Environment: AFM_FUZZ_BUDGET (seconds, default 10) is the loader's time budget;
// AFM_FUZZ_CAUGHT_DIR, if set, receives a copy of every input on which OCCT crashed and the
// guard caught it; AFM_FUZZ_CAUGHT_IS_CRASH=1 makes such an input abort (to minimize it), or
// any other value only those whose error contains that text (e.g. "while transferring");
// AFM_FUZZ_IN_PROCESS loads without the worker process (BRepLoadOptions::isolate = false).
FuzzOutcome runReadPath(const uint8_t* data, size_t size);
}

#endif
