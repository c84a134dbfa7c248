// Property test of tetrahedralize() (issue 7): 500 random closed surfaces from a fixed seed
// (RandomSurfaces.h: perturbed icospheres and tori, convex hulls, nested shells, very uneven
// triangle sizes, near-degenerate configurations). Every case must end in Success with a mesh that
// passes checkMesh() (exact orientation, conforming faces, boundary = input, every input point
// used, volume to 1e-9), or in a non-Success status with a message. A case has a time budget
// (20 s CPU) through abortRequested; running out of it counts as a hang. The distribution of the
// statuses per family is printed.
//
//   AFM_PROPERTY_CASE=family:index  runs that case only (e.g. "torus:12"), printing its outcome
//   AFM_PROPERTY_DUMP=directory     writes the input and mesh of every case that is not a Success
//   AFM_PROPERTY_CASES=N            runs only the first N cases of each family (for slow builds,
//                                   e.g. with sanitizers); the default runs all 500
//   AFM_PROPERTY_SEED=S             draws the cases from seed S instead of the fixed one (to look
//                                   for new failures; the known failures apply to the fixed seed)
#include "LegacyVtkWriter.h"
#include "MeshValidation.h"
#include "RandomSurfaces.h"
#include "SurfaceValidation.h"
#include "SyntheticSurfaces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

using namespace afm;
using namespace afm::testing;
using Status = TetrahedralizeResult::Status;

namespace
{
constexpr std::uint64_t propertySeed = 20020007;
constexpr double budgetSeconds = 20;

// Valid closed surfaces of this seed that end in Failed: robustness defects of the core not fixed
// yet (see the README of Volume/). They are reported on every run; any other case that fails is a
// regression and fails the test, and a listed case that succeeds is reported so that the list
// shrinks. A hang, a crash or an invalid mesh fails the test for every case, listed or not.
// Cases of the fixed seed that end in Failed (with a clear message); none at present. (torus:42,
// a thin stretched torus whose front gets stuck with the default sizing, meshes with the
// fallback sizing: see FallbackSizingMeshesAStuckTorus.)
const std::set<std::string> knownFailures = {};

const char* statusName(Status s)
{
  switch (s)
  {
    case Status::Success:
      return "Success";
    case Status::InvalidInput:
      return "InvalidInput";
    case Status::Failed:
      return "Failed";
    case Status::Aborted:
      return "Aborted";
  }
  return "?";
}

struct Outcome
{
  Status status = Status::Failed;
  std::string message;
  double seconds = 0;    // wall clock (the budget)
  double cpuSeconds = 0; // this process's CPU time
  MeshReport report;
  std::string problem; // empty when the case passes the property
};

Outcome runCase(const RandomCase& c)
{
  Outcome o;
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpuStart = std::clock();
  // The budget is CPU time, so that a loaded machine does not turn a slow case into a "hang";
  // a wall-clock limit of five budgets backs it up.
  const auto deadline = start + std::chrono::duration<double>(5 * budgetSeconds);
  TetrahedralizeOptions options;
  // AFM_PROPERTY_TETS_PER_BOX=N: every case of at least 2 N elements is first meshed in boxes
  // of about N on two threads (ParallelFront), as large solids are.
  if (const char* perBox = std::getenv("AFM_PROPERTY_TETS_PER_BOX"))
  {
    options.tetsPerBox = std::atof(perBox);
    options.threads = 2;
  }
  options.abortRequested = [deadline, cpuStart]()
  {
    return static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC > budgetSeconds ||
           std::chrono::steady_clock::now() > deadline;
  };
  const TetrahedralizeResult result = tetrahedralize(c.surface, options);
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  o.cpuSeconds = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;
  o.status = result.status;
  o.message = result.message;
  o.report = checkMesh(c.reference, result);
  std::ostringstream problem;
  switch (result.status)
  {
    case Status::Success:
      if (!o.report.valid())
        problem << "invalid mesh: " << o.report.summary();
      else if (!result.remainingFront.empty())
        problem << "Success with " << result.remainingFront.size() << " front faces left";
      break;
    case Status::Aborted:
      problem << "hang: still running after the budget of " << budgetSeconds << " s CPU";
      break;
    case Status::InvalidInput:
      // The generators build valid surfaces: this is a false rejection (or a generator bug,
      // which the reference check below tells apart).
      problem << "valid surface rejected: " << result.message;
      break;
    case Status::Failed:
      if (result.message.empty())
        problem << "Failed without a message";
      // What was built must still be valid elements: positive and not overlapping.
      if (o.report.badTets || o.report.nonPositive || o.report.facesSharedByMoreThanTwo ||
          o.report.facesSameSide)
        problem << "Failed with invalid partial elements: " << o.report.summary();
      break;
  }
  if (result.status != Status::Success && result.message.empty())
    problem << " (empty message)";
  o.problem = problem.str();
  return o;
}

void dump(const RandomCase& c)
{
  const char* directory = std::getenv("AFM_PROPERTY_DUMP");
  if (!directory)
    return;
  const std::string base = std::string(directory) + "/" + c.family + "_" + std::to_string(c.index);
  writeSurfaceVtk(base + "_surface.vtk", c.surface);
  TetrahedralizeOptions options;
  const auto deadline =
    std::chrono::steady_clock::now() + std::chrono::duration<double>(budgetSeconds);
  options.abortRequested = [deadline]() { return std::chrono::steady_clock::now() > deadline; };
  const TetrahedralizeResult result = tetrahedralize(c.surface, options);
  writeTetrahedraVtk(base + "_mesh.vtk", result);
  SurfaceTriangulation front;
  front.points = result.points;
  front.triangles = result.remainingFront;
  writeSurfaceVtk(base + "_front.vtk", front);
}

struct Tally
{
  int cases = 0, triangles = 0, maxTriangles = 0;
  std::map<Status, int> statuses;
  double seconds = 0, maxSeconds = 0, cpuSeconds = 0;
  long long tets = 0;
};
} // namespace

