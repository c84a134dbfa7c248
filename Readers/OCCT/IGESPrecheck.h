// A check of an IGES file's text before OCCT parses it, for record shapes that are known to
// crash OCCT 7.6's parser (found by Testing/Fuzz): a B-spline curve (126) or surface (128) whose
// parameter record is shorter than its own counts say, or whose counts or numbers do not parse,
// makes IGESGeom_BSplineCurve::Init dereference a null array.
#ifndef afm_IGESPrecheck_h
#define afm_IGESPrecheck_h

#include <string>

namespace afm
{
// Returns "" if nothing known to be dangerous was found (including when the file's layout is
// not recognized at all: OCCT then reports that), else what is wrong, e.g. "the parameter
// record of entity 126 (B-spline curve) at directory line 15 has 12 values, its counts need 31".
std::string precheckIGESText(const std::string& text);
}

#endif
