#include "CurvedMeshRepair.h"

#include "ParallelFor.h"
#include "QuadraticTetJacobian.h"
#include "Quality.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

// Strategy, in order of preference (each step only accepts changes that make no valid element
// invalid, so the number of invalid elements never grows):
//  1. Curvature propagation. Inversions next to a curved boundary come from interior edges left
//     straight while the boundary edges beside them bend: the boundary bulge is pushed into the
//     element. The bend of every mid-node (its offset from the straight midpoint over the squared
//     edge length, as a sagitta scales at a given curvature) is extended into the free mid-nodes
//     around the invalid elements as a discrete harmonic field (Jacobi sweeps of the mean over the
//     mid-nodes sharing an element), applied across each edge only, as one block (full, half,
//     quarter).
//  2. Local optimization. For each still-invalid element, pattern search (gradient step from finite
//     differences, then the six axis steps, halving on failure) over its free nodes, then over the
//     free nodes of the elements sharing a corner with it. A move is accepted only when no valid
//     element around the moved nodes becomes invalid and the sorted scores of those elements
//     improve lexicographically (the worst first: "never reduce the worst validity nearby") or the
//     number of invalid ones drops. Score: the scaled Jacobian for valid elements (> 0), the
//     normalized minimum Bezier coefficient for invalid ones (<= 0), so raising it drives the
//     certified bound positive. A moved free corner carries its free edge mid-nodes by half its
//     displacement, so the moved edges keep their curvature. No node gets farther than half the
//     mean edge length around it from its input position, and no corner tetrahedron gets a
//     dihedral angle below both its own smallest one and kCornerDihedralFloorDegrees: a valid
//     curved element on a sliver is no repair (moving corners so had made 0.24 degree slivers).
//  3. Straightening (last resort, optional). A fixed mid-node of a still-invalid element is moved
//     to its straight midpoint, the free nodes around it are reset to their input and step 2 is
//     re-run there; kept only if fewer elements are invalid (or the element improved and nothing
//     valid broke). This also removes boundary mid-nodes that are simply wrong.
//  4. Straight-sided elements (the guarantee, with straightening): whatever is still invalid gets
//     all its mid-nodes at their straight midpoints, spreading to the elements that breaks.
// Mid-nodes shared by two different edges (or used as a corner) are broken input: never moved, and
// their elements are left invalid rather than distorting the mesh around them.
// Deterministic: every loop runs in index order, all work is bounded; the verdicts on the whole
// mesh (at the start and the end) are computed per element on `threads` threads.

namespace afm
{
namespace
{

using Eigen::Vector3d;

const int kEdgeEnds[6][2] = { { 0, 1 }, { 1, 2 }, { 2, 0 }, { 0, 3 }, { 1, 3 }, { 2, 3 } };
const size_t kMinTetsPerThread = 2048;

// Sorted lists of ints, one per node, in one array: list n is ids[offsets[n] .. offsets[n+1]).
class NodeLists
{
public:
  struct Range
  {
    const int* first;
    const int* last;
    const int* begin() const { return first; }
    const int* end() const { return last; }
  };

  NodeLists() = default;
  // `pairs(add)` calls add(node, value) for every entry, the same ones each time (it runs twice:
  // to count, then to fill); repeated values of a node are kept once.
  template<class Pairs>
  NodeLists(size_t nodes, Pairs pairs)
    : offsets_(nodes + 1, 0)
  {
    pairs([this](int n, int) { ++offsets_[n + 1]; });
    for (size_t n = 0; n < nodes; ++n)
      offsets_[n + 1] += offsets_[n];
    ids_.resize(offsets_[nodes]);
    std::vector<int> next(offsets_.begin(), offsets_.end() - 1);
    pairs([&](int n, int value) { ids_[next[n]++] = value; });
    int kept = 0;
    for (size_t n = 0; n < nodes; ++n)
    {
      const auto first = ids_.begin() + offsets_[n], last = ids_.begin() + offsets_[n + 1];
      std::sort(first, last);
      offsets_[n] = kept;
      kept = int(std::move(first, std::unique(first, last), ids_.begin() + kept) - ids_.begin());
    }
    offsets_[nodes] = kept;
    ids_.resize(size_t(kept));
  }

