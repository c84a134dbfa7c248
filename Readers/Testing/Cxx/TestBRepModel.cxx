// Reader core (afm_occt_brep) on shapes written by OCCT in the test itself: topology counts,
// exact volumes, sewing of trimmed surfaces, unit handling, BRep text round trip, bad files.
#include "OCCT/BRepModel.h"

#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <Geom_Circle.hxx>
#include <Geom_SurfaceOfRevolution.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Writer.hxx>
#include <STEPControl_Writer.hxx>
#include <gp_Ax1.hxx>
#include <gp_Ax2.hxx>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace
{
const double Pi = 3.14159265358979323846;

std::string tempPath(const std::string& name)
{
  return (std::filesystem::temp_directory_path() / ("afm_test_" + name)).string();
}

// Writes `shape` as IGES: mode 1 = Manifold Solid B-Rep (186), mode 0 = trimmed surfaces (144).
std::string writeIGES(const TopoDS_Shape& shape,
                      const std::string& name,
                      const char* unit,
                      int mode)
{
  IGESControl_Controller::Init();
  IGESControl_Writer writer(unit, mode);
  writer.AddShape(BRepBuilderAPI_NurbsConvert(shape).Shape());
  writer.ComputeModel();
  const std::string path = tempPath(name);
  EXPECT_TRUE(writer.Write(path.c_str()));
  return path;
}

afm::BRepLoadResult load(const std::string& path, const std::string& unit = "")
{
  afm::BRepLoadOptions options;
  options.outputUnit = unit;
  return afm::loadBRepFile(path, options);
}
}

TEST(BRepModel, SolidBRepCubeCountsAndVolume)
{
  const auto path = writeIGES(BRepPrimAPI_MakeBox(10, 20, 30).Shape(), "box186.igs", "MM", 1);
  const auto r = load(path);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.summary.solids, 1);
  EXPECT_EQ(r.summary.faces, 6);
  EXPECT_EQ(r.summary.edges, 12);
  EXPECT_EQ(r.summary.freeEdges, 0);
  EXPECT_NEAR(r.summary.volume, 6000.0, 6000.0 * 1e-9);
  EXPECT_EQ(r.summary.unit, "MM");
  EXPECT_NEAR(r.summary.bounds[1] - r.summary.bounds[0], 10.0, 1e-6);
}

TEST(BRepModel, TrimmedSurfacesAreSewnIntoASolid)
{
  const auto path = writeIGES(BRepPrimAPI_MakeCylinder(5, 10).Shape(), "cyl144.igs", "MM", 0);
  const auto r = load(path);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.summary.solids, 1);
  EXPECT_EQ(r.summary.closedShells, 1);
  EXPECT_EQ(r.summary.freeEdges, 0);
  EXPECT_GT(r.summary.sewingToleranceUsed, 0.0);
  EXPECT_NEAR(r.summary.volume, Pi * 25 * 10, Pi * 250 * 1e-6);
}

TEST(BRepModel, FileUnitIsKeptAndConverted)
{
  // A 1 x 2 x 3 inch box written in inches.
  const auto path = writeIGES(BRepPrimAPI_MakeBox(25.4, 50.8, 76.2).Shape(), "box_in.igs", "IN", 1);
  const auto inFile = load(path);
  ASSERT_TRUE(inFile.ok) << inFile.error;
  EXPECT_EQ(inFile.summary.fileUnit, "IN");
  EXPECT_EQ(inFile.summary.unit, "IN");
  EXPECT_NEAR(inFile.summary.bounds[5] - inFile.summary.bounds[4], 3.0, 1e-6);
  EXPECT_NEAR(inFile.summary.volume, 6.0, 1e-6);

  const auto inMM = load(path, "MM");
  ASSERT_TRUE(inMM.ok) << inMM.error;
  EXPECT_EQ(inMM.summary.unit, "MM");
  EXPECT_NEAR(inMM.summary.bounds[5] - inMM.summary.bounds[4], 76.2, 1e-5);
  EXPECT_NEAR(inMM.summary.volume, 6.0 * std::pow(25.4, 3), 1e-3);

  EXPECT_FALSE(load(path, "FURLONG").ok);
}

TEST(BRepModel, StepFilesAreReadByExtension)
{
  STEPControl_Writer writer;
  writer.Transfer(BRepPrimAPI_MakeBox(1, 2, 3).Shape(), STEPControl_AsIs);
  const std::string path = tempPath("box.STEP");
  ASSERT_EQ(writer.Write(path.c_str()), IFSelect_RetDone);
  const auto r = load(path);
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.summary.solids, 1);
  EXPECT_NEAR(r.summary.volume, 6.0, 1e-9);
}

