#include "AdvancingFrontDriver.h"

#include "Operators.h"
#include "Recovery.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace afm
{
namespace
{
constexpr int maxRecoveries = 60;
constexpr int maxStalledRecoveries = 6;
constexpr int maxRecoveriesWithoutNewSmallest = 20;
constexpr double stepsPerElement = 3;
constexpr int candidatesTried = 8;
} // namespace

AdvancingFrontDriver::AdvancingFrontDriver(MeshState& state,
                                           const VolumeSizeField& sizes,
                                           const TetrahedralizeOptions& options,
                                           double enclosedVolume,
                                           const Confinement* confinement)
  : State(state)
  , Sizes(sizes)
  , Options(options)
  , EnclosedVolume(enclosedVolume)
  , Confine(confinement)
{
}

bool AdvancingFrontDriver::confined(const Move& move) const
{
  if (!Confine)
    return true;
  for (const Tet& t : move.tets)
    for (int n : t)
      if (!Confinement::strictlyInside(Confine->nodes,
                                       n == newNodePlaceholder ? move.newNode : State.points[n]))
        return false;
  return true;
}

void AdvancingFrontDriver::pushEdge(int u, int v)
{
  const int a = std::min(u, v), b = std::max(u, v);
  if (Confine &&
      !Confinement::strictlyInside(Confine->edges, 0.5 * (State.points[a] + State.points[b])))
    return;
  State.front.facesWithDirectedEdge(a, b, Scratch);
  for (int f : Scratch)
  {
    double angle = 0;
    const int g = State.front.partnerFace(f, a, b, &angle);
    if (g >= 0)
      Queue.push({ angle, f, g, a, b });
  }
}

void AdvancingFrontDriver::pushAllEdges()
{
  Queue = {};
  for (int f : State.front.liveFaces())
  {
    const Face& face = State.front.face(f);
    for (int i = 0; i < 3; ++i)
      if (face[i] < face[(i + 1) % 3]) // each edge once: from its face holding min -> max
        pushEdge(face[i], face[(i + 1) % 3]);
  }
}

void AdvancingFrontDriver::pushEdgesOfTetsFrom(int firstTet)
{
  for (int t = firstTet; t < static_cast<int>(State.tets.size()); ++t)
  {
    if (!State.tetAlive[t])
      continue;
    const Tet& tet = State.tets[t];
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        if (State.front.hasEdge(tet[i], tet[j]))
          pushEdge(tet[i], tet[j]);
  }
}

void AdvancingFrontDriver::pushEdgesAroundTetsFrom(int firstTet)
{
  std::vector<int> nodes;
  for (int t = firstTet; t < static_cast<int>(State.tets.size()); ++t)
    if (State.tetAlive[t])
      nodes.insert(nodes.end(), State.tets[t].begin(), State.tets[t].end());
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  std::vector<std::pair<int, int>> edges;
  for (int n : nodes)
    for (int f : State.front.facesAt(n))
    {
      const Face& face = State.front.face(f);
      for (int i = 0; i < 3; ++i)
        if (face[i] < face[(i + 1) % 3])
          edges.emplace_back(face[i], face[(i + 1) % 3]);
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  for (const auto& [a, b] : edges)
    pushEdge(a, b);
}

bool AdvancingFrontDriver::entryIsCurrent(const QueueEntry& entry) const
{
  return State.front.alive(entry.leftFace) && State.front.alive(entry.rightFace) &&
         State.front.partnerFace(entry.leftFace, entry.a, entry.b) == entry.rightFace;
}

bool AdvancingFrontDriver::advanceAtEdge(const FrontEdge& edge, int level)
{
  if (edge.c == edge.d)
    return false;
  CheckTolerances tolerances = checkTolerances(level);
  if (Confine)
    tolerances.maxDiggingAngle = checkTolerances(1).maxDiggingAngle;
  const auto& P = State.points;
  const double localSize = ((P[edge.a] - P[edge.b]).norm() + (P[edge.b] - P[edge.c]).norm() +
                            (P[edge.c] - P[edge.a]).norm() + (P[edge.a] - P[edge.d]).norm() +
                            (P[edge.d] - P[edge.b]).norm()) /
                           5.0;
  const double growth = std::max(1.0, Options.growthRate);
  const double targetSize =
    std::clamp(Sizes.sizeAt(0.5 * (P[edge.a] + P[edge.b])), 0.7 * localSize, growth * localSize);

  // Topological operators first: they close parts of the front.
  for (auto propose : { octahedralMove, localFinishingMove, trimmingMove })
    if (const auto move = propose(State, edge))
      if (confined(*move) && executeMove(State, *move, tolerances, localSize))
        return true;

  // Wedging or splitting against digging: the best quality wins. The buffers are reused: this
  // runs at every step.
  thread_local std::vector<Move> candidates;
  candidates.clear();
  for (auto propose : { wedgingMove, splittingMove })
    if (auto move = propose(State, edge))
      if (move->quality > 0)
        candidates.push_back(*move);
  if (edge.angle < tolerances.maxDiggingAngle)
    diggingMoves(State, edge, targetSize, candidates);
  thread_local std::vector<int> order;
  rankMoves(
    candidates, [](const Move& m) { return m.score; }, order);
  int tried = 0;
  for (int i : order)
  {
    const Move& move = candidates[i];
    if (move.quality <= tolerances.minQuality || !confined(move))
      continue;
    if (executeMove(State, move, tolerances, localSize))
      return true;
    if (++tried >= candidatesTried)
      break;
  }
  return false;
}

void AdvancingFrontDriver::reportProgress()
{
  if (Options.progress && EnclosedVolume > 0)
    Options.progress(std::clamp(State.meshedVolume() / EnclosedVolume, 0.0, 1.0));
}

TetrahedralizeResult::Status AdvancingFrontDriver::run()
{
  using Status = TetrahedralizeResult::Status;
  // Work budget: queue steps (each at most a few operator attempts) proportional to n log n,
  // n = front faces at the start plus the most elements the mesh has held so far. Normal runs
  // need fewer than 10 steps per element; recovery re-advances the cavities it opens, and the
  // budget bounds how often that may happen.
  const long long initialFaces = State.front.faceCount();
  auto workBudget = [&](long long peakTets)
  {
    const double n = static_cast<double>(initialFaces + peakTets);
    return static_cast<long long>(stepsPerElement * n * std::log2(n + 2.0)) + 60000LL;
  };
  long long peakTets = State.liveTetCount();
  long long steps = 0;
  int level = 0;
  int successesSinceFill = 0;
  // Per level, the tet count when the last pass at that level started (-1: no pass since the
  // start or the last recovery). A pass ends when every queued edge failed at that level, so a
  // later pass at the same level retries only the edges around elements built since then; the
  // others would fail the same way again. Recovery (which also removes elements) resets this.
  std::vector<int> lastPassStart(checkLevelCount, -1);
  int recoveries = 0;
  // Progress between recoveries: the front should be smaller each time the run gets stuck again.
  // `maxStalledRecoveries` recoveries in a row that do not achieve that (typically the same region
  // stuck in the same state again) make the run hopeless.
  int previousStuckFront = std::numeric_limits<int>::max();
  int smallestStuckFront = std::numeric_limits<int>::max();
  int sinceSmallest = 0;
  int stalled = 0;
  std::string reason;
  std::function<void(const std::string&)> trace;
  if (Options.message && Options.verbosity >= 2)
  {
    trace = [this](const std::string& m) { Options.message(2, m); };
  }
  Recovery recovery(State, Sizes, trace);
  pushAllEdges();
  lastPassStart[0] = static_cast<int>(State.tets.size());
  while (State.front.faceCount() > 0)
  {
    ++steps;
    if ((steps & 1023) == 0)
    {
      peakTets = std::max<long long>(peakTets, State.liveTetCount());
      if (steps > workBudget(peakTets))
      {
        reason = "the work budget of " + std::to_string(workBudget(peakTets)) +
                 " steps (n log n in the input and element count) ran out";
        break;
      }
      reportProgress();
    }
    if ((steps & 63) == 0 && Options.abortRequested && Options.abortRequested())
    {
      Message = "aborted on request";
      return Status::Aborted;
    }

    if (Queue.empty())
    {
      if (successesSinceFill > 0)
        level = std::max(0, level - 1);
      else if (Confine)
      {
        reason = "no front edge in the box can advance";
        break;
      }
      else if (level + 1 < checkLevelCount)
        ++level;
      else
      {
        // Stuck at the most relaxed checks: recover, unless recovery stopped making progress.
        const int front = State.front.faceCount();
        if (front < previousStuckFront)
          stalled = 0;
        else if (++stalled >= maxStalledRecoveries)
        {
          reason = "no progress in " + std::to_string(stalled) +
                   " recovery attempts in a row (the front, " + std::to_string(front) +
                   " faces, is stuck again at no fewer faces than the time before)";
          break;
        }
        previousStuckFront = front;
        // Cycles (stuck at 34 faces, rings removed, stuck at 42, closed to 34, ...) escape the
        // test above: the smallest stuck front must also improve now and then.
        if (front < smallestStuckFront)
        {
          smallestStuckFront = front;
          sinceSmallest = 0;
        }
        else if (++sinceSmallest >= maxRecoveriesWithoutNewSmallest)
        {
          reason = "no progress in " + std::to_string(sinceSmallest) +
                   " recovery attempts (the front was stuck at " +
                   std::to_string(smallestStuckFront) + " faces before and not below since)";
          break;
        }
        if (recoveries >= maxRecoveries)
        {
          reason =
            "the limit of " + std::to_string(maxRecoveries) + " recovery attempts was reached";
          break;
        }
        ++recoveries;
        if (!recovery.recover(stalled > 0))
        {
          reason = "no recovery step applies";
          break;
        }
        level = 0;
        std::fill(lastPassStart.begin(), lastPassStart.end(), -1);
      }
      successesSinceFill = 0;
      const int tetsNow = static_cast<int>(State.tets.size());
      if (lastPassStart[level] < 0)
        pushAllEdges();
      else
        pushEdgesAroundTetsFrom(lastPassStart[level]);
      lastPassStart[level] = tetsNow;
      if (Queue.empty())
        pushAllEdges(); // nothing changed since: retry everything (the level changes next time)
      continue;
    }
    const QueueEntry entry = Queue.top();
    Queue.pop();
    if (!entryIsCurrent(entry))
      continue;
    // A face's nodes never change, so the angle queued with the pair is still the edge's angle.
    const FrontEdge edge =
      State.front.edge(entry.leftFace, entry.a, entry.b, entry.rightFace, entry.angle);
    const int firstTet = static_cast<int>(State.tets.size());
    if (advanceAtEdge(edge, level))
    {
      Statistics.elementsAtLevel[level] += static_cast<long long>(State.tets.size()) - firstTet;
      ++successesSinceFill;
      pushEdgesOfTetsFrom(firstTet);
    }
  }
  reportProgress();
  Statistics.steps = steps;
  Statistics.recoveries = recoveries;
  if (Options.message && Options.verbosity >= 1)
  {
    std::ostringstream text;
    text << "driver: " << steps << " steps, " << State.liveTetCount() << " tets, " << recoveries
         << " recoveries, front " << State.front.faceCount();
    Options.message(1, text.str());
  }
  if (State.front.faceCount() == 0)
    return Status::Success;
  const int stuck = recovery.stuckNode();
  std::ostringstream s;
  s.precision(10);
  s << "the advancing front could not be closed: " << State.front.faceCount()
    << " front faces remain after " << recoveries << " recovery attempts and " << steps
    << " steps; " << reason;
  if (stuck >= 0)
  {
    const Eigen::Vector3d& p = State.points[stuck];
    s << "; stuck near node " << stuck << " at (" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  }
  Message = s.str();
  return Status::Failed;
}

} // namespace afm
