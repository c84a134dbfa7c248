#include "KernelPoint.h"

#include "Predicates.h"

#include <algorithm>
#include <cstddef>
#include <limits>

namespace afm
{
namespace
{
bool seesAllFaces(const std::vector<Eigen::Vector3d>& P,
                  const std::vector<Face>& faces,
                  const Eigen::Vector3d& q)
{
  // Tetrahedron (f1, f0, f2, q) is positive iff q is on the inner side of outward face f.
  for (const Face& f : faces)
    if (orient3d(P[f[1]], P[f[0]], P[f[2]], q) <= 0)
      return false;
  return true;
}
} // namespace

std::optional<Eigen::Vector3d> findKernelPoint(const std::vector<Eigen::Vector3d>& P,
                                               const std::vector<Face>& faces)
{
  if (faces.empty())
    return std::nullopt;
  std::vector<Eigen::Vector3d> normals, origins;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  double diameter = 0;
  for (const Face& f : faces)
  {
    const Eigen::Vector3d n = (P[f[1]] - P[f[0]]).cross(P[f[2]] - P[f[0]]);
    normals.push_back(n.normalized());
    origins.push_back(P[f[0]]);
    centroid += (P[f[0]] + P[f[1]] + P[f[2]]) / 3.0;
    diameter = std::max({ diameter, (P[f[1]] - P[f[0]]).norm(), (P[f[2]] - P[f[0]]).norm() });
  }
  centroid /= static_cast<double>(faces.size());
  // Maximise the smallest inward distance to the face planes by subgradient steps.
  auto clearance = [&](const Eigen::Vector3d& q, int& worstFace)
  {
    double worst = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < faces.size(); ++i)
    {
      const double distance = -normals[i].dot(q - origins[i]);
      if (distance < worst)
      {
        worst = distance;
        worstFace = static_cast<int>(i);
      }
    }
    return worst;
  };
  Eigen::Vector3d q = centroid;
  int worstFace = 0;
  double best = clearance(q, worstFace);
  double step = 0.1 * diameter;
  for (int iteration = 0; iteration < 400 && step > 1e-6 * diameter; ++iteration)
  {
    const Eigen::Vector3d trial = q - step * normals[worstFace];
    int trialWorst = 0;
    const double value = clearance(trial, trialWorst);
    if (value > best)
    {
      q = trial;
      best = value;
      worstFace = trialWorst;
    }
    else
      step *= 0.7;
  }
  if (seesAllFaces(P, faces, q))
    return q;
  if (seesAllFaces(P, faces, centroid))
    return centroid;
  return std::nullopt;
}

} // namespace afm
