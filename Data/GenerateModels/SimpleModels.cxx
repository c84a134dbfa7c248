#include "SimpleModels.h"

#include "ModelingSupport.h"

#include <BRepAlgoAPI_BuilderAlgo.hxx>
#include <BRepAlgoAPI_Cut.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <TopTools_ListOfShape.hxx>
#include <gp_Ax2.hxx>

#include <cmath>
#include <stdexcept>

namespace afm::data
{
TopoDS_Shape MakeCube()
{
  return BRepPrimAPI_MakeBox(10.0, 10.0, 10.0).Shape();
}

TopoDS_Shape MakeCylinder()
{
  return BRepPrimAPI_MakeCylinder(5.0, 10.0).Shape();
}

TopoDS_Shape MakeSphere()
{
  return BRepPrimAPI_MakeSphere(5.0).Shape();
}

TopoDS_Shape MakeTorus()
{
  return BRepPrimAPI_MakeTorus(10.0, 3.0).Shape();
}

TopoDS_Shape MakeBoxWithHole()
{
  const TopoDS_Shape block = BRepPrimAPI_MakeBox(20.0, 20.0, 10.0).Shape();
  // The tool overshoots both faces so the cut never meets coincident planes.
  const TopoDS_Shape tool =
    BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(10.0, 10.0, -1.0), gp::DZ()), 4.0, 12.0).Shape();
  BRepAlgoAPI_Cut cut(block, tool);
  return CheckedBoolean(cut, "box_with_hole cut");
}

TopoDS_Shape MakeTwoBoxes()
{
  // The general fuse splits both boxes at their contact, so the common face is a single TopoDS_Face
  // used by both solids (a conforming assembly), unlike a plain compound of two boxes.
  TopTools_ListOfShape arguments;
  arguments.Append(BRepPrimAPI_MakeBox(10.0, 10.0, 10.0).Shape());
  arguments.Append(BRepPrimAPI_MakeBox(gp_Pnt(10.0, 0.0, 0.0), 10.0, 10.0, 10.0).Shape());
  BRepAlgoAPI_BuilderAlgo builder;
  builder.SetArguments(arguments);
  builder.SetRunParallel(false);
  builder.Build();
  return CheckedBoolean(builder, "two_boxes general fuse");
}
TopoDS_Shape MakeCantileverBeam()
{
  return BRepPrimAPI_MakeBox(200.0, 10.0, 10.0).Shape();
}

TopoDS_Shape MakeQuarterTube()
{
  // Sectors of 90 degrees from the x axis: the cut leaves the inner and outer cylinders, the two
  // ends and the symmetry planes x = 0 and y = 0 as six faces.
  const gp_Ax2 axis(gp_Pnt(0.0, 0.0, 0.0), gp::DZ(), gp::DX());
  const double quarter = 0.5 * M_PI;
  const TopoDS_Shape outer = BRepPrimAPI_MakeCylinder(axis, 20.0, 10.0, quarter).Shape();
  const gp_Ax2 toolAxis(gp_Pnt(0.0, 0.0, -1.0), gp::DZ(), gp::DX());
  const TopoDS_Shape inner = BRepPrimAPI_MakeCylinder(toolAxis, 10.0, 12.0).Shape();
  BRepAlgoAPI_Cut cut(outer, inner);
  return CheckedBoolean(cut, "quarter_tube cut");
}
} // namespace afm::data
