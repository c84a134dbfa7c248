// Models of the four example kinds in the paper's section 5 (millimetres). The paper gives only
// face counts and pictures, so these are designed to match its descriptions, not copied.
#pragma once

#include <TopoDS_Shape.hxx>

namespace afm::data
{
// Flanged hub with a counterbored axial bore, eight axial bolt holes in the flange and two pairs
// of radial cross holes through the hub wall: 24 faces, as the paper's Fig. 13 model.
TopoDS_Shape MakeCylinderWithHoles();

// Connecting rod: big-end and small-end bosses with chamfered bores, a tapered shank with an
// I-section (filleted pockets on both sides), filleted junctions and oil holes (paper's Fig. 14).
TopoDS_Shape MakeConnectingRod();

// Block with through holes of different sizes along all three axes, none intersecting
// (the multiply-connected domain of the paper's Fig. 15).
TopoDS_Shape MakeObjectWithHoles();

// Forging die block with a shallow rounded-rectangle cavity on top: drafted walls, filleted floor
// and rim; two dowel holes (paper's Fig. 16).
TopoDS_Shape MakeForgingDie();
} // namespace afm::data