  Range operator[](int n) const
  {
    return { ids_.data() + offsets_[n], ids_.data() + offsets_[n + 1] };
  }

private:
  std::vector<int> offsets_, ids_;
};

struct Move
{
  int node;
  Vector3d position;
};

class Repairer
{
public:
  // `valid`: every element's verdict on its own (initialVerdict), the one part of the repair that
  // sees the whole mesh.
  Repairer(std::vector<Vector3d>& points,
           const std::vector<std::array<int, 10>>& tets,
           const std::vector<bool>& fixed,
           std::vector<char> valid,
           int threads)
    : threads_(threads)
    , points_(points)
    , input_(points)
    , tets_(tets)
    , fixed_(fixed)
    , edgeEnds_(points.size(), { -1, -1 })
  {
    // A mid-node on two different edges, or used as a corner too, is broken input: never moved.
    std::vector<bool> ambiguous(points.size(), false), corner(points.size(), false);
    for (const auto& tet : tets)
      for (int k = 0; k < 4; ++k)
        corner[tet[k]] = true;
    for (const auto& tet : tets)
    {
      for (int k = 4; k < 10; ++k)
        ambiguous[tet[k]] = ambiguous[tet[k]] || corner[tet[k]];
      for (int e = 0; e < 6; ++e)
      {
        const int m = tet[4 + e], a = tet[kEdgeEnds[e][0]], b = tet[kEdgeEnds[e][1]];
        const std::array<int, 2> ends{ std::min(a, b), std::max(a, b) };
        if (edgeEnds_[m][0] >= 0 && edgeEnds_[m] != ends)
          ambiguous[m] = true;
        edgeEnds_[m] = ends;
      }
    }
    nodeTets_ = NodeLists(points.size(),
                          [&](auto&& add)
                          {
                            for (int t = 0; t < int(tets.size()); ++t)
                              for (int k = 0; k < 10; ++k)
                                add(tets[t][k], t);
                          });
    cornerMids_ = NodeLists(points.size(),
                            [&](auto&& add)
                            {
                              for (const auto& tet : tets)
                                for (int e = 0; e < 6; ++e)
                                {
                                  add(tet[kEdgeEnds[e][0]], tet[4 + e]);
                                  add(tet[kEdgeEnds[e][1]], tet[4 + e]);
                                }
                            });
    movable_.resize(points.size());
    broken_.resize(points.size());
    straightenable_.resize(points.size());
    for (size_t n = 0; n < points.size(); ++n)
    {
      movable_[n] = !fixed[n] && !ambiguous[n];
      broken_[n] = ambiguous[n];
      straightenable_[n] = fixed[n] && !ambiguous[n] && edgeEnds_[n][0] >= 0;
    }
    reach_.assign(points.size(), kNotComputed);
    valid_ = std::move(valid);
    // Scores and corner cosines are computed when first needed, near the invalid elements: each
    // is a function of its element's nodes, and every move re-evaluates the elements it touches.
    score_.assign(tets.size(), kNotComputed);
    cornerCosine_.assign(tets.size(), kNotComputed);
  }

  // Valid for the search: certified with the search's budget, or with the full one.
  static char initialVerdict(const QuadraticTetNodes& x)
  {
    return searchVerdict(x) || isValidElement(x) ? 1 : 0;
  }

  static QuadraticTetNodes gather(const std::vector<Vector3d>& points,
                                  const std::array<int, 10>& tet)
  {
    QuadraticTetNodes x;
    for (int k = 0; k < 10; ++k)
      x[k] = points[tet[k]];
    return x;
  }

  bool isMidNode(int n) const { return edgeEnds_[n][0] >= 0; }
  // Uses a mid-node shared by two edges: broken input that moving its neighbours cannot fix, only
  // distort around it, so the search leaves such elements alone.
  bool hasBrokenNode(int t) const
  {
    for (int k = 4; k < 10; ++k)
      if (broken_[tets_[t][k]])
        return true;
    return false;
  }
  bool valid(int t) const { return valid_[t] != 0; }
  int invalidCount() const { return int(std::count(valid_.begin(), valid_.end(), char(0))); }

  std::vector<int> invalidTets() const
  {
    std::vector<int> list;
    for (int t = 0; t < int(tets_.size()); ++t)
      if (!valid_[t])
        list.push_back(t);
    return list;
  }