// One test per family (500 cases in all), so that ctest runs the families side by side.
class RandomSurfaceFamily : public ::testing::TestWithParam<std::string>
{
};

std::vector<std::string> familyNames()
{
  std::vector<std::string> names;
  for (const RandomFamily& family : randomFamilies())
    names.emplace_back(family.name);
  return names;
}

TEST_P(RandomSurfaceFamily, EveryCaseMeshesValidly)
{
  std::string onlyFamily = GetParam();
  int onlyIndex = -1;
  if (const char* only = std::getenv("AFM_PROPERTY_CASE"))
  {
    const std::string s(only);
    const auto colon = s.find(':');
    if (s.substr(0, colon) != onlyFamily)
      GTEST_SKIP() << "AFM_PROPERTY_CASE selects another family";
    onlyIndex = colon == std::string::npos ? -1 : std::atoi(s.c_str() + colon + 1);
  }
  std::uint64_t seed = propertySeed;
  if (const char* s = std::getenv("AFM_PROPERTY_SEED"))
    seed = std::strtoull(s, nullptr, 10);
  const std::set<std::string> known =
    seed == propertySeed ? knownFailures : std::set<std::string>{};
  int casesPerFamily = -1; // all
  if (const char* n = std::getenv("AFM_PROPERTY_CASES"))
    casesPerFamily = std::max(0, std::atoi(n));
  std::map<std::string, Tally> tallies;
  std::vector<std::string> failures, problems;
  int total = 0;
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpuStart = std::clock();
  for (const RandomFamily& family : randomFamilies())
  {
    if (onlyFamily != family.name)
      continue;
    for (int i = 0; i < family.cases; ++i)
    {
      if (onlyIndex >= 0 && i != onlyIndex)
        continue;
      if (casesPerFamily >= 0 && i >= casesPerFamily)
        break;
      const RandomCase c = randomCase(family.name, i, seed);
      const std::string name = c.family + ":" + std::to_string(i) + " (" + c.description + ", " +
                               std::to_string(c.surface.triangles.size()) + " triangles)";
      // The generators' own contract: a valid closed surface whose reference orientation needs
      // no flipping (so the volume check compares with the right volume).
      const SurfaceValidation check = validateSurface(c.reference);
      if (!check.surface || check.surface->flippedShells != 0)
        ADD_FAILURE() << "generator bug in " << name << ": "
                      << (check.surface ? "reference shells flipped" : check.error);
      const Outcome o = runCase(c);
      ++total;
      Tally& t = tallies[family.name];
      ++t.cases;
      ++t.statuses[o.status];
      t.triangles += static_cast<int>(c.surface.triangles.size());
      t.maxTriangles = std::max(t.maxTriangles, static_cast<int>(c.surface.triangles.size()));
      t.seconds += o.seconds;
      t.cpuSeconds += o.cpuSeconds;
      t.maxSeconds = std::max(t.maxSeconds, o.seconds);
      t.tets += o.report.tets;
      if (onlyIndex >= 0)
        std::cout << name << ": " << statusName(o.status) << " in " << o.seconds
                  << " s: " << o.message << "; " << o.report.summary() << std::endl;
      if (o.status != Status::Success)
      {
        failures.push_back(name + ": " + statusName(o.status) + ": " + o.message);
        dump(c);
      }
      if (!o.problem.empty())
      {
        problems.push_back(name + ": " + o.problem);
        ADD_FAILURE() << name << ": " << o.problem;
      }
      const std::string id = c.family + ":" + std::to_string(i);
      if (o.status == Status::Failed)
      {
        // A valid closed surface that could not be meshed: a robustness defect.
        if (known.count(id))
          std::cout << "known robustness defect, " << name << ": " << o.message << "\n";
        else
          ADD_FAILURE() << name << " Failed (not a known failure): " << o.message;
      }
      else if (known.count(id))
        std::cout << "listed as a known failure but now " << statusName(o.status) << ": " << id
                  << " (remove it from knownFailures)\n";
    }
  }
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double cpuSeconds = static_cast<double>(std::clock() - cpuStart) / CLOCKS_PER_SEC;

  std::cout << "\nProperty test, seed " << seed << ": " << total << " cases in "
            << std::setprecision(3) << seconds << " s wall clock, " << cpuSeconds
            << " s CPU (generation and checks included)\n";
  std::cout << std::left << std::setw(12) << "family" << std::right << std::setw(6) << "cases"
            << std::setw(9) << "Success" << std::setw(9) << "Failed" << std::setw(9) << "Invalid"
            << std::setw(9) << "Aborted" << std::setw(10) << "mean tri" << std::setw(9) << "max tri"
            << std::setw(10) << "tets" << std::setw(9) << "time s" << std::setw(9) << "max s"
            << "\n";
  for (const auto& [name, t] : tallies)
  {
    auto count = [&](Status s)
    {
      auto it = t.statuses.find(s);
      return it == t.statuses.end() ? 0 : it->second;
    };
    std::cout << std::left << std::setw(12) << name << std::right << std::setw(6) << t.cases
              << std::setw(9) << count(Status::Success) << std::setw(9) << count(Status::Failed)
              << std::setw(9) << count(Status::InvalidInput) << std::setw(9)
              << count(Status::Aborted) << std::setw(10) << t.triangles / std::max(1, t.cases)
              << std::setw(9) << t.maxTriangles << std::setw(10) << t.tets << std::setw(9)
              << std::setprecision(3) << t.seconds << std::setw(9) << t.maxSeconds << std::setw(8)
              << t.cpuSeconds << "\n";
  }
  std::cout << "Not Success (" << failures.size() << "):\n";
  for (const auto& f : failures)
    std::cout << "  " << f << "\n";
  std::cout << "Property violations (" << problems.size() << "):\n";
  for (const auto& p : problems)
    std::cout << "  " << p << "\n";
  std::cout << std::flush;
}

