#include "AdvancingFrontDriver.h"

#include "Operators.h"
#include "Recovery.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace afm
{
namespace
{
constexpr int maxRecoveries = 60;
constexpr int candidatesTried = 8;
} // namespace

AdvancingFrontDriver::AdvancingFrontDriver(MeshState& state,
                                           const VolumeSizeField& sizes,
                                           const TetrahedralizeOptions& options,
                                           double enclosedVolume)
  : State(state)
  , Sizes(sizes)
  , Options(options)
  , EnclosedVolume(enclosedVolume)
{
}

void AdvancingFrontDriver::pushEdge(int u, int v)
{
  const int a = std::min(u, v), b = std::max(u, v);
  State.front.facesWithDirectedEdge(a, b, Scratch);
  const std::vector<int> left = Scratch;
  for (int f : left)
  {
    const int g = State.front.partnerFace(f, a, b);
    if (g < 0)
      continue;
    const FrontEdge edge = State.front.edge(f, a, b, g);
    Queue.push({ edge.angle, f, g, a, b });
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

bool AdvancingFrontDriver::entryIsCurrent(const QueueEntry& entry) const
{
  return State.front.alive(entry.leftFace) && State.front.alive(entry.rightFace) &&
         State.front.partnerFace(entry.leftFace, entry.a, entry.b) == entry.rightFace;
}

bool AdvancingFrontDriver::advanceAtEdge(const FrontEdge& edge, int level)
{
  if (edge.c == edge.d)
    return false;
  const CheckTolerances tolerances = checkTolerances(level);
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
      if (executeMove(State, *move, tolerances, localSize))
        return true;

  // Wedging or splitting against digging: the best quality wins.
  std::vector<Move> candidates;
  for (auto propose : { wedgingMove, splittingMove })
    if (auto move = propose(State, edge))
      if (move->quality > 0)
        candidates.push_back(std::move(*move));
  if (edge.angle < tolerances.maxDiggingAngle)
    for (Move& move : diggingMoves(State, edge, targetSize))
      candidates.push_back(std::move(move));
  std::stable_sort(candidates.begin(),
                   candidates.end(),
                   [](const Move& x, const Move& y) { return x.score > y.score; });
  int tried = 0;
  for (const Move& move : candidates)
  {
    if (move.quality <= tolerances.minQuality)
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
  // A generous bound on the loop: many times the element count the size field implies (about
  // 8.5 regular tetrahedra per h^3).
  const double smallest = std::max(Sizes.minimumSize(), 1e-300);
  const double expectedTets =
    std::min(1e9, 8.5 * EnclosedVolume / (smallest * smallest * smallest));
  const long long maxSteps =
    64LL * (State.front.faceCount() + static_cast<long long>(expectedTets)) + 1000000LL;
  long long steps = 0;
  int level = 0;
  int successesSinceFill = 0;
  int recoveries = 0;
  Recovery recovery(State, Sizes);
  pushAllEdges();
  while (State.front.faceCount() > 0)
  {
    if (++steps > maxSteps)
    {
      Message = "gave up after " + std::to_string(maxSteps) + " steps with " +
                std::to_string(State.front.faceCount()) + " front faces left";
      return Status::Failed;
    }
    if (steps % 64 == 0 && Options.abortRequested && Options.abortRequested())
    {
      Message = "aborted on request";
      return Status::Aborted;
    }
    if (steps % 1024 == 0)
      reportProgress();

    if (Queue.empty())
    {
      if (successesSinceFill > 0)
        level = std::max(0, level - 1);
      else if (level + 1 < checkLevelCount)
        ++level;
      else
      {
        // Stuck at the most relaxed checks: recover.
        if (++recoveries > maxRecoveries)
          break;
        if (!recovery.recover())
          break;
        level = 0;
      }
      successesSinceFill = 0;
      pushAllEdges();
      continue;
    }
    const QueueEntry entry = Queue.top();
    Queue.pop();
    if (!entryIsCurrent(entry))
      continue;
    const FrontEdge edge = State.front.edge(entry.leftFace, entry.a, entry.b, entry.rightFace);
    const int firstTet = static_cast<int>(State.tets.size());
    if (advanceAtEdge(edge, level))
    {
      ++successesSinceFill;
      pushEdgesOfTetsFrom(firstTet);
    }
  }
  reportProgress();
  if (State.front.faceCount() == 0)
    return Status::Success;
  const int stuck = recovery.stuckNode();
  const Eigen::Vector3d& p = State.points[stuck];
  std::ostringstream s;
  s.precision(10);
  s << "the advancing front could not be closed: " << State.front.faceCount()
    << " front faces remain after " << recoveries << " recovery attempts; stuck near node " << stuck
    << " at (" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  Message = s.str();
  return Status::Failed;
}

} // namespace afm