  void propagateCurvature()
  {
    const std::vector<int> bad = invalidTets();
    if (bad.empty())
      return;
    std::vector<int> freeMids;
    for (int t : ringOf(bad))
      for (int k = 4; k < 10; ++k)
        if (movable_[tets_[t][k]])
          freeMids.push_back(tets_[t][k]);
    std::sort(freeMids.begin(), freeMids.end());
    freeMids.erase(std::unique(freeMids.begin(), freeMids.end()), freeMids.end());

    // The propagated quantity is the bend per squared edge length (a sagitta grows with the square
    // of the chord at a given curvature), so short edges near the boundary bend little.
    std::vector<Vector3d> bend(points_.size(), Vector3d::Zero());
    auto straightMid = [&](int m)
    { return Vector3d(0.5 * (points_[edgeEnds_[m][0]] + points_[edgeEnds_[m][1]])); };
    auto chord = [&](int m)
    { return Vector3d(points_[edgeEnds_[m][1]] - points_[edgeEnds_[m][0]]); };
    auto bendOf = [&](int m)
    {
      const Vector3d c = chord(m);
      return Vector3d((points_[m] - straightMid(m)) / std::max(c.squaredNorm(), 1e-300));
    };
    std::vector<std::vector<int>> neighbours(freeMids.size());
    for (size_t i = 0; i < freeMids.size(); ++i)
    {
      const int m = freeMids[i];
      for (int t : nodeTets_[m])
        for (int k = 4; k < 10; ++k)
        {
          const int n = tets_[t][k];
          if (n == m)
            continue;
          neighbours[i].push_back(n);
          bend[n] = bendOf(n);
        }
      std::sort(neighbours[i].begin(), neighbours[i].end());
      neighbours[i].erase(std::unique(neighbours[i].begin(), neighbours[i].end()),
                          neighbours[i].end());
      bend[m] = bendOf(m);
    }
    for (int sweep = 0; sweep < 30; ++sweep)
    {
      std::vector<Vector3d> next(freeMids.size());
      for (size_t i = 0; i < freeMids.size(); ++i)
      {
        Vector3d sum = Vector3d::Zero();
        for (int n : neighbours[i])
          sum += bend[n];
        next[i] = neighbours[i].empty() ? bend[freeMids[i]] : Vector3d(sum / neighbours[i].size());
      }
      for (size_t i = 0; i < freeMids.size(); ++i)
        bend[freeMids[i]] = next[i];
    }
    for (double weight : { 1.0, 0.5, 0.25 })
    {
      std::vector<Move> moves;
      for (int m : freeMids)
      {
        // Only the bend across the edge: a component along it just moves the node along the
        // edge, which for short edges near the boundary inverts them at an end.
        const Vector3d c = chord(m), along = c.normalized();
        const Vector3d offset = c.squaredNorm() * bend[m];
        const Vector3d target = straightMid(m) + offset - offset.dot(along) * along;
        moves.push_back({ m, points_[m] + weight * (target - points_[m]) });
      }
      if (tryMoves(moves))
        return;
    }
  }

  // Pattern search over the free nodes of t, then of its corner ring; stops once t is valid and a
  // few more sweeps improved nothing.
  void optimizeAround(int t)
  {
    for (int level = 0; level < 2; ++level)
    {
      std::vector<int> nodes;
      for (int s : level == 0 ? std::vector<int>{ t } : ringOf({ t }))
        for (int k = 0; k < 10; ++k)
          if (movable_[tets_[s][k]])
            nodes.push_back(tets_[s][k]);
      std::sort(nodes.begin(), nodes.end());
      nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
      // Bounded: a few sweeps once t is valid (quality), and none more once a sweep of an
      // invalid t gains nothing (nothing these nodes can do, e.g. a wrong fixed mid-node).
      int sweepsValid = 0;
      for (int sweep = 0; sweep < (level == 0 ? 8 : 4) && sweepsValid < 2; ++sweep)
      {
        const double before = score(t);
        bool moved = false;
        for (int n : nodes)
          moved = optimizeNode(n) || moved;
        if (valid(t))
          ++sweepsValid;
        else if (score(t) < before + 1e-3 * std::abs(before))
          break;
        if (!moved)
          break;
      }
      if (valid(t))
        return;
    }
  }

