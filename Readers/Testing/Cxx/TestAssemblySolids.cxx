// Assemblies through the reader core (afm_occt_brep): every output solid outward (positive
// volume) and valid, `Volume` the sum of the solids' volumes, touching parts glued so that they
// share their common faces, and a warning naming the solids that cannot be glued. The parts are
// made with OCCT here and written as IGES trimmed surfaces (144) or solids (186).
#include "OCCT/BRepModel.h"

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_MakePolygon.hxx>
#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepBuilderAPI_Transform.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepClass3d.hxx>
#include <BRepGProp.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <GProp_GProps.hxx>
#include <Geom_BSplineCurve.hxx>
#include <Geom_SurfaceOfLinearExtrusion.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Writer.hxx>
#include <ShapeFix_Solid.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <gp_Ax2.hxx>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

namespace
{
std::string tempPath(const std::string& name)
{
  return (std::filesystem::temp_directory_path() / ("afm_test_" + name)).string();
}

// Writes the parts as IGES: mode 0 = trimmed surfaces (144, one loose face per CAD face),
// mode 1 = Manifold Solid B-Rep Objects (186). Returns the file and the parts' total volume.
std::string writeIGES(const std::vector<TopoDS_Shape>& parts,
                      const std::string& name,
                      int mode,
                      double& volume)
{
  IGESControl_Controller::Init();
  IGESControl_Writer writer("MM", mode);
  volume = 0;
  for (const auto& part : parts)
  {
    writer.AddShape(part);
    GProp_GProps props;
    BRepGProp::VolumeProperties(part, props, 1e-9);
    volume += std::abs(props.Mass());
  }
  writer.ComputeModel();
  const std::string path = tempPath(name);
  EXPECT_TRUE(writer.Write(path.c_str()));
  return path;
}

afm::BRepLoadResult load(const std::string& path)
{
  return afm::loadBRepFile(path, afm::BRepLoadOptions());
}

// The parts as one compound in a BRep file, read back.
afm::BRepLoadResult loadAsBRep(const std::vector<TopoDS_Shape>& parts, const std::string& name)
{
  BRep_Builder builder;
  TopoDS_Compound compound;
  builder.MakeCompound(compound);
  for (const auto& part : parts)
  {
    builder.Add(compound, part);
  }
  const std::string path = tempPath(name);
  EXPECT_TRUE(BRepTools::Write(compound, path.c_str()));
  afm::BRepLoadResult result = load(path);
  std::remove(path.c_str());
  return result;
}

std::string joined(const std::vector<std::string>& warnings)
{
  std::string text;
  for (const auto& w : warnings)
  {
    text += w + "\n";
  }
  return text;
}

// Faces bounding two solids of the shape.
int sharedFaces(const TopoDS_Shape& shape)
{
  TopTools_IndexedDataMapOfShapeListOfShape faceSolids;
  TopExp::MapShapesAndUniqueAncestors(shape, TopAbs_FACE, TopAbs_SOLID, faceSolids);
  int shared = 0;
  for (int i = 1; i <= faceSolids.Extent(); ++i)
  {
    shared += faceSolids(i).Extent() > 1 ? 1 : 0;
  }
  return shared;
}

// Every solid outward and valid; the summary's volume is the sum of their volumes.
void expectOutwardAndValid(const afm::BRepLoadResult& r, double referenceVolume)
{
  TopTools_IndexedMapOfShape solids;
  TopExp::MapShapes(r.shape, TopAbs_SOLID, solids);
  double sum = 0;
  for (int i = 1; i <= solids.Extent(); ++i)
  {
    GProp_GProps props;
    BRepGProp::VolumeProperties(solids(i), props, 1e-9);
    EXPECT_GT(props.Mass(), 0) << "solid " << i - 1 << " is inside out";
    EXPECT_TRUE(BRepCheck_Analyzer(solids(i)).IsValid()) << "solid " << i - 1 << " is invalid";
    sum += props.Mass();
  }
  EXPECT_NEAR(r.summary.volume, sum, 1e-9 * referenceVolume);
  EXPECT_NEAR(r.summary.volume, referenceVolume, 1e-6 * referenceVolume);
}
}

