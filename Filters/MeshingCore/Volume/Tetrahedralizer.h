// Public interface of the edge-based advancing-front tetrahedralizer (Kim, Kwon, Chae, Shim 2002).
// Plain C++17 on Eigen; the VTK filter converts its arrays to and from these types.
#pragma once

#include "CheckTolerances.h"

#include <Eigen/Dense>

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace afm
{

/// A closed triangle surface, one or more shells.
struct SurfaceTriangulation
{
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> triangles; // oriented with outward normals (right-hand rule)
};

/// Which operator made a tetrahedron. Recovery marks elements made while the regular operators
/// were stuck (connection to a nearby node, or a Steiner point seen by a whole small cavity).
enum class Operator : int
{
  Trimming = 0,
  Wedging,
  Digging,
  Splitting,
  LocalFinishing,
  Octahedral,
  Recovery
};
constexpr int operatorCount = 7;
const char* operatorName(Operator);

// The interior growth rate every layer defaults to (the filter's GrowthRate property too).
constexpr double defaultVolumeGrowthRate = 1.2;

using SizeSamples = std::vector<std::pair<Eigen::Vector3d, double>>;

struct TetrahedralizeOptions
{
  double elementSize = 0; // 0: from the surface only; >0 caps the interior size
  double growthRate =
    defaultVolumeGrowthRate;            // largest ratio of neighbouring sizes into the interior
  std::function<void(double)> progress; // fraction 0..1, may be empty
  std::function<bool()> abortRequested; // polled; true => stop with status Aborted
  bool fallbackSizings = true;          // retry a stuck front with other sizings (see below)
  // A wanted size at any point (<= 0 or NaN: none), thread-safe; the interior size is the
  // smallest of it and the graded surface sizes, graded from it by growthRate too. May be empty.
  std::function<double(const Eigen::Vector3d&)> sizeField;
  // Points where sizeField is given (its data's points, with their sizes): the interior grades
  // from them as from the surface nodes, also where the field changes within a few elements.
  std::shared_ptr<const SizeSamples> sizeFieldSamples;
  // Diagnostics: message(level, text) for every level <= verbosity (1: the driver's totals per
  // run, 2: also each recovery step); called on the meshing thread, may be empty.
  int verbosity = 0;
  std::function<void(int, const std::string&)> message;
  // One solid on several threads (ParallelFront.h): a solid of at least two boxes' worth of
  // about tetsPerBox elements (<= 0: never) is first meshed in boxes on `threads` threads
  // (0: one per core). The mesh does not depend on `threads`; progress and abortRequested are
  // called on the calling thread only.
  int threads = 1;
  double tetsPerBox = 60000;
};

// What the advancing front did: how much the paper's operators did at the strict checks, how
// much needed relaxed checks, recovery or a fallback sizing.
struct AdvancingFrontStatistics
{
  // Elements built at each check level (0: strictest; see CheckTolerances.h), the ones
  // recovery later removed included; recovery's own elements are not in it.
  std::array<long long, checkLevelCount> elementsAtLevel{};
  long long steps = 0;       // front edges taken from the queue
  int recoveries = 0;        // recovery attempts (local removal, Steiner points)
  int fallbackRuns = 0;      // runs from the start again with a fallback sizing
  int boxes = 0;             // boxes the front advanced in on several threads (ParallelFront.h)
  long long boxElements = 0; // elements built in them (also counted at level 0)

  void add(const AdvancingFrontStatistics& other);
};

struct TetrahedralizeResult
{
  enum class Status
  {
    Success,
    InvalidInput,
    Failed,
    Aborted
  } status = Status::Failed;
  std::string message; // human readable; for errors names ids and coordinates
  // Non-empty when the requested sizing got stuck and a fallback sizing made the mesh (which).
  std::string warning;
  std::vector<Eigen::Vector3d> points;  // input points first, same indices, then new nodes
  std::vector<std::array<int, 4>> tets; // positively oriented: (p1-p0).((p2-p0)x(p3-p0)) > 0
  std::vector<Operator> tetOperator;    // which operator made each tet
  std::vector<std::array<int, 3>> remainingFront; // on failure, what was left
  AdvancingFrontStatistics statistics;            // of the run that gave the result
};

/// Validates the surface and fills it with tetrahedra. When the front gets stuck with the
/// requested sizing, the advancing front runs again from the start with fallback sizings
/// (faster grading, then interior elements no larger than the surface's) before it gives up;
/// `warning` then says which one made the mesh, and a failure's message lists every attempt.
TetrahedralizeResult tetrahedralize(const SurfaceTriangulation&, const TetrahedralizeOptions&);

} // namespace afm