// A face closed on itself is a solid when it bounds a volume (a sphere as one NURBS face), not
// when its surface comes back over itself: a full circle through the axis turned a full turn
// about it covers the sphere twice, once each way (rodpersky-pyIGES nentity.igs has such a face),
// and closes with no free edge around a volume of rounding noise.
TEST(BRepModel, AFaceClosedOnItselfIsASolidOnlyWhereItEnclosesAVolume)
{
  auto r = load(writeIGES(BRepPrimAPI_MakeSphere(10).Shape(), "sphere144.igs", "MM", 0));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.summary.solids, 1);
  EXPECT_NEAR(r.summary.volume, 4.0 / 3.0 * Pi * 1000, 4.0 * Pi * 1e-3);

  Handle(Geom_Circle) meridian = new Geom_Circle(gp_Ax2(gp_Pnt(0, 0, 0), gp_Dir(0, 1, 0)), 10);
  Handle(Geom_SurfaceOfRevolution) turned =
    new Geom_SurfaceOfRevolution(meridian, gp_Ax1(gp_Pnt(0, 0, 0), gp_Dir(0, 0, 1)));
  const TopoDS_Shape doubleCover = BRepBuilderAPI_MakeFace(turned, 0, 2 * Pi, 0, 2 * Pi, 1e-7);
  r = load(writeIGES(doubleCover, "double_sphere144.igs", "MM", 0));
  ASSERT_TRUE(r.ok) << r.error;
  EXPECT_EQ(r.summary.solids, 0);
  EXPECT_EQ(r.summary.faces, 1);
  std::string warnings;
  for (const auto& w : r.warnings)
    warnings += w + "\n";
  EXPECT_NE(warnings.find("encloses almost no volume"), std::string::npos) << warnings;
}

TEST(BRepModel, TextRoundTripKeepsTopologyAndVolume)
{
  const auto path = writeIGES(BRepPrimAPI_MakeCylinder(2, 7).Shape(), "cyl186.igs", "MM", 1);
  const auto r = load(path);
  ASSERT_TRUE(r.ok) << r.error;
  const std::string text = afm::shapeToText(r.shape);
  TopoDS_Shape back;
  std::string error;
  ASSERT_TRUE(afm::shapeFromText(text, back, error)) << error;
  const afm::BRepSummary s = afm::summarizeShape(back);
  EXPECT_EQ(s.solids, r.summary.solids);
  EXPECT_EQ(s.faces, r.summary.faces);
  EXPECT_EQ(s.edges, r.summary.edges);
  EXPECT_NEAR(s.volume, r.summary.volume, std::abs(r.summary.volume) * 1e-12);

  TopoDS_Shape junk;
  EXPECT_FALSE(afm::shapeFromText("this is not a shape", junk, error));
}

TEST(BRepModel, BadFilesGiveClearErrors)
{
  auto r = load(tempPath("does_not_exist.igs"));
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("does not exist"), std::string::npos);

  const std::string empty = tempPath("empty.igs");
  std::ofstream(empty).close();
  r = load(empty);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.error.find("empty"), std::string::npos);

  const std::string garbage = tempPath("garbage.igs");
  std::ofstream(garbage) << "this is not an IGES file\nat all\n";
  r = load(garbage);
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.error.empty());

  // A truncated copy of a valid file: either a clean error or a readable subset, never a crash.
  const auto good = writeIGES(BRepPrimAPI_MakeBox(1, 1, 1).Shape(), "trunc_src.igs", "MM", 1);
  std::ifstream in(good);
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string truncated = tempPath("truncated.igs");
  std::ofstream(truncated) << content.substr(0, content.size() / 3);
  r = load(truncated);
  EXPECT_TRUE(r.ok || !r.error.empty());
}

TEST(BRepModel, FormatFromExtensionIgnoresCase)
{
  EXPECT_EQ(afm::formatFromExtension("a.IGS"), afm::CADFormat::IGES);
  EXPECT_EQ(afm::formatFromExtension("a.Iges"), afm::CADFormat::IGES);
  EXPECT_EQ(afm::formatFromExtension("a.stp"), afm::CADFormat::STEP);
  EXPECT_EQ(afm::formatFromExtension("dir.x/a.brep"), afm::CADFormat::BRep);
  EXPECT_EQ(afm::formatFromExtension("a.stl"), afm::CADFormat::Auto);
}