// A plate with two blocks standing side by side on it: sewing the 18 trimmed surfaces joins the
// three parts, through their common edges, into one shell that is inside out in part (the old
// reader made one invalid solid of volume -433 out of it).
TEST(AssemblySolids, TouchingPartsAsTrimmedSurfacesAreOutwardValidAndGlued)
{
  const std::vector<TopoDS_Shape> parts{
    BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 20, 10, 2).Shape(),
    BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 2), 10, 10, 10).Shape(),
    BRepPrimAPI_MakeBox(gp_Pnt(10, 0, 2), 10, 10, 5).Shape(),
  };
  double volume = 0;
  const auto path = writeIGES(parts, "plate_blocks144.igs", 0, volume);
  const auto r = load(path);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.summary.solids, 3) << joined(r.warnings);
  EXPECT_EQ(r.summary.closedShells, 3);
  EXPECT_EQ(r.summary.freeEdges, 0);
  expectOutwardAndValid(r, volume);
  // The blocks' feet on the plate and the lower part of the blocks' common side.
  EXPECT_EQ(sharedFaces(r.shape), 3);
  EXPECT_TRUE(BRepCheck_Analyzer(r.shape).IsValid());
  std::remove(path.c_str());
}

// Two boxes touching along an edge only, and a third, written reversed, standing against the
// side of the first: sewing joins the first two through their common edge (the old reader made
// one solid of them); each part must be a solid of its own, outward and valid.
TEST(AssemblySolids, ReversedAndEdgeTouchingPartsBecomeSeparateOutwardSolids)
{
  const std::vector<TopoDS_Shape> parts{
    BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 10, 10, 10).Shape(),
    BRepPrimAPI_MakeBox(gp_Pnt(10, 10, 0), 10, 10, 10).Shape(),
    BRepPrimAPI_MakeBox(gp_Pnt(10, 2, 2), 5, 5, 5).Shape().Reversed(),
  };
  double volume = 0;
  const auto path = writeIGES(parts, "edge_reversed144.igs", 0, volume);
  const auto r = load(path);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.summary.solids, 3) << joined(r.warnings);
  expectOutwardAndValid(r, volume);
  EXPECT_EQ(sharedFaces(r.shape), 1); // the small box's foot on the first box
  std::remove(path.c_str());
}

// Thirteen parts, as in the assembly a user reported: a base plate with a hole, a pin standing
// in the hole, and eleven blocks of different heights on the plate. Sewing joins the pin's end
// and the hole's rim (the old reader made one solid of plate and pin: 12 instead of 13).
TEST(AssemblySolids, ThirteenPartsOnAPlateWithAPinInAHole)
{
  const gp_Ax2 axis(gp_Pnt(3500, 2500, -100), gp::DZ());
  std::vector<TopoDS_Shape> parts{
    BRepAlgoAPI_Cut(BRepPrimAPI_MakeBox(gp_Pnt(0, 0, -100), 4000, 3000, 100).Shape(),
                    BRepPrimAPI_MakeCylinder(axis, 200, 100).Shape())
      .Shape(),
    BRepPrimAPI_MakeCylinder(axis, 200, 1000).Shape(),
  };
  for (int i = 0; i < 11; ++i)
  {
    parts.push_back(BRepPrimAPI_MakeBox(
                      gp_Pnt(100 + (i % 4) * 800, 100 + (i / 4) * 800, 0), 600, 700, 500 + 100 * i)
                      .Shape());
  }
  double volume = 0;
  const auto path = writeIGES(parts, "plate_pin_blocks144.igs", 0, volume);
  const auto r = load(path);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.summary.solids, 13) << joined(r.warnings);
  EXPECT_EQ(r.summary.freeEdges, 0);
  expectOutwardAndValid(r, volume);
  EXPECT_EQ(sharedFaces(r.shape), 12); // eleven feet and the pin's side in the hole
  std::remove(path.c_str());
}

