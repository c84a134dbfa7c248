// The reader's display tessellation (DisplayTessellation.h): every face and edge in a worker
// process with a time limit; what runs out is drawn coarser, then not at all, with a warning.
#include "OCCT/DisplayTessellation.h"
#include "OCCT/IsolatedWorker.h"

#include <BRepAlgoAPI_Cut.hxx>
#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <BRep_Tool.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>

#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <thread>

namespace
{
// A holed block: planar and NURBS faces, circular edges.
TopoDS_Shape holedBlock()
{
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(gp_Pnt(-20, -20, -5), 40, 40, 10).Shape();
  const TopoDS_Shape torus =
    BRepPrimAPI_MakeTorus(gp_Ax2(gp_Pnt(0, 0, 5), gp::DZ()), 10, 4).Shape();
  return BRepBuilderAPI_NurbsConvert(BRepAlgoAPI_Cut(box, torus).Shape()).Shape();
}

int count(const TopoDS_Shape& shape, TopAbs_ShapeEnum type)
{
  TopTools_IndexedMapOfShape map;
  TopExp::MapShapes(shape, type, map);
  return map.Extent();
}

bool contains(const std::vector<std::string>& texts, const std::string& part)
{
  for (const std::string& t : texts)
    if (t.find(part) != std::string::npos)
      return true;
  return false;
}

void expectComplete(const TopoDS_Shape& shape, const afm::DisplayTessellation& d)
{
  ASSERT_EQ(static_cast<int>(d.faces.size()), count(shape, TopAbs_FACE));
  ASSERT_EQ(static_cast<int>(d.edges.size()), count(shape, TopAbs_EDGE));
  for (const afm::DisplayFaceMesh& face : d.faces)
  {
    EXPECT_EQ(face.level, afm::DisplayLevel::Requested);
    EXPECT_GE(face.triangles.size(), 3u);
    EXPECT_EQ(face.triangles.size() % 3, 0u);
    for (const int node : face.triangles)
    {
      EXPECT_GE(node, 0);
      EXPECT_LT(static_cast<size_t>(node), face.points.size() / 3);
    }
  }
  for (const afm::DisplayEdgeLine& edge : d.edges)
    EXPECT_GE(edge.points.size(), 6u);
}
}

TEST(DisplayTessellation, EveryFaceAndEdgeInTheWorker)
{
  const TopoDS_Shape shape = holedBlock();
  afm::DisplayTessellationOptions options;
  options.deflection = 0.05;
  double lastProgress = 0;
  options.progress = [&](double f) { lastProgress = f; };
  const afm::DisplayTessellation d = afm::tessellateForDisplay(shape, options);
  expectComplete(shape, d);
  EXPECT_TRUE(d.warnings.empty());
  EXPECT_DOUBLE_EQ(lastProgress, 1.0);
  // The worker's triangulation stays in the worker: the caller's shape is untouched.
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  TopLoc_Location location;
  EXPECT_TRUE(BRep_Tool::Triangulation(TopoDS::Face(faces(1)), location).IsNull());
}

TEST(DisplayTessellation, InThisProcessGivesTheSameTriangles)
{
  const TopoDS_Shape shape = holedBlock();
  afm::DisplayTessellationOptions options;
  options.deflection = 0.05;
  const afm::DisplayTessellation isolated = afm::tessellateForDisplay(shape, options);
  options.isolate = false;
  const afm::DisplayTessellation here = afm::tessellateForDisplay(holedBlock(), options);
  expectComplete(shape, here);
  ASSERT_EQ(here.faces.size(), isolated.faces.size());
  for (size_t i = 0; i < here.faces.size(); ++i)
  {
    EXPECT_EQ(here.faces[i].triangles, isolated.faces[i].triangles);
    EXPECT_EQ(here.faces[i].points, isolated.faces[i].points);
  }
}

// A face that takes longer than the per-item limit (a very fine deflection on a NURBS torus
// face here; a never-ending BRepMesh on a real spring) is killed with its worker, the other
// faces go on in a new worker, and the slow face is drawn with the coarser deflection.
TEST(DisplayTessellation, SlowFaceFallsBackToACoarserDeflection)
{
  const TopoDS_Shape shape = holedBlock();
  afm::DisplayTessellationOptions options;
  options.deflection = 2e-5;
  options.angle = 0.01;
  options.coarsening = 5000; // 0.1: fast
  options.itemSeconds = 1.0;
  const auto start = std::chrono::steady_clock::now();
  const afm::DisplayTessellation d = afm::tessellateForDisplay(shape, options);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(static_cast<int>(d.faces.size()), count(shape, TopAbs_FACE));
  int coarse = 0;
  for (const afm::DisplayFaceMesh& face : d.faces)
  {
    EXPECT_NE(face.level, afm::DisplayLevel::None);
    EXPECT_FALSE(face.triangles.empty());
    coarse += face.level == afm::DisplayLevel::Coarse;
  }
  EXPECT_GE(coarse, 1);
  ASSERT_FALSE(d.warnings.empty());
  EXPECT_TRUE(contains(d.warnings, "did not finish in 1 s")) << d.warnings.front();
  EXPECT_TRUE(contains(d.warnings, "coarser deflection")) << d.warnings.front();
  // Bounded: every slow item costs at most its limit, not its full run.
  EXPECT_LT(seconds, 1.0 * (count(shape, TopAbs_FACE) + count(shape, TopAbs_EDGE)) + 20);
}

