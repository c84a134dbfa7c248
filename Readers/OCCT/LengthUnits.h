// Length units of IGES and STEP files: their names, their size in millimetres, and converting a
// shape from one to another.
#ifndef afm_LengthUnits_h
#define afm_LengthUnits_h

#include <TopoDS_Shape.hxx>

#include <string>

namespace afm
{
// The short IGES name of a length unit ("INCH" -> "IN", "millimetre" -> "MM").
std::string canonicalUnitName(const std::string& unitName);

// Millimetres per unit for an IGES/STEP length unit name ("MM", "INCH", "M", ...); 0 if unknown.
double millimetresPerUnit(const std::string& unitName);

// The short name of a STEP length unit written out in words ("MILLI METRE" -> "MM"); "MM" if
// the words name no unit.
std::string stepUnitName(const std::string& name);

// The name of IGES's global-section unit flag (1 = "IN", 2 = "MM", ...); "MM" if unknown.
std::string igesUnitFlagName(int flag);

// The shape scaled about the origin by `factor` (a unit conversion).
TopoDS_Shape scaledShape(const TopoDS_Shape& shape, double factor);
}

#endif
