// The B-Rep surface mesher (Filters/Meshing/BRepSurfaceMesher) on shapes made with OCCT here:
// faces a file can hold that the mesher must handle without failing the model.
#include "BRepSurfaceMesher.h"

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepLib.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRep_Builder.hxx>
#include <Geom2d_Line.hxx>
#include <Geom_ToroidalSurface.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Wire.hxx>
#include <gp_Ax3.hxx>

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace
{
// A torus face whose only wire is a quarter of a circle, open (as a corrupted STEP file holds
// it: its closed edge kept a pcurve over a quarter turn only): it encloses nothing.
TopoDS_Face torusFaceWithAnOpenWire()
{
  Handle(Geom_ToroidalSurface) torus = new Geom_ToroidalSurface(gp_Ax3(), 40, 8);
  Handle(Geom2d_Line) line = new Geom2d_Line(gp_Pnt2d(0, 0), gp_Dir2d(1, 0));
  TopoDS_Edge edge = BRepBuilderAPI_MakeEdge(line, torus, 0, M_PI / 2);
  BRepLib::BuildCurves3d(edge);
  BRep_Builder builder;
  TopoDS_Wire wire;
  builder.MakeWire(wire);
  builder.Add(wire, edge);
  TopoDS_Face face;
  builder.MakeFace(face, torus, 1e-7);
  builder.Add(face, wire);
  return face;
}

// A face of no solid that encloses nothing is not meshed, with a warning that says why; it does
// not fail the model (the solids beside it are meshed and closed).
TEST(BRepSurfaceMesher, FreeFaceWithAnOpenWireIsSkipped)
{
  BRep_Builder builder;
  TopoDS_Compound model;
  builder.MakeCompound(model);
  builder.Add(model, BRepPrimAPI_MakeBox(gp_Pnt(100, 0, 0), 20, 20, 20).Solid());
  builder.Add(model, torusFaceWithAnOpenWire());
  afm::BRepSurfaceMeshOptions options;
  options.elementSize = 5;
  const afm::BRepSurfaceMeshResult result = afm::meshBRepSurface(model, options);
  EXPECT_TRUE(result.errors.empty()) << result.errors.front();
  EXPECT_TRUE(result.failedFaces.empty());
  bool warned = false;
  for (const std::string& w : result.warnings)
    warned = warned || (w.find("face 6") != std::string::npos &&
                        w.find("boundary wire is open") != std::string::npos);
  EXPECT_TRUE(warned);
  int boxTriangles = 0, freeTriangles = 0;
  for (const afm::SurfaceMeshTriangle& t : result.triangles)
    (t.solidId == 0 ? boxTriangles : freeTriangles) += 1;
  EXPECT_GT(boxTriangles, 0);
  EXPECT_EQ(freeTriangles, 0);
}
} // namespace