INSTANTIATE_TEST_SUITE_P(RandomSurfaces,
                         RandomSurfaceFamily,
                         ::testing::ValuesIn(familyNames()),
                         [](const ::testing::TestParamInfo<std::string>& family)
                         { return family.param; });

// The checker used above must be able to fail: every kind of defect in a small mesh is caught.
TEST(MeshChecker, RejectsBrokenMeshes)
{
  const SurfaceTriangulation cube = subdividedCube(2);
  const TetrahedralizeResult good = tetrahedralize(cube, TetrahedralizeOptions{});
  ASSERT_EQ(good.status, Status::Success) << good.message;
  ASSERT_TRUE(checkMesh(cube, good).valid()) << checkMesh(cube, good).summary();
  ASSERT_GT(good.tets.size(), 4u);

  {
    TetrahedralizeResult m = good; // one tet inverted
    std::swap(m.tets[0][0], m.tets[0][1]);
    const MeshReport r = checkMesh(cube, m);
    EXPECT_FALSE(r.valid());
    EXPECT_EQ(r.nonPositive, 1);
    EXPECT_GT(r.relativeVolumeError, 1e-9);
  }
  {
    TetrahedralizeResult m = good; // one tet missing: a hole
    m.tets.erase(m.tets.begin() + 2);
    m.tetOperator.erase(m.tetOperator.begin() + 2);
    const MeshReport r = checkMesh(cube, m);
    EXPECT_FALSE(r.valid());
    EXPECT_GT(r.boundaryFacesNotInInput + r.inputTrianglesNotOnce, 0);
    EXPECT_GT(r.relativeVolumeError, 1e-9);
  }
  {
    TetrahedralizeResult m = good; // one tet twice: overlap
    m.tets.push_back(m.tets[3]);
    m.tetOperator.push_back(m.tetOperator[3]);
    const MeshReport r = checkMesh(cube, m);
    EXPECT_FALSE(r.valid());
    EXPECT_GT(r.facesSharedByMoreThanTwo + r.facesSameSide, 0);
  }
  {
    TetrahedralizeResult m = good; // an index out of range and a repeated index
    m.tets[1][2] = static_cast<int>(m.points.size());
    m.tets[2][3] = m.tets[2][0];
    const MeshReport r = checkMesh(cube, m);
    EXPECT_FALSE(r.valid());
    EXPECT_EQ(r.badTets, 2);
  }
  {
    TetrahedralizeResult m = good; // an input point moved
    m.points[0].x() += 1e-3;
    EXPECT_FALSE(checkMesh(cube, m).valid());
    EXPECT_EQ(checkMesh(cube, m).movedInputPoints, 1);
  }
  {
    // Input point 0 replaced in every tet by a copy at the same place: the input point is unused
    // and the faces at it are not the input triangles.
    TetrahedralizeResult m = good;
    m.points.push_back(m.points[0]);
    for (auto& tet : m.tets)
      for (int& n : tet)
        if (n == 0)
          n = static_cast<int>(m.points.size()) - 1;
    const MeshReport r = checkMesh(cube, m);
    EXPECT_FALSE(r.valid());
    EXPECT_EQ(r.unusedInputPoints, 1);
    EXPECT_GT(r.inputTrianglesNotOnce, 0);
  }
  {
    // An interior node pushed out through the boundary: orientation or volume must catch it.
    TetrahedralizeResult m = good;
    ASSERT_GT(m.points.size(), cube.points.size()) << "the 2x2 cube mesh has an interior node";
    m.points.back() += Eigen::Vector3d(5, 5, 5);
    EXPECT_FALSE(checkMesh(cube, m).valid());
  }
  {
    TetrahedralizeResult m = good; // operator tags missing
    m.tetOperator.pop_back();
    EXPECT_FALSE(checkMesh(cube, m).valid());
  }
}

