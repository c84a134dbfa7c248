// When a face's parameters distort it, and when it is flat: the thresholds that the crease
// split (Readers/OCCT/CreaseSplit: where to divide a face) and the face mesher (FaceMesher: which
// flat faces are meshed on their plane first) share, so that both judge a face alike.
#pragma once

namespace afm
{

/// The parameter derivative turns by more than this across a knot line or a face (degrees).
constexpr double distortingTurnDegrees = 20.0;
/// The parameter speed changes by more than this factor.
constexpr double distortingStretch = 3.0;
/// Normals within this angle (degrees) are one plane.
constexpr double flatNormalDegrees = 0.5;

} // namespace afm