  // Straightens one fixed curved mid-node of t, tentatively: the elements around it that are then
  // invalid (neighbours the optimization had fitted to the curved edge, too) are re-optimized, and
  // the whole change is kept only if the number of invalid elements drops, or t improves and no
  // valid element broke. Candidates are tried in
  // the order of how much the straightening alone helps t. False when none is kept.
  bool straightenOne(int t)
  {
    std::vector<std::pair<double, int>> candidates;
    for (int k = 4; k < 10; ++k)
    {
      const int m = tets_[t][k];
      const Vector3d mid = straightMidpoint(m);
      if (!straightenable_[m] || (points_[m] - mid).norm() == 0.0)
        continue;
      const Vector3d old = points_[m];
      points_[m] = mid;
      char ok;
      double own;
      evaluate(t, ok, own);
      points_[m] = old;
      candidates.push_back({ -own, m });
    }
    std::sort(candidates.begin(), candidates.end());
    for (const auto& candidate : candidates)
    {
      const int m = candidate.second, before = invalidCount();
      const double scoreBefore = score(t);
      const std::vector<Vector3d> savedPoints = points_;
      const std::vector<char> savedValid = valid_;
      const std::vector<double> savedScore = score_;
      const std::vector<double> savedCornerCosine = cornerCosine_;
      // Undo what the optimization fitted to the curved edge: the free nodes of its elements go
      // back to where they were on input.
      std::vector<int> reset{ m };
      for (int s : nodeTets_[m])
        for (int k = 0; k < 10; ++k)
          if (movable_[tets_[s][k]])
            reset.push_back(tets_[s][k]);
      points_[m] = straightMidpoint(m);
      std::vector<int> touched;
      for (int n : reset)
      {
        if (n != m)
          points_[n] = input_[n];
        touched.insert(touched.end(), nodeTets_[n].begin(), nodeTets_[n].end());
      }
      std::sort(touched.begin(), touched.end());
      touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
      for (int s : touched)
      {
        evaluate(s, valid_[s], score_[s]);
        cornerCosine_[s] = cornerCosine(s);
      }
      for (int s : touched)
        if (!valid(s))
          optimizeAround(s);
      // Also kept when it only helps t, if nothing valid broke: t may need two edges straightened.
      bool keptValid = true;
      for (size_t s = 0; s < valid_.size(); ++s)
        keptValid = keptValid && (valid_[s] || !savedValid[s]);
      if (invalidCount() < before ||
          (keptValid && score(t) > scoreBefore + 1e-6 * std::abs(scoreBefore)))
        return true;
      points_ = savedPoints;
      valid_ = savedValid;
      score_ = savedScore;
      cornerCosine_ = savedCornerCosine;
    }
    return false;
  }

  // The guarantee: an element still invalid has all six mid-nodes put at their edges' straight
  // midpoints, and so does every element this makes invalid, until none is left. A straight-sided
  // element is valid whenever its corner tetrahedron is positive, and corners never move here, so
  // this ends after each element at most once. Returns how many elements were made straight;
  // adds the boundary mid-nodes it moved to `straightenedEdges`.
  int straightenElements(int& straightenedEdges)
  {
    std::vector<int> queue;
    for (int t = 0; t < int(tets_.size()); ++t)
      if (!isValidElement(gather(t)))
        queue.push_back(t);
    std::vector<char> done(tets_.size(), 0);
    int count = 0;
    for (size_t next = 0; next < queue.size(); ++next)
    {
      const int t = queue[next];
      if (done[t] || hasBrokenNode(t) || isValidElement(gather(t)))
        continue;
      done[t] = 1;
      ++count;
      for (int k = 4; k < 10; ++k)
      {
        const int m = tets_[t][k];
        const Vector3d mid = straightMidpoint(m);
        if (points_[m] == mid)
          continue;
        straightenedEdges += fixed_[m] ? 1 : 0;
        points_[m] = mid;
        for (int s : nodeTets_[m])
          if (!done[s])
            queue.push_back(s);
      }
    }
    return count;
  }

  // Fresh verdicts with the full subdivision budget (the search uses a smaller one).
  int finalInvalidCount() const
  {
    std::vector<char> invalid(tets_.size(), 0);
    parallelFor(tets_.size(),
                threads_,
                kMinTetsPerThread,
                [&](size_t begin, size_t end)
                {
                  for (size_t t = begin; t < end; ++t)
                    invalid[t] = isValidElement(gather(int(t))) ? 0 : 1;
                });
    return int(std::count(invalid.begin(), invalid.end(), char(1)));
  }

private:
  // The straight tetrahedron of the corners must stay positively oriented too: a curved element
  // can have det J > 0 everywhere while its corner tet is inverted, and meshes are judged (and
  // measured, S = 3r/R) on the corner tets as well.
  static bool cornersPositive(const QuadraticTetNodes& x)
  {
    const Vector3d a = x[1] - x[0], b = x[2] - x[0], c = x[3] - x[0];
    const double scale = std::max({ a.squaredNorm(), b.squaredNorm(), c.squaredNorm() });
    return a.dot(b.cross(c)) > 1e-12 * scale * std::sqrt(scale);
  }

