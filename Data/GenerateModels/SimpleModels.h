// Elementary solids (millimetres) that exercise one surface type or one topological situation each.
#pragma once

#include <TopoDS_Shape.hxx>

namespace afm::data
{
TopoDS_Shape MakeCube();        // 10 mm cube at the origin
TopoDS_Shape MakeCylinder();    // radius 5, height 10, axis z
TopoDS_Shape MakeSphere();      // radius 5, centred at the origin
TopoDS_Shape MakeTorus();       // major radius 10, minor radius 3, axis z
TopoDS_Shape MakeBoxWithHole(); // 20 x 20 x 10 block with a radius 4 through hole along z
TopoDS_Shape MakeTwoBoxes();    // compound of two 10 mm cubes sharing one face topologically
// Solver test parts (closed-form solutions exist for both):
TopoDS_Shape MakeCantileverBeam(); // 200 x 10 x 10 bar along x, corner at the origin
TopoDS_Shape MakeQuarterTube();    // quarter (x, y >= 0) of a tube, radii 10 and 20, 10 long in z
} // namespace afm::data