// A closed box of six parts (base, lid and four walls) around an empty room: the room is not a
// part, so it must not become a solid (the old reader's Maker Volume made a seventh solid of it).
TEST(AssemblySolids, AVoidBetweenPartsIsNotASolid)
{
  const std::vector<TopoDS_Shape> parts{
    BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 30, 30, 10).Shape(),
    BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 20), 30, 30, 10).Shape(),
    BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 10), 10, 30, 10).Shape(),
    BRepPrimAPI_MakeBox(gp_Pnt(20, 0, 10), 10, 30, 10).Shape(),
    BRepPrimAPI_MakeBox(gp_Pnt(10, 0, 10), 10, 10, 10).Shape(),
    BRepPrimAPI_MakeBox(gp_Pnt(10, 20, 10), 10, 10, 10).Shape(),
  };
  double volume = 0;
  const auto path = writeIGES(parts, "room144.igs", 0, volume);
  const auto r = load(path);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.summary.solids, 6) << joined(r.warnings);
  expectOutwardAndValid(r, volume);
  std::remove(path.c_str());
}

// Two overlapping solids cannot be glued: the warning names them, and the other parts, which
// only touch, are still glued to each other.
TEST(AssemblySolids, OverlappingSolidsAreNamedAndTheOthersGlued)
{
  const std::vector<TopoDS_Shape> parts{
    BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 10, 10, 10).Shape(),
    BRepPrimAPI_MakeBox(gp_Pnt(5, 5, 5), 10, 10, 10).Shape(),
    BRepPrimAPI_MakeBox(gp_Pnt(-30, 0, 0), 10, 10, 10).Shape(),
    BRepPrimAPI_MakeBox(gp_Pnt(-20, 2, 2), 5, 5, 5).Shape(),
  };
  double volume = 0;
  const auto path = writeIGES(parts, "overlap186.igs", 1, volume);
  const auto r = load(path);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.summary.solids, 4);
  expectOutwardAndValid(r, volume);
  const std::string warnings = joined(r.warnings);
  EXPECT_NE(warnings.find("solids 0 and 1 overlap"), std::string::npos) << warnings;
  EXPECT_EQ(sharedFaces(r.shape), 1) << warnings; // the small block on the left box
  std::remove(path.c_str());
}

// A file solid that is inside out, against the side of another: the General Fuse took it for the
// space around it (the old reader glued it into a solid of volume -1125, `Volume` -125). It is
// turned outwards before gluing and the two share their contact.
TEST(AssemblySolids, AnInsideOutFileSolidIsTurnedOutwardsBeforeGluing)
{
  const std::vector<TopoDS_Shape> parts{
    BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 10, 10, 10).Shape(),
    BRepPrimAPI_MakeBox(gp_Pnt(10, 2, 2), 5, 5, 5).Shape().Reversed(),
  };
  const auto r = loadAsBRep(parts, "inside_out.brep");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.summary.solids, 2);
  expectOutwardAndValid(r, 1125.0);
  EXPECT_EQ(sharedFaces(r.shape), 1) << joined(r.warnings);
}

// A 10 x 10 x 10 block whose four walls are one face: a degree-2 B-spline section around the
// square (double knots at its corners, C0 there) extruded along z, closed by two flat caps.
TopoDS_Shape blockWithOneWallFace()
{
  const gp_Pnt poles[] = { gp_Pnt(0, 0, 0),  gp_Pnt(5, 0, 0),   gp_Pnt(10, 0, 0),
                           gp_Pnt(10, 5, 0), gp_Pnt(10, 10, 0), gp_Pnt(5, 10, 0),
                           gp_Pnt(0, 10, 0), gp_Pnt(0, 5, 0),   gp_Pnt(0, 0, 0) };
  TColgp_Array1OfPnt polesArray(1, 9);
  for (int k = 0; k < 9; ++k)
  {
    polesArray(k + 1) = poles[k];
  }
  TColStd_Array1OfReal knots(1, 5);
  TColStd_Array1OfInteger multiplicities(1, 5);
  for (int k = 0; k < 5; ++k)
  {
    knots(k + 1) = k;
    multiplicities(k + 1) = k == 0 || k == 4 ? 3 : 2;
  }
  const Handle(Geom_BSplineCurve) section =
    new Geom_BSplineCurve(polesArray, knots, multiplicities, 2);
  const Handle(Geom_SurfaceOfLinearExtrusion) walls =
    new Geom_SurfaceOfLinearExtrusion(section, gp_Dir(0, 0, 1));
  BRepBuilderAPI_Sewing sewing(1e-6);
  sewing.Add(BRepBuilderAPI_MakeFace(walls, 0, 4, 0, 10, 1e-7).Face());
  for (const double z : { 0.0, 10.0 })
  {
    BRepBuilderAPI_MakePolygon cap(
      gp_Pnt(0, 0, z), gp_Pnt(10, 0, z), gp_Pnt(10, 10, z), gp_Pnt(0, 10, z), Standard_True);
    sewing.Add(BRepBuilderAPI_MakeFace(cap.Wire(), Standard_True).Face());
  }
  sewing.Perform();
  ShapeFix_Solid fix;
  fix.Init(BRepBuilderAPI_MakeSolid(TopoDS::Shell(sewing.SewedShape())).Solid());
  fix.Perform();
  return fix.Solid();
}