  // The cosine of the smallest dihedral angle of t's corner tetrahedron.
  double cornerCosine(int t) const
  {
    const auto& n = tets_[t];
    return maxDihedralCosine(points_[n[0]], points_[n[1]], points_[n[2]], points_[n[3]]);
  }

  static bool isValidElement(const QuadraticTetNodes& x)
  {
    return cornersPositive(x) && isValidEverywhere(x);
  }

  Vector3d straightMidpoint(int m) const
  {
    return 0.5 * (points_[edgeEnds_[m][0]] + points_[edgeEnds_[m][1]]);
  }

  QuadraticTetNodes gather(int t) const { return gather(points_, tets_[t]); }

  // A smaller subdivision budget than isValidEverywhere's: an element it cannot certify counts
  // as invalid, which only ever rejects a move.
  static bool searchVerdict(const QuadraticTetNodes& x)
  {
    const DetJBounds bounds = detJBounds(x, 6, 512);
    return bounds.certified && bounds.lower > bounds.tolerance && cornersPositive(x);
  }

  void evaluate(int t, char& isValid, double& score) const
  {
    const QuadraticTetNodes x = gather(t);
    isValid = searchVerdict(x) ? 1 : 0;
    score = scoreOf(x, isValid != 0);
  }

  // How far n may get from its input position: moves stay within half the mean edge length
  // around it there, for untangling must not wreck the straight-sided mesh (the optimization
  // would trade any shape for the worst).
  double reach(int n)
  {
    if (std::isnan(reach_[n]))
      reach_[n] = 0.5 * meanEdgeLength(input_, n);
    return reach_[n];
  }

  // The mean length of the edges of n's elements with the nodes at `at` (0 without elements).
  double meanEdgeLength(const std::vector<Vector3d>& at, int n) const
  {
    double length = 0.0;
    int count = 0;
    for (int t : nodeTets_[n])
      for (const auto& e : kEdgeEnds)
      {
        length += (at[tets_[t][e[0]]] - at[tets_[t][e[1]]]).norm();
        ++count;
      }
    return count > 0 ? length / count : 0.0;
  }

  // t's score and corner cosine as of its nodes now, computed on first use.
  double score(int t)
  {
    if (std::isnan(score_[t]))
      score_[t] = scoreOf(gather(t), valid(t));
    return score_[t];
  }
  double cachedCornerCosine(int t)
  {
    if (std::isnan(cornerCosine_[t]))
      cornerCosine_[t] = cornerCosine(t);
    return cornerCosine_[t];
  }

  static double scoreOf(const QuadraticTetNodes& x, bool isValid)
  {
    // Positive whenever valid; the floor keeps valid elements strictly above invalid ones.
    if (isValid)
      return std::max(scaledJacobian(x, 4), 1e-300);
    // sqrt(2) min coefficient / rms edge^3: 1 for the regular straight tet, like the scaled
    // Jacobian; the minimum coefficient bounds det J from below, so it is <= 0 here.
    double squares = 0.0;
    for (const auto& e : kEdgeEnds)
      squares += (x[e[0]] - x[e[1]]).squaredNorm();
    const double rms = std::sqrt(squares / 6.0);
    const std::array<double, 20> c = detJBezierCoefficients(x);
    const double minimum = *std::min_element(c.begin(), c.end());
    return rms > 0 ? std::min(0.0, std::sqrt(2.0) * minimum / (rms * rms * rms)) : 0.0;
  }

  // Tets sharing a corner with any of the given tets (including them), sorted.
  std::vector<int> ringOf(const std::vector<int>& seeds) const
  {
    std::vector<int> ring;
    for (int t : seeds)
      for (int k = 0; k < 4; ++k)
        ring.insert(ring.end(), nodeTets_[tets_[t][k]].begin(), nodeTets_[tets_[t][k]].end());
    std::sort(ring.begin(), ring.end());
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
    return ring;
  }