// The first attempt's total limit: what it has not reached goes to the coarse attempt.
TEST(DisplayTessellation, TotalLimitPassesTheRestToTheCoarseAttempt)
{
  const TopoDS_Shape shape = holedBlock();
  afm::DisplayTessellationOptions options;
  options.deflection = 2e-5;
  options.angle = 0.01;
  options.coarsening = 5000;
  options.itemSeconds = 100;
  options.totalSeconds = 0.5;
  const afm::DisplayTessellation d = afm::tessellateForDisplay(shape, options);
  for (const afm::DisplayFaceMesh& face : d.faces)
    EXPECT_FALSE(face.triangles.empty());
  for (const afm::DisplayEdgeLine& edge : d.edges)
    EXPECT_EQ(edge.level, afm::DisplayLevel::Requested); // edges go first, and they are quick
  EXPECT_TRUE(contains(d.warnings, "did not finish in 0.5 s (all of them)"));
}

// What fails both attempts is not drawn (a face then shows by its edges), with a warning
// naming it; the rest is complete.
TEST(DisplayTessellation, WhatFailsTwiceIsLeftOut)
{
  const TopoDS_Shape shape = holedBlock();
  afm::DisplayTessellationOptions options;
  options.deflection = 2e-5;
  options.angle = 0.01;
  options.coarsening = 1; // the second attempt is as slow as the first
  options.itemSeconds = 0.2;
  const afm::DisplayTessellation d = afm::tessellateForDisplay(shape, options);
  int none = 0;
  for (const afm::DisplayFaceMesh& face : d.faces)
  {
    if (face.level == afm::DisplayLevel::None)
    {
      ++none;
      EXPECT_TRUE(face.triangles.empty());
    }
  }
  EXPECT_GE(none, 1);
  EXPECT_TRUE(contains(d.warnings, "not drawn")) << (d.warnings.empty() ? "" : d.warnings.back());
  EXPECT_TRUE(contains(d.warnings, "display tessellation of face"));
}

TEST(DisplayTessellation, AbortStopsTheWorker)
{
  afm::DisplayTessellationOptions options;
  options.deflection = 2e-5;
  options.angle = 0.01;
  const auto start = std::chrono::steady_clock::now();
  options.abortRequested = [&]
  { return std::chrono::steady_clock::now() - start > std::chrono::milliseconds(300); };
  const afm::DisplayTessellation d = afm::tessellateForDisplay(holedBlock(), options);
  EXPECT_TRUE(d.aborted);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 10);
}

// The worker itself: records arrive in order; a crash, a stall and the total limit end it with
// the matching outcome.
TEST(IsolatedWorker, OutcomesOfTheWorker)
{
  std::vector<std::string> got;
  auto collect = [&](char type, std::string& body) { got.push_back(std::string(1, type) + body); };
  afm::WorkerOutcome done = afm::runInWorker(
    [](afm::WorkerChannel& c)
    {
      c.put('a', "1");
      c.put('b', "22");
    },
    collect,
    {});
  EXPECT_TRUE(done.started && done.completed);
  EXPECT_EQ(got, (std::vector<std::string>{ "a1", "b22" }));

  afm::WorkerOutcome crashed =
    afm::runInWorker([](afm::WorkerChannel&) { std::raise(SIGSEGV); }, collect, {});
  EXPECT_FALSE(crashed.completed);
  EXPECT_EQ(crashed.signal, SIGSEGV);
  EXPECT_EQ(crashed.endDescription(), "access violation (SIGSEGV)");

  afm::WorkerLimits stall;
  stall.stallSeconds = 0.2;
  afm::WorkerOutcome stalled = afm::runInWorker(
    [](afm::WorkerChannel& c)
    {
      for (int i = 0; i < 3; ++i)
      {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        c.put('p', ""); // records keep the stall limit away
      }
      std::this_thread::sleep_for(std::chrono::seconds(30));
    },
    collect,
    stall);
  EXPECT_TRUE(stalled.stalled);
  EXPECT_FALSE(stalled.completed);

  afm::WorkerLimits total;
  total.totalSeconds = 0.3;
  afm::WorkerOutcome timedOut = afm::runInWorker(
    [](afm::WorkerChannel& c)
    {
      while (true)
      {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        c.put('p', "");
      }
    },
    collect,
    total);
  EXPECT_TRUE(timedOut.timedOut);

  // A receiver that throws ends the worker and passes the exception on.
  EXPECT_THROW(afm::runInWorker(
                 [](afm::WorkerChannel& c)
                 {
                   c.put('x', "");
                   std::this_thread::sleep_for(std::chrono::seconds(30));
                 },
                 [](char, std::string&) { throw std::runtime_error("bad record"); },
                 {}),
               std::runtime_error);
}
