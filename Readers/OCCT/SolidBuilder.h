// Solids from what a CAD file holds: the file's own solids kept, loose faces sewn (or put
// through Maker Volume when an assembly's faces coincide) and made into solids where their
// shells close, touching solids glued so they share their common faces; then every solid turned
// outwards and checked.
#ifndef afm_SolidBuilder_h
#define afm_SolidBuilder_h

#include "OCCTGuard.h"

#include <TopoDS_Shape.hxx>

#include <string>
#include <vector>

namespace afm
{
// A compound of the solids, then the open shells and lone faces. Sewing tolerances grow up to
// `relativeSewingTolerance` of the bounding-box diagonal; `sewingToleranceUsed` is the absolute
// one kept (unchanged if nothing was sewn). Throws OCCTStageError when a stage fails, crashes
// or runs past the deadline.
TopoDS_Shape buildSolids(const TopoDS_Shape& input,
                         double relativeSewingTolerance,
                         double& sewingToleranceUsed,
                         std::vector<std::string>& warnings,
                         OCCTDeadline& deadline);

// The last word on every output solid: one whose boundary encloses a negative volume is turned
// outwards, and every solid is checked with BRepCheck_Analyzer. A solid that stays inside out
// or invalid is named in a warning by its index in the output (its SolidId).
TopoDS_Shape orientAndCheckSolids(const TopoDS_Shape& shape, std::vector<std::string>& warnings);
}

#endif