  // Applies the moves if they make no valid tet invalid and improve the tets using a moved node
  // (fewer invalid, or the sorted scores lexicographically larger); otherwise restores them.
  bool tryMoves(const std::vector<Move>& moves)
  {
    std::vector<int> affected;
    for (const Move& m : moves)
      affected.insert(affected.end(), nodeTets_[m.node].begin(), nodeTets_[m.node].end());
    std::sort(affected.begin(), affected.end());
    affected.erase(std::unique(affected.begin(), affected.end()), affected.end());

    for (const Move& m : moves)
      if ((m.position - input_[m.node]).norm() > reach(m.node))
        return false;
    // The old values, read below once the nodes have moved.
    for (int t : affected)
    {
      score(t);
      cachedCornerCosine(t);
    }
    std::vector<Vector3d> old;
    for (const Move& m : moves)
    {
      old.push_back(points_[m.node]);
      points_[m.node] = m.position;
    }
    std::vector<char> newValid(affected.size());
    std::vector<double> newScore(affected.size()), newCornerCosine(affected.size()), before, after;
    const double floorCosine = std::cos(kCornerDihedralFloorDegrees * M_PI / 180.0);
    // The invalid tets first: a move that leaves as many invalid as before and takes a score
    // below the worst before cannot improve (`improves` compares the worst first), and on a
    // rejected trial that is usually known after the first tet. The verdict does not depend on
    // the order.
    int invalidBefore = 0;
    double worstBefore = std::numeric_limits<double>::infinity();
    std::vector<size_t> order;
    for (size_t i = 0; i < affected.size(); ++i)
    {
      const int t = affected[i];
      if (!valid_[t])
      {
        ++invalidBefore;
        order.push_back(i);
      }
      worstBefore = std::min(worstBefore, score_[t]);
    }
    for (size_t i = 0; i < affected.size(); ++i)
      if (valid_[affected[i]])
        order.push_back(i);
    int invalidAfter = 0;
    double worstAfter = std::numeric_limits<double>::infinity();
    bool breaksValid = false, cannotImprove = false;
    // The first tet the moves break rejects them: the cheap corner tests come before det J.
    for (size_t i : order)
    {
      const int t = affected[i];
      // Never invert a corner tet, not even of an element that is still invalid.
      newCornerCosine[i] = cornerCosine(t);
      breaksValid =
        !cornersPositive(gather(t)) || newCornerCosine[i] > std::max(cornerCosine_[t], floorCosine);
      if (!breaksValid)
      {
        evaluate(t, newValid[i], newScore[i]);
        breaksValid = valid_[t] && !newValid[i];
      }
      if (breaksValid)
        break;
      invalidAfter += newValid[i] ? 0 : 1;
      worstAfter = std::min(worstAfter, newScore[i]);
      before.push_back(score_[t]);
      after.push_back(newScore[i]);
      cannotImprove = invalidAfter >= invalidBefore && worstAfter < worstBefore - kScoreTolerance;
      if (cannotImprove)
        break;
    }
    bool accept =
      !breaksValid && !cannotImprove && (invalidAfter < invalidBefore || improves(before, after));
    if (!accept)
    {
      for (size_t i = moves.size(); i-- > 0;)
        points_[moves[i].node] = old[i];
      return false;
    }
    for (size_t i = 0; i < affected.size(); ++i)
    {
      valid_[affected[i]] = newValid[i];
      score_[affected[i]] = newScore[i];
      cornerCosine_[affected[i]] = newCornerCosine[i];
    }
    return true;
  }

  static bool improves(std::vector<double> before, std::vector<double> after)
  {
    std::sort(before.begin(), before.end());
    std::sort(after.begin(), after.end());
    for (size_t i = 0; i < before.size(); ++i)
    {
      if (after[i] > before[i] + kScoreTolerance)
        return true;
      if (after[i] < before[i] - kScoreTolerance)
        return false;
    }
    return false;
  }

  // The node (and, for a corner, its free edge mid-nodes by half the displacement) moved by d.
  std::vector<Move> displaced(int n, const Vector3d& d) const
  {
    std::vector<Move> moves{ { n, points_[n] + d } };
    if (!isMidNode(n))
      for (int m : cornerMids_[n])
        if (movable_[m])
          moves.push_back({ m, points_[m] + 0.5 * d });
    return moves;
  }

