// Reading a CAD file (IGES, STEP or OCCT BRep) into one OCCT shape as the file describes it,
// with the length unit the file is written in. Nothing is sewn, built or healed here.
#ifndef afm_CADFileReaders_h
#define afm_CADFileReaders_h

#include "OCCTGuard.h"

#include <TopoDS_Shape.hxx>

#include <string>

namespace afm
{
enum class CADFormat
{
  Auto = 0, // from the file extension
  IGES = 1,
  STEP = 2,
  BRep = 3
};

// Returns the format implied by the file name's extension (any case), or Auto if unknown.
CADFormat formatFromExtension(const std::string& fileName);

// Reads `fileName` as `format` (Auto: from the extension, else IGES). The stages run under
// runOCCTStage (a crash inside OCCT throws OCCTStageError naming the stage); the transfer stops
// at the deadline. False with `error` set when the file cannot be read or holds nothing to
// transfer. `fileUnit` is the unit's short name ("MM", "IN", ...).
bool readCADFile(const std::string& fileName,
                 CADFormat format,
                 TopoDS_Shape& shape,
                 std::string& fileUnit,
                 std::string& error,
                 OCCTDeadline& deadline);
}

#endif
