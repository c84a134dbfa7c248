#include "LengthUnits.h"

#include "TextUtilities.h"

#include <BRepBuilderAPI_Transform.hxx>
#include <gp_Trsf.hxx>

namespace afm
{
std::string canonicalUnitName(const std::string& unitName)
{
  static const char* names[][2] = { { "MILLIMETRE", "MM" }, { "MILLIMETER", "MM" },
                                    { "METRE", "M" },       { "METER", "M" },
                                    { "MICRON", "UM" },     { "INCH", "IN" },
                                    { "FOOT", "FT" },       { "MILE", "MI" } };
  const std::string u = upperCase(trimSpaces(unitName));
  for (const auto& pair : names)
  {
    if (u == pair[0])
      return pair[1];
  }
  return u;
}

double millimetresPerUnit(const std::string& unitName)
{
  const std::string u = upperCase(trimSpaces(unitName));
  if (u == "MM" || u == "MILLIMETRE" || u == "MILLIMETER")
    return 1.0;
  if (u == "CM")
    return 10.0;
  if (u == "M" || u == "METRE" || u == "METER")
    return 1000.0;
  if (u == "KM")
    return 1e6;
  if (u == "UM" || u == "MICRON")
    return 1e-3;
  if (u == "IN" || u == "INCH")
    return 25.4;
  if (u == "FT" || u == "FOOT")
    return 304.8;
  if (u == "MI" || u == "MILE")
    return 1609344.0;
  if (u == "MIL")
    return 0.0254;
  if (u == "UIN")
    return 25.4e-6;
  return 0;
}

std::string stepUnitName(const std::string& name)
{
  const std::string n = upperCase(name);
  if (n.find("MILLI") != std::string::npos)
    return "MM";
  if (n.find("CENTI") != std::string::npos)
    return "CM";
  if (n.find("MICRO") != std::string::npos)
    return "UM";
  if (n.find("KILO") != std::string::npos)
    return "KM";
  if (n.find("INCH") != std::string::npos)
    return "IN";
  if (n.find("FOOT") != std::string::npos || n.find("FEET") != std::string::npos)
    return "FT";
  if (n.find("METRE") != std::string::npos || n.find("METER") != std::string::npos)
    return "M";
  return "MM";
}

std::string igesUnitFlagName(int flag)
{
  static const char* flagNames[] = { "",  "IN", "MM",  "",   "FT", "MI",
                                     "M", "KM", "MIL", "UM", "CM", "UIN" };
  return (flag >= 1 && flag <= 11 && flag != 3) ? flagNames[flag] : "MM";
}

TopoDS_Shape scaledShape(const TopoDS_Shape& shape, double factor)
{
  gp_Trsf trsf;
  trsf.SetScale(gp_Pnt(0, 0, 0), factor);
  BRepBuilderAPI_Transform transform(shape, trsf, Standard_True);
  return transform.Shape();
}
}
