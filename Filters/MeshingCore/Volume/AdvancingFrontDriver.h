// The meshing loop: front edges are taken sharpest first from a priority queue; at each edge the
// operators propose elements and the first that passes the checks is built. When the queue runs
// dry without progress the checks are relaxed one level; past the last level the recovery steps
// run. Every loop is bounded.
#pragma once

#include "MeshState.h"
#include "Move.h"
#include "Tetrahedralizer.h"
#include "VolumeSizeField.h"

#include <queue>
#include <string>

namespace afm
{

/// Keeps a run inside a box (ParallelFront): only front edges with their midpoint in `edges`
/// advance, every node of every element built lies strictly inside `nodes` (which holds
/// `edges`), so runs in disjoint `nodes` boxes build disjoint elements. The checks stay at the
/// strictest level (digging also at flat edges, as level 1 allows, so that a fine flat surface
/// can start) and nothing is recovered: the run ends when no front edge can advance.
struct Confinement
{
  Box nodes;
  Box edges;
  static bool strictlyInside(const Box& box, const Eigen::Vector3d& p)
  {
    return (box.min.array() < p.array()).all() && (p.array() < box.max.array()).all();
  }
};

class AdvancingFrontDriver
{
public:
  AdvancingFrontDriver(MeshState& state,
                       const VolumeSizeField& sizes,
                       const TetrahedralizeOptions& options,
                       double enclosedVolume,
                       const Confinement* confinement = nullptr);

  /// Runs until the front is empty, the run is aborted, or it cannot continue.
  TetrahedralizeResult::Status run();
  /// Why the run failed, with the location.
  const std::string& message() const { return Message; }
  /// What the run did (after run()).
  const AdvancingFrontStatistics& statistics() const { return Statistics; }

  /// One attempt at the given front edge with the tolerances of `level`; true if it built elements.
  bool advanceAtEdge(const FrontEdge& edge, int level);

private:
  struct QueueEntry
  {
    double angle;
    int leftFace, rightFace, a, b;
    bool operator>(const QueueEntry& other) const { return angle > other.angle; }
  };
  void pushEdge(int u, int v);
  void pushAllEdges();
  void pushEdgesOfTetsFrom(int firstTet);
  /// The front edges of all front faces at the nodes of the live tets from `firstTet` on.
  void pushEdgesAroundTetsFrom(int firstTet);
  bool entryIsCurrent(const QueueEntry& entry) const;
  bool confined(const Move& move) const;
  void reportProgress();

  MeshState& State;
  const VolumeSizeField& Sizes;
  const TetrahedralizeOptions& Options;
  double EnclosedVolume;
  const Confinement* Confine;
  std::priority_queue<QueueEntry, std::vector<QueueEntry>, std::greater<QueueEntry>> Queue;
  std::vector<int> Scratch;
  std::string Message;
  AdvancingFrontStatistics Statistics;
};

} // namespace afm