// Two such blocks side by side, each touching the other inside its face of walls (as the
// quarter tubes of occt__OCC17026-1.igs, whose flat ends are inside the one face of each): the
// General Fuse alone does not split those faces where they touch (no face shared, and the
// meshes would not conform); divided at their creases first, the blocks share one face.
TEST(AssemblySolids, PartsTouchingInsideACreasedFaceAreGlued)
{
  gp_Trsf shift;
  shift.SetTranslation(gp_Vec(10, 0, 0));
  const std::vector<TopoDS_Shape> parts{
    blockWithOneWallFace(), BRepBuilderAPI_Transform(blockWithOneWallFace(), shift, true).Shape()
  };
  const auto r = loadAsBRep(parts, "creased_block.brep");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.summary.solids, 2);
  expectOutwardAndValid(r, 2000.0);
  EXPECT_EQ(sharedFaces(r.shape), 1) << joined(r.warnings);
}

// A cover over a pocket, written as one solid: its outer shell is a block with a cap standing on
// its top face, and a cavity (the pocket) right under the cap, whose top face is the cap's base.
// The cavity touches the outer shell only along the cap's rim, where two sets of edges lie on top
// of each other, so the surface meshes of the two shells crossed there (as in a 1018-face
// heat-exchanger STEP file from pythonocc's demos). The reader splits it where it touches: the
// block with an open pocket and the cap, solids that share the rim.
TEST(AssemblySolids, ACavityTouchingItsOuterShellAlongAnEdgeIsSplitThere)
{
  const TopoDS_Shape outer =
    BRepAlgoAPI_Fuse(BRepPrimAPI_MakeBox(gp_Pnt(0, 0, 0), 10, 10, 10).Shape(),
                     BRepPrimAPI_MakeBox(gp_Pnt(3, 3, 10), 4, 4, 1).Shape())
      .Shape();
  TopoDS_Solid outerSolid;
  for (TopExp_Explorer ex(outer, TopAbs_SOLID); ex.More(); ex.Next())
  {
    outerSolid = TopoDS::Solid(ex.Current());
  }
  const TopoDS_Shape pocket = BRepPrimAPI_MakeBox(gp_Pnt(3, 3, 5), 4, 4, 5).Shape();
  BRep_Builder builder;
  TopoDS_Solid solid;
  builder.MakeSolid(solid);
  builder.Add(solid, BRepClass3d::OuterShell(outerSolid));
  for (TopExp_Explorer ex(pocket, TopAbs_SHELL); ex.More(); ex.Next())
  {
    builder.Add(solid, ex.Current().Reversed());
  }
  GProp_GProps props;
  BRepGProp::VolumeProperties(solid, props);
  ASSERT_NEAR(props.Mass(), 1000 + 16 - 80, 1e-6);

  const auto r = loadAsBRep({ solid }, "cavity_touching_outer_shell.brep");
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.summary.solids, 2) << joined(r.warnings);
  expectOutwardAndValid(r, 936.0);
  EXPECT_NE(joined(r.warnings).find("touches its outer boundary"), std::string::npos)
    << joined(r.warnings);
  // Block and cap share the rim's four edges (so their meshes share its nodes), no face.
  TopTools_IndexedDataMapOfShapeListOfShape edgeSolids;
  TopExp::MapShapesAndUniqueAncestors(r.shape, TopAbs_EDGE, TopAbs_SOLID, edgeSolids);
  int sharedEdges = 0;
  for (int i = 1; i <= edgeSolids.Extent(); ++i)
  {
    sharedEdges += edgeSolids(i).Extent() > 1 ? 1 : 0;
  }
  EXPECT_EQ(sharedEdges, 4);
  EXPECT_EQ(sharedFaces(r.shape), 0);
}