  double worstScoreWith(int n, const Vector3d& d)
  {
    const std::vector<Move> moves = displaced(n, d);
    std::vector<Vector3d> old;
    for (const Move& m : moves)
    {
      old.push_back(points_[m.node]);
      points_[m.node] = m.position;
    }
    double worst = 1e300;
    for (int t : nodeTets_[n])
    {
      char ok;
      double q;
      evaluate(t, ok, q);
      worst = std::min(worst, q);
    }
    for (size_t i = moves.size(); i-- > 0;)
      points_[moves[i].node] = old[i];
    return worst;
  }

  bool optimizeNode(int n)
  {
    const double length = meanEdgeLength(points_, n);
    if (!(length > 0))
      return false;
    bool movedAny = false, moved = true;
    double step = 0.1 * length;
    std::vector<Vector3d> directions;
    for (int iteration = 0; iteration < 12 && step > 1e-2 * length; ++iteration)
    {
      // A failed iteration restored every node: the same gradient and directions hold.
      if (moved)
      {
        directions.clear();
        const double h = 1e-5 * length, base = worstScoreWith(n, Vector3d::Zero());
        Vector3d gradient;
        for (int i = 0; i < 3; ++i)
          gradient[i] = (worstScoreWith(n, h * Vector3d::Unit(i)) - base) / h;
        if (gradient.norm() > 0)
          directions.push_back(gradient.normalized());
        for (int i = 0; i < 3; ++i)
        {
          directions.push_back(Vector3d::Unit(i));
          directions.push_back(-Vector3d::Unit(i));
        }
      }
      moved = false;
      for (const Vector3d& d : directions)
        if (tryMoves(displaced(n, step * d)))
        {
          moved = true;
          break;
        }
      if (moved)
        movedAny = true;
      else
        step *= 0.5;
    }
    return movedAny;
  }

  static constexpr double kNotComputed = std::numeric_limits<double>::quiet_NaN();
  static constexpr double kCornerDihedralFloorDegrees = 10.0;
  static constexpr double kScoreTolerance = 1e-9; // score changes smaller than this are noise
  const int threads_;
  std::vector<Vector3d>& points_;
  const std::vector<Vector3d> input_;
  const std::vector<std::array<int, 10>>& tets_;
  const std::vector<bool>& fixed_;
  NodeLists nodeTets_;                       // the elements using each node, ascending
  std::vector<std::array<int, 2>> edgeEnds_; // corner ends of a mid-node's edge, {-1,-1} else
  NodeLists cornerMids_;                     // the mid-nodes of each corner's edges, ascending
  std::vector<bool> movable_, straightenable_, broken_;
  std::vector<double> reach_; // reach(n), computed on first use
  std::vector<char> valid_;
  std::vector<double> score_;
  std::vector<double> cornerCosine_; // cornerCosine(t), kept up to date with the moves
};

} // namespace

CurvedRepairReport repairCurvedTets(std::vector<Eigen::Vector3d>& points,
                                    const std::vector<std::array<int, 10>>& tets,
                                    const std::vector<bool>& fixed,
                                    bool allowStraightening,
                                    int threads)
{
  CurvedRepairReport report;
  threads = std::max(1, threads);
  std::vector<char> valid(tets.size());
  parallelFor(tets.size(),
              threads,
              kMinTetsPerThread,
              [&](size_t begin, size_t end)
              {
                for (size_t t = begin; t < end; ++t)
                  valid[t] = Repairer::initialVerdict(Repairer::gather(points, tets[t]));
              });
  report.invalidBefore = int(std::count(valid.begin(), valid.end(), char(0)));
  // Nearly always: nothing to repair, and none of the repair's own tables is needed.
  if (report.invalidBefore == 0)
    return report;
  Repairer repairer(points, tets, fixed, std::move(valid), threads);

  repairer.propagateCurvature();
  for (int pass = 0, before = -1; pass < 3 && repairer.invalidCount() != before; ++pass)
  {
    before = repairer.invalidCount();
    for (int t : repairer.invalidTets())
      if (!repairer.valid(t) && !repairer.hasBrokenNode(t))
        repairer.optimizeAround(t);
  }
  report.repairedByInteriorMoves = report.invalidBefore - repairer.invalidCount();

  if (allowStraightening)
  {
    for (int t : repairer.invalidTets())
      while (!repairer.valid(t) && !repairer.hasBrokenNode(t) && repairer.straightenOne(t))
        ++report.straightenedEdges;
    report.straightenedElements = repairer.straightenElements(report.straightenedEdges);
  }
  report.invalidAfter = repairer.finalInvalidCount();
  return report;
}

} // namespace afm
