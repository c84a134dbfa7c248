#include "SliverNodeInsertion.h"

#include "Predicates.h"
#include "Quality.h"
#include "TetAdjacency.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace afm
{
namespace
{

using Tet = std::array<int, 4>;
constexpr double kInfeasible = -std::numeric_limits<double>::infinity();

double minDihedral(const std::vector<Eigen::Vector3d>& points, const Tet& t)
{
  return minDihedralAngle(points[static_cast<std::size_t>(t[0])],
                          points[static_cast<std::size_t>(t[1])],
                          points[static_cast<std::size_t>(t[2])],
                          points[static_cast<std::size_t>(t[3])]);
}

// An outer face of the cavity as the tet it forms with the new node: the face's tet with the
// opposite node replaced by the new node's index (positive when the node is on that node's side).
struct Cavity
{
  std::vector<int> tets;
  std::vector<Tet> cone; // slot `apexSlot[i]` of cone[i] is the new node
  std::vector<int> apexSlot;
  double minDihedral = 0;
};

// The tets of the sliver's cavity of kind `kind`: 0, the sliver and its face neighbours; 1..6, the
// tets around the sliver's edge kind-1; 7, every tet sharing an edge with the sliver.
void cavityTets(const std::vector<Tet>& tets,
                const NodeTets& adj,
                int sliver,
                int kind,
                std::vector<int>& out)
{
  out.clear();
  const Tet& s = tets[static_cast<std::size_t>(sliver)];
  const auto around = [&](int a, int b, int c)
  {
    const int* ia = adj.ids.data() + adj.offsets[static_cast<std::size_t>(a)];
    const int* ea = adj.ids.data() + adj.offsets[static_cast<std::size_t>(a) + 1];
    for (const int* it = ia; it != ea; ++it)
    {
      const Tet& t = tets[static_cast<std::size_t>(*it)];
      if (std::find(t.begin(), t.end(), b) != t.end() &&
          (c < 0 || std::find(t.begin(), t.end(), c) != t.end()))
        out.push_back(*it);
    }
  };
  constexpr int kEdges[6][2] = { { 0, 1 }, { 0, 2 }, { 0, 3 }, { 1, 2 }, { 1, 3 }, { 2, 3 } };
  if (kind == 0)
    for (int k = 0; k < 4; ++k)
      around(s[static_cast<std::size_t>((k + 1) % 4)],
             s[static_cast<std::size_t>((k + 2) % 4)],
             s[static_cast<std::size_t>((k + 3) % 4)]);
  for (int e = 0; e < 6; ++e)
    if (kind == 7 || kind == e + 1)
      around(
        s[static_cast<std::size_t>(kEdges[e][0])], s[static_cast<std::size_t>(kEdges[e][1])], -1);
  out.push_back(sliver);
}

// The cavity of the given tets: its outer faces (used by one of them) as cone tets. False when
// it swallows a node (a cavity node on no outer face) or a tet is busy.
bool buildCavity(const std::vector<Eigen::Vector3d>& points,
                 const std::vector<Tet>& tets,
                 const std::vector<char>& touched,
                 const std::vector<int>& members,
                 Cavity& cavity)
{
  cavity = Cavity();
  cavity.tets = members;
  for (int t : cavity.tets)
    if (touched[static_cast<std::size_t>(t)])
      return false;
  std::sort(cavity.tets.begin(), cavity.tets.end());
  cavity.tets.erase(std::unique(cavity.tets.begin(), cavity.tets.end()), cavity.tets.end());
  std::vector<int> nodes, faceNodes;
  cavity.minDihedral = std::numeric_limits<double>::infinity();
  for (int t : cavity.tets)
  {
    const Tet& tt = tets[static_cast<std::size_t>(t)];
    cavity.minDihedral = std::min(cavity.minDihedral, minDihedral(points, tt));
    nodes.insert(nodes.end(), tt.begin(), tt.end());
    for (int k = 0; k < 4; ++k)
    {
      // The face opposite slot k is outer when no other cavity tet has its three nodes.
      bool shared = false;
      for (int r : cavity.tets)
      {
        if (r == t)
          continue;
        const Tet& rr = tets[static_cast<std::size_t>(r)];
        int common = 0;
        for (int m = 0; m < 4; ++m)
          if (m != k &&
              std::find(rr.begin(), rr.end(), tt[static_cast<std::size_t>(m)]) != rr.end())
            ++common;
        shared = shared || common == 3;
      }
      if (shared)
        continue;
      cavity.cone.push_back(tt);
      cavity.apexSlot.push_back(k);
      for (int m = 0; m < 4; ++m)
        if (m != k)
          faceNodes.push_back(tt[static_cast<std::size_t>(m)]);
    }
  }
  std::sort(nodes.begin(), nodes.end());
  nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
  std::sort(faceNodes.begin(), faceNodes.end());
  faceNodes.erase(std::unique(faceNodes.begin(), faceNodes.end()), faceNodes.end());
  return nodes == faceNodes;
}

// An upper bound of the cone's smallest dihedral angle, whatever the apex. Around an edge of the
// cavity's boundary, the cone tets through it (one per outer face through it, at least two) tile
// the cavity's interior angle there, which is the sum of the cavity tets' dihedral angles at that
// edge: no apex does better than half the smallest such angle (thin walls: a few degrees).
double coneDihedralBound(const std::vector<Eigen::Vector3d>& points,
                         const std::vector<Tet>& tets,
                         const Cavity& c)
{
  std::vector<std::pair<int, int>> edges;
  for (std::size_t i = 0; i < c.cone.size(); ++i)
  {
    const Tet& t = c.cone[i];
    const int k = c.apexSlot[i];
    for (int m = 1; m <= 3; ++m)
    {
      const int a = t[static_cast<std::size_t>((k + m) % 4)];
      const int b = t[static_cast<std::size_t>((k + m % 3 + 1) % 4)];
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  double bound = std::numeric_limits<double>::infinity();
  for (const auto& [a, b] : edges)
  {
    double interior = 0;
    for (int t : c.tets)
    {
      const Tet& tt = tets[static_cast<std::size_t>(t)];
      int others[2], n = 0;
      bool hasA = false, hasB = false;
      for (int v : tt)
      {
        hasA = hasA || v == a;
        hasB = hasB || v == b;
        if (v != a && v != b && n < 2)
          others[n++] = v;
      }
      if (hasA && hasB)
        interior += dihedralAngleAtEdge(points[static_cast<std::size_t>(a)],
                                        points[static_cast<std::size_t>(b)],
                                        points[static_cast<std::size_t>(others[0])],
                                        points[static_cast<std::size_t>(others[1])]);
    }
    bound = std::min(bound, 0.5 * interior);
  }
  return bound;
}

// Smallest over the cone faces of the signed distance of x from the face plane (positive on the
// cavity side), relative to the face's longest edge: concave in x, positive inside the kernel.
// Exact when above `beat`; otherwise some value not above it (a search only asks "better?").
double clearance(const std::vector<Eigen::Vector3d>& points,
                 const Cavity& c,
                 const Eigen::Vector3d& x,
                 double beat)
{
  double worst = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < c.cone.size(); ++i)
  {
    const Tet& t = c.cone[i];
    const int k = c.apexSlot[i];
    const Eigen::Vector3d& a =
      points[static_cast<std::size_t>(t[static_cast<std::size_t>((k + 1) % 4)])];
    const Eigen::Vector3d& b =
      points[static_cast<std::size_t>(t[static_cast<std::size_t>((k + 2) % 4)])];
    const Eigen::Vector3d& d =
      points[static_cast<std::size_t>(t[static_cast<std::size_t>((k + 3) % 4)])];
    const Eigen::Vector3d& inside =
      points[static_cast<std::size_t>(t[static_cast<std::size_t>(k)])];
    Eigen::Vector3d n = (b - a).cross(d - a);
    const double len = n.norm();
    const double scale = std::max({ (b - a).norm(), (d - a).norm(), (d - b).norm() });
    if (!(len > 0) || !(scale > 0))
      return kInfeasible;
    n /= len;
    if (n.dot(inside - a) < 0)
      n = -n;
    worst = std::min(worst, n.dot(x - a) / scale);
    if (worst <= beat)
      return worst;
  }
  return worst;
}

// The cone from x: its smallest dihedral angle; kInfeasible when a tet is not positive (exact);
// below its S floor, a negative value that rises with the cone's smallest S (the search climbs
// to the floor first). Exact when above `beat`; otherwise some value not above it: once beat is
// a feasible angle, a tet below the S floor or one with a smaller angle ends the evaluation
// (most of a search's trial points are worse, and most of their cone need not be looked at).
double coneQuality(std::vector<Eigen::Vector3d>& points,
                   const Cavity& c,
                   int apex,
                   const Eigen::Vector3d& x,
                   double minRadiusRatio,
                   double beat)
{
  points[static_cast<std::size_t>(apex)] = x;
  const bool angleToBeat = beat >= 0;
  // Cosines above this surely give an angle below beat (the margin dwarfs rounding).
  const double beatCosine = angleToBeat ? std::cos(beat * M_PI / 180.0) + 1e-9 : 2.0;
  double worstCosine = -1, worstS = 1;
  for (std::size_t i = 0; i < c.cone.size(); ++i)
  {
    Tet t = c.cone[i];
    t[static_cast<std::size_t>(c.apexSlot[i])] = apex;
    const Eigen::Vector3d& p0 = points[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& p1 = points[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& p2 = points[static_cast<std::size_t>(t[2])];
    const Eigen::Vector3d& p3 = points[static_cast<std::size_t>(t[3])];
    const double cosine = maxDihedralCosine(p0, p1, p2, p3);
    if (cosine > beatCosine)
      return kInfeasible;
    const double s = tetRadiusRatio(p0, p1, p2, p3);
    if (!(s > 0) || !(orient3d(p0, p1, p2, p3) > 0) || (angleToBeat && s < minRadiusRatio))
      return kInfeasible;
    worstS = std::min(worstS, s);
    worstCosine = std::max(worstCosine, cosine);
  }
  if (worstS < minRadiusRatio)
    return -1 - (minRadiusRatio - worstS) / minRadiusRatio;
  // One acos for the whole cone: the smallest angle is that of the largest cosine.
  return c.cone.empty() ? std::numeric_limits<double>::infinity()
                        : std::min(180.0, degreesFromCosine(worstCosine));
}

// Compass search on f from x with initial step h: the best point found. f(y, beat) need be exact
// only when above beat.
template<class F>
Eigen::Vector3d compassSearch(const F& f, Eigen::Vector3d x, double h, int maxEvaluations)
{
  static const Eigen::Vector3d kDirections[] = { { 1, 0, 0 },   { -1, 0, 0 },   { 0, 1, 0 },
                                                 { 0, -1, 0 },  { 0, 0, 1 },    { 0, 0, -1 },
                                                 { 1, 1, 1 },   { -1, -1, -1 }, { 1, -1, 1 },
                                                 { -1, 1, -1 }, { 1, 1, -1 },   { -1, -1, 1 },
                                                 { -1, 1, 1 },  { 1, -1, -1 } };
  double fx = f(x, kInfeasible);
  int evaluations = 1;
  const double hMin = h * 1e-4;
  while (h > hMin && evaluations < maxEvaluations)
  {
    bool improved = false;
    for (const Eigen::Vector3d& d : kDirections)
    {
      const Eigen::Vector3d y = x + h * d.normalized();
      const double fy = f(y, fx);
      ++evaluations;
      if (fy > fx)
      {
        x = y;
        fx = fy;
        improved = true;
        break;
      }
    }
    if (!improved)
      h *= 0.5;
  }
  return x;
}

} // namespace

int insertNodesAtSlivers(std::vector<Eigen::Vector3d>& points,
                         std::vector<std::array<int, 4>>& tets,
                         std::vector<int>& origin,
                         const SliverInsertionOptions& options)
{
  std::vector<std::pair<double, int>> slivers;
  for (int t = 0; t < static_cast<int>(tets.size()); ++t)
  {
    const double d = minDihedral(points, tets[static_cast<std::size_t>(t)]);
    if (d < options.dihedralCutoff)
      slivers.emplace_back(d, t);
  }
  if (slivers.empty())
    return 0;
  std::sort(slivers.begin(), slivers.end());
  const NodeTets adj = buildNodeTets(static_cast<int>(points.size()), tets);
  std::vector<char> touched(tets.size(), 0);
  std::vector<Tet> created;
  int inserted = 0;
  Cavity cavity, best;
  std::vector<int> members;
  for (const auto& entry : slivers)
  {
    if (touched[static_cast<std::size_t>(entry.second)])
      continue;
    const int apex = static_cast<int>(points.size());
    points.push_back(Eigen::Vector3d::Zero());
    double bestQ = kInfeasible;
    Eigen::Vector3d bestX = Eigen::Vector3d::Zero();
    for (int kind = 0; kind < 8; ++kind)
    {
      cavityTets(tets, adj, entry.second, kind, members);
      if (!buildCavity(points, tets, touched, members, cavity))
        continue;
      // Skip the searches where no apex can gain enough (the margin covers rounding).
      if (coneDihedralBound(points, tets, cavity) + 1e-6 <= cavity.minDihedral + options.minGain)
        continue;
      // Start at the most interior point (from the centroid of the outer faces' nodes), then
      // maximize the cone's smallest dihedral angle.
      Eigen::Vector3d centre = Eigen::Vector3d::Zero();
      double size = 0;
      for (const Tet& t : cavity.cone)
        for (int v : t)
          centre += points[static_cast<std::size_t>(v)];
      centre /= static_cast<double>(4 * cavity.cone.size());
      for (const Tet& t : cavity.cone)
        for (int v : t)
          size = std::max(size, (points[static_cast<std::size_t>(v)] - centre).norm());
      const auto inner = [&](const Eigen::Vector3d& y, double beat)
      { return clearance(points, cavity, y, beat); };
      Eigen::Vector3d x = compassSearch(inner, centre, 0.25 * size, 400);
      if (!(inner(x, 0) > 0))
        continue;
      const auto quality = [&](const Eigen::Vector3d& y, double beat)
      { return coneQuality(points, cavity, apex, y, options.minRadiusRatio, beat); };
      x = compassSearch(quality, x, 0.1 * size, 600);
      double q = quality(x, kInfeasible);
      // The cone's S floor can be met only in a small region away from the most interior point
      // (beside a needle surface triangle at a convex edge, only close to the needle's short
      // edge), where the search from there stalls below the floor on a kink of the max-min:
      // then start again from each cavity tet's centroid, with a shorter search each; only in
      // the edge rings (kinds 1-6, a few tets), which bounds the cost where nothing helps.
      const bool ring = kind >= 1 && kind <= 6;
      for (std::size_t i = 0; ring && i < cavity.tets.size() && q < 0; ++i)
      {
        const Tet& t = tets[static_cast<std::size_t>(cavity.tets[i])];
        Eigen::Vector3d y = Eigen::Vector3d::Zero();
        for (int v : t)
          y += 0.25 * points[static_cast<std::size_t>(v)];
        y = compassSearch(quality, y, 0.1 * size, 150);
        const double qy = quality(y, q);
        if (qy > q)
        {
          q = qy;
          x = y;
        }
      }
      if (q > cavity.minDihedral + options.minGain && q > bestQ)
      {
        bestQ = q;
        bestX = x;
        best = cavity;
      }
    }
    if (bestQ == kInfeasible)
    {
      points.pop_back();
      continue;
    }
    points.back() = bestX;
    for (int t : best.tets)
      touched[static_cast<std::size_t>(t)] = 1;
    for (std::size_t i = 0; i < best.cone.size(); ++i)
    {
      Tet t = best.cone[i];
      t[static_cast<std::size_t>(best.apexSlot[i])] = apex;
      created.push_back(t);
    }
    ++inserted;
  }
  if (inserted == 0)
    return 0;
  replaceTouchedTets(tets, origin, touched, created);
  return inserted;
}

} // namespace afm
