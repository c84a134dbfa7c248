// The meshing loop: front edges are taken sharpest first from a priority queue; at each edge the
// operators propose elements and the first that passes the checks is built. When the queue runs
// dry without progress the checks are relaxed one level; past the last level the recovery steps
// run. Every loop is bounded.
#pragma once

#include "MeshState.h"
#include "Tetrahedralizer.h"
#include "VolumeSizeField.h"

#include <queue>
#include <string>

namespace afm
{

class AdvancingFrontDriver
{
public:
  AdvancingFrontDriver(MeshState& state,
                       const VolumeSizeField& sizes,
                       const TetrahedralizeOptions& options,
                       double enclosedVolume);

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
  void reportProgress();

  MeshState& State;
  const VolumeSizeField& Sizes;
  const TetrahedralizeOptions& Options;
  double EnclosedVolume;
  std::priority_queue<QueueEntry, std::vector<QueueEntry>, std::greater<QueueEntry>> Queue;
  std::vector<int> Scratch;
  std::string Message;
  AdvancingFrontStatistics Statistics;
};

} // namespace afm
