#include "ParallelFront.h"

#include "AdvancingFrontDriver.h"
#include "ParallelFor.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

namespace afm
{
namespace
{
// Boxes per solid at most: beyond this the walls between them cost more than the threads gain.
constexpr int maxBoxes = 512;

// What one box's run built, in the box's own node numbering: nodes below `copiedNodes` are
// the global nodes `globalNode[i]`, the others are new, in order.
struct BoxResult
{
  std::vector<int> globalNode;
  int copiedNodes = 0;
  std::vector<Eigen::Vector3d> newPoints;
  std::vector<Tet> tets;
  std::vector<Operator> tetOperator;
  std::vector<int> consumedFaces; // global ids of the copied faces the box's elements consumed
  std::vector<Face> newFaces;     // faces of its elements left on the front
  double volume = 0;              // of the elements
  AdvancingFrontStatistics statistics;
  bool aborted = false;
};

struct Grid
{
  Eigen::Vector3d origin;
  Eigen::Vector3d cell;
  std::array<int, 3> count{ 1, 1, 1 };
};

// Elements the sizes ask for: the enclosed volume times the mean over the extent of one over the
// volume of an element of the local size h. The front's elements average 0.7 of a regular
// tetrahedron's volume h^3 / (6 sqrt 2): 1.30 to 1.47 times the regular count on icosphere-5,
// torus-96 and a 150k-element CAD part.
double expectedElements(const Box& extent, const VolumeSizeField& sizes, double enclosedVolume)
{
  constexpr double elementVolumePerCube = 0.7 / (6 * 1.4142135623730951);
  constexpr int samples = 16;
  double sum = 0;
  for (int i = 0; i < samples; ++i)
    for (int j = 0; j < samples; ++j)
      for (int k = 0; k < samples; ++k)
      {
        const Eigen::Vector3d f((i + 0.5) / samples, (j + 0.5) / samples, (k + 0.5) / samples);
        const double h = sizes.sizeAt(extent.min + f.cwiseProduct(extent.max - extent.min));
        if (h > 0)
          sum += 1 / (elementVolumePerCube * h * h * h);
      }
  return enclosedVolume * sum / (samples * samples * samples);
}

// Cells of about equal sides, `boxes` of them over the extent (fewer along thin directions).
Grid gridOver(const Box& extent, int boxes)
{
  Grid grid;
  grid.origin = extent.min;
  const Eigen::Vector3d size = (extent.max - extent.min).cwiseMax(1e-300);
  std::array<bool, 3> split{ true, true, true };
  double side = 0;
  for (int round = 0; round < 3; ++round)
  {
    double volume = 1;
    int axes = 0;
    for (int k = 0; k < 3; ++k)
      if (split[k])
      {
        volume *= size[k];
        ++axes;
      }
    if (axes == 0)
      break;
    side = std::pow(volume / boxes, 1.0 / axes);
    bool changed = false;
    for (int k = 0; k < 3; ++k)
      if (split[k] && size[k] < side)
      {
        split[k] = false;
        changed = true;
      }
    if (!changed)
      break;
  }
  for (int k = 0; k < 3; ++k)
    grid.count[k] = split[k] ? std::max(1, static_cast<int>(std::lround(size[k] / side))) : 1;
  if (grid.count[0] * grid.count[1] * grid.count[2] < 2) // at least two: halve the longest side
  {
    int longest = 0;
    for (int k = 1; k < 3; ++k)
      if (size[k] > size[longest])
        longest = k;
    grid.count[longest] = 2;
  }
  for (int k = 0; k < 3; ++k)
    grid.cell[k] = size[k] / grid.count[k];
  return grid;
}

// Meshes what it can of the front inside one box, alone, from the state as the pass found it.
BoxResult meshBox(const MeshState& state,
                  const std::vector<int>& liveFaces,
                  const std::vector<Box>& faceBoxes,
                  const Box& cell,
                  const VolumeSizeField& sizes,
                  const TetrahedralizeOptions& options,
                  const std::function<bool()>& stopRequested)
{
  BoxResult out;
  const Eigen::Vector3d center = 0.5 * (cell.min + cell.max);
  // Half an element between the box's nodes and its walls: the fronts of two neighbouring boxes
  // stay at least an element apart. Only edges another element further in advance, so that the
  // elements at the box's walls are built as a layer (the front stops where edges leave the
  // inner box) rather than squeezed against a wall, and the layers left between the boxes are
  // one to three elements thick.
  const double local = sizes.sizeAt(center);
  const Box nodesInside = cell.inflated(-0.5 * local);
  const Box inside = nodesInside.inflated(-local);
  if (!(inside.min.array() < inside.max.array()).all())
    return out;

  // The checks look around an element as far as a few of its edge lengths, and no edge the box
  // builds is longer than the front's edges there or the sizes in it allow (grown by the
  // growth rate per layer): copy every face within twice that of the nodes' box.
  double longest = 0;
  for (std::size_t i = 0; i < liveFaces.size(); ++i)
    if (faceBoxes[i].overlaps(nodesInside))
    {
      const Face& f = state.front.face(liveFaces[i]);
      for (int k = 0; k < 3; ++k)
        longest = std::max(longest, (state.points[f[k]] - state.points[f[(k + 1) % 3]]).norm());
    }
  if (longest == 0)
    return out; // no front here
  const double halfDiagonal = 0.5 * (cell.max - cell.min).norm();
  const double largestSize =
    std::min(sizes.maximumSize(), local + 2 * sizes.slope() * halfDiagonal);
  const double longestEdge =
    1.5 * std::max(1.0, options.growthRate) * std::max(longest, largestSize);
  const Box reach = nodesInside.inflated(2 * longestEdge);

  std::vector<int> copied; // indices into liveFaces
  for (std::size_t i = 0; i < liveFaces.size(); ++i)
    if (faceBoxes[i].overlaps(reach))
      copied.push_back(static_cast<int>(i));
  for (int i : copied)
    for (int n : state.front.face(liveFaces[i]))
      out.globalNode.push_back(n);
  std::sort(out.globalNode.begin(), out.globalNode.end());
  out.globalNode.erase(std::unique(out.globalNode.begin(), out.globalNode.end()),
                       out.globalNode.end());
  out.copiedNodes = static_cast<int>(out.globalNode.size());
  auto localNode = [&out](int global)
  {
    return static_cast<int>(std::lower_bound(out.globalNode.begin(), out.globalNode.end(), global) -
                            out.globalNode.begin());
  };
  std::vector<Eigen::Vector3d> points;
  points.reserve(out.globalNode.size());
  for (int n : out.globalNode)
    points.push_back(state.points[n]);
  MeshState box(std::move(points));
  for (int i : copied)
  {
    const Face& f = state.front.face(liveFaces[i]);
    box.front.addFace({ localNode(f[0]), localNode(f[1]), localNode(f[2]) });
  }

  TetrahedralizeOptions boxOptions;
  boxOptions.growthRate = options.growthRate;
  boxOptions.abortRequested = stopRequested;
  const Confinement confinement{ nodesInside, inside };
  AdvancingFrontDriver driver(box, sizes, boxOptions, 0, &confinement);
  out.aborted = driver.run() == TetrahedralizeResult::Status::Aborted;
  out.statistics = driver.statistics();
  out.volume = box.meshedVolume();

  out.newPoints.assign(box.points.begin() + out.copiedNodes, box.points.end());
  for (std::size_t t = 0; t < box.tets.size(); ++t)
    if (box.tetAlive[t])
    {
      out.tets.push_back(box.tets[t]);
      out.tetOperator.push_back(box.tetOperator[t]);
    }
  const int copiedFaces = static_cast<int>(copied.size());
  for (int f = 0; f < copiedFaces; ++f)
    if (!box.front.alive(f))
      out.consumedFaces.push_back(liveFaces[copied[f]]);
  for (int f = copiedFaces; f < box.front.faceIdBound(); ++f)
    if (box.front.alive(f))
      out.newFaces.push_back(box.front.face(f));
  return out;
}

// Adds one box's elements, nodes and front changes to the state.
void merge(MeshState& state, const BoxResult& box)
{
  const int firstNew = static_cast<int>(state.points.size());
  for (const Eigen::Vector3d& p : box.newPoints)
    state.addPoint(p);
  auto global = [&](int local)
  { return local < box.copiedNodes ? box.globalNode[local] : firstNew + local - box.copiedNodes; };
  for (int f : box.consumedFaces)
    state.front.removeFace(f);
  for (const Face& f : box.newFaces)
    state.front.addFace({ global(f[0]), global(f[1]), global(f[2]) });
  for (std::size_t t = 0; t < box.tets.size(); ++t)
  {
    const Tet& tet = box.tets[t];
    state.recordTet({ global(tet[0]), global(tet[1]), global(tet[2]), global(tet[3]) },
                    box.tetOperator[t]);
  }
}
} // namespace

ParallelFrontReport advanceInBoxes(MeshState& state,
                                   const VolumeSizeField& sizes,
                                   const TetrahedralizeOptions& options,
                                   double enclosedVolume)
{
  ParallelFrontReport report;
  if (options.tetsPerBox <= 0 || state.front.faceCount() == 0)
    return report;
  const std::vector<int> faces = state.front.liveFaces();
  const Eigen::Vector3d& first = state.points[state.front.face(faces.front())[0]];
  Box extent{ first, first };
  for (int f : faces)
    for (int n : state.front.face(f))
      extent = extent.merged({ state.points[n], state.points[n] });
  const double expectedTets = expectedElements(extent, sizes, enclosedVolume);
  const int boxes =
    static_cast<int>(std::min<double>(maxBoxes, std::floor(expectedTets / options.tetsPerBox)));
  if (boxes < 2)
    return report;
  const Grid grid = gridOver(extent, boxes);
  const int threads = resolveThreadCount(options.threads);
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<bool> stop{ false };
  const std::function<bool()> stopRequested = [&]()
  {
    if (std::this_thread::get_id() == caller && !stop && options.abortRequested &&
        options.abortRequested())
      stop = true;
    return stop.load();
  };

  for (int pass = 0; pass < 3 && !stop; ++pass)
  {
    // The second pass's walls run through the middle of the first pass's boxes; what is left
    // after it lies along lines where the walls of both passes cross, which the third pass's
    // walls, a quarter box further, do not follow (970k-tet sphere: 11% of the elements left
    // for the single front after two passes, 2.5% after three).
    const double shift = pass == 0 ? 0.0 : pass == 1 ? 0.5 : 0.25;
    std::vector<Box> cells;
    std::array<int, 3> count;
    for (int k = 0; k < 3; ++k)
      count[k] = grid.count[k] + (pass > 0 && grid.count[k] > 1 ? 1 : 0);
    for (int i = 0; i < count[0]; ++i)
      for (int j = 0; j < count[1]; ++j)
        for (int k = 0; k < count[2]; ++k)
        {
          const std::array<int, 3> index{ i, j, k };
          Box cell;
          for (int a = 0; a < 3; ++a)
          {
            const double s = grid.count[a] > 1 ? shift : 0.0;
            // The outer cells reach a cell beyond the extent: nothing is cut off there.
            cell.min[a] = index[a] == 0 ? extent.min[a] - grid.cell[a]
                                        : grid.origin[a] + (index[a] - s) * grid.cell[a];
            cell.max[a] = index[a] == count[a] - 1
                            ? extent.max[a] + grid.cell[a]
                            : grid.origin[a] + (index[a] + 1 - s) * grid.cell[a];
          }
          cells.push_back(cell);
        }
    const std::vector<int> liveFaces = state.front.liveFaces();
    std::vector<Box> faceBoxes(liveFaces.size());
    for (std::size_t i = 0; i < liveFaces.size(); ++i)
      faceBoxes[i] = state.front.faceBox(liveFaces[i]);

    std::vector<BoxResult> results(cells.size());
    std::atomic<double> meshed{ state.meshedVolume() };
    parallelForEachItem(
      cells.size(),
      threads,
      [&](std::size_t c)
      {
        results[c] = meshBox(state, liveFaces, faceBoxes, cells[c], sizes, options, stopRequested);
        double before = meshed.load();
        while (!meshed.compare_exchange_weak(before, before + results[c].volume))
        {
        }
        if (std::this_thread::get_id() == caller && options.progress && enclosedVolume > 0)
          options.progress(std::clamp(meshed.load() / enclosedVolume, 0.0, 1.0));
      },
      stopRequested);
    for (const BoxResult& result : results)
    {
      merge(state, result);
      report.tets += static_cast<long long>(result.tets.size());
      report.statistics.add(result.statistics);
      report.boxes += result.tets.empty() ? 0 : 1;
    }
    if (options.progress && enclosedVolume > 0)
      options.progress(std::clamp(state.meshedVolume() / enclosedVolume, 0.0, 1.0));
  }
  report.aborted = stop;
  return report;
}

} // namespace afm