// The generators are deterministic: the same seed gives the same surface.
TEST(RandomSurfaces, GeneratorsAreDeterministic)
{
  for (const RandomFamily& family : randomFamilies())
    for (int i : { 0, 7 })
    {
      const RandomCase a = randomCase(family.name, i, propertySeed);
      const RandomCase b = randomCase(family.name, i, propertySeed);
      EXPECT_EQ(a.description, b.description);
      ASSERT_EQ(a.surface.points.size(), b.surface.points.size());
      for (std::size_t p = 0; p < a.surface.points.size(); ++p)
        EXPECT_EQ(a.surface.points[p], b.surface.points[p]);
      EXPECT_EQ(a.surface.triangles, b.surface.triangles);
    }
}

// A thin stretched torus (tube about two elements across) on which the front gets stuck with the
// default sizing: the fallback with interior elements no larger than the surface's meshes it,
// and says so.
TEST(RandomSurfaces, FallbackSizingMeshesAStuckTorus)
{
  const RandomCase c = randomCase("torus", 42, propertySeed);
  TetrahedralizeOptions requestedOnly;
  requestedOnly.fallbackSizings = false;
  const TetrahedralizeResult stuck = tetrahedralize(c.surface, requestedOnly);
  ASSERT_EQ(stuck.status, Status::Failed) << "the case no longer needs a fallback: pick another";
  EXPECT_TRUE(stuck.warning.empty());

  const TetrahedralizeResult result = tetrahedralize(c.surface, TetrahedralizeOptions());
  ASSERT_EQ(result.status, Status::Success) << result.message;
  EXPECT_NE(result.warning.find("got stuck with the requested sizing"), std::string::npos)
    << result.warning;
  EXPECT_NE(result.warning.find("interior elements no larger than"), std::string::npos)
    << result.warning;
  const MeshReport report = checkMesh(c.reference, result);
  EXPECT_TRUE(report.valid()) << report.summary();
}
