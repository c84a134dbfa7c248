#include "QualitySmoothing.h"

#include "Predicates.h"
#include "Quality.h"
#include "TetAdjacency.h"

#include <algorithm>
#include <limits>

namespace afm
{
namespace
{

// The incident tets of one node, with the node's slot in each, so candidates are cheap to score.
struct Star
{
  const std::vector<Eigen::Vector3d>& points;
  const std::vector<std::array<int, 4>>& tets;
  const int* begin;
  const int* end;
  int node;

  Eigen::Vector3d corner(int t, int k, const Eigen::Vector3d& q) const
  {
    int v = tets[static_cast<std::size_t>(t)][static_cast<std::size_t>(k)];
    return v == node ? q : points[static_cast<std::size_t>(v)];
  }

  double quality(int t, const Eigen::Vector3d& q) const
  {
    return normalizedRadiusRatio(
      corner(t, 0, q), corner(t, 1, q), corner(t, 2, q), corner(t, 3, q));
  }

  // Worst S with the node at q; also reports which tet is worst.
  double worst(const Eigen::Vector3d& q, int* worstTet = nullptr) const
  {
    double w = std::numeric_limits<double>::infinity();
    for (const int* it = begin; it != end; ++it)
    {
      double s = quality(*it, q);
      if (s < w)
      {
        w = s;
        if (worstTet)
          *worstTet = *it;
      }
    }
    return w;
  }

  // Exact check: S > 0 in floating point does not prove the orientation.
  bool allPositive(const Eigen::Vector3d& q) const
  {
    for (const int* it = begin; it != end; ++it)
      if (orient3d(corner(*it, 0, q), corner(*it, 1, q), corner(*it, 2, q), corner(*it, 3, q)) <= 0)
        return false;
    return true;
  }
};

} // namespace

int smoothTetMeshSweep(std::vector<Eigen::Vector3d>& points,
                       const std::vector<std::array<int, 4>>& tets,
                       const std::vector<bool>& fixed,
                       std::vector<bool>& moved)
{
  const NodeTets adj = buildNodeTets(static_cast<int>(points.size()), tets);
  int moves = 0;
  for (std::size_t v = 0; v < points.size(); ++v)
  {
    if (fixed[v] || adj.offsets[v] == adj.offsets[v + 1])
      continue;
    Star star{ points,
               tets,
               adj.ids.data() + adj.offsets[v],
               adj.ids.data() + adj.offsets[v + 1],
               static_cast<int>(v) };
    const Eigen::Vector3d start = points[v];

    // Centroid of the neighbours (with multiplicity) and a local length scale.
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    double length = 0;
    int count = 0;
    for (const int* it = star.begin; it != star.end; ++it)
      for (int u : tets[static_cast<std::size_t>(*it)])
        if (u != star.node)
        {
          centroid += points[static_cast<std::size_t>(u)];
          length += (points[static_cast<std::size_t>(u)] - start).norm();
          ++count;
        }
    centroid /= count;
    length /= count;

    Eigen::Vector3d best = start;
    double bestS = star.worst(start);
    auto tryPoint = [&](const Eigen::Vector3d& q)
    {
      double s = star.worst(q);
      if (s > bestS && star.allPositive(q))
      {
        best = q;
        bestS = s;
        return true;
      }
      return false;
    };

    // Laplacian line search: the full step first, shorter ones if it does not help.
    for (double t : { 1.0, 0.5, 0.25, 0.1 })
      if (tryPoint(start + t * (centroid - start)))
        break;

    // Ascent on the worst tet's S (finite-difference gradient); the line search over all
    // incident tets keeps a step from trading one bad tet for another.
    const double h = 1e-6 * length;
    for (int iter = 0; iter < 6; ++iter)
    {
      int worstTet = -1;
      star.worst(best, &worstTet);
      Eigen::Vector3d grad;
      for (int d = 0; d < 3; ++d)
      {
        Eigen::Vector3d e = Eigen::Vector3d::Zero();
        e[d] = h;
        grad[d] = (star.quality(worstTet, best + e) - star.quality(worstTet, best - e)) / (2 * h);
      }
      double norm = grad.norm();
      if (!(norm > 0))
        break;
      grad /= norm;
      bool improved = false;
      for (double step : { 0.2, 0.1, 0.05, 0.02, 0.005 })
        if (tryPoint(best + step * length * grad))
        {
          improved = true;
          break;
        }
      if (!improved)
        break;
    }

    if (best != start)
    {
      points[v] = best;
      moved[v] = true;
      ++moves;
    }
  }
  return moves;
}

} // namespace afm
