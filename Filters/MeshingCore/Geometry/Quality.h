// Quality measures of tetrahedra. S = 3r/R is the paper's measure ("NormalizedRadiusRatio":
// 1 for the regular tetrahedron, 0 when degenerate; the inverse of VTK's RadiusRatio).
#pragma once

#include <Eigen/Dense>

#include <algorithm>
#include <array>

namespace afm
{

/// Signed volume (p1-p0).((p2-p0)x(p3-p0))/6, positive for positively oriented tetrahedra.
double tetVolume(const Eigen::Vector3d& p0,
                 const Eigen::Vector3d& p1,
                 const Eigen::Vector3d& p2,
                 const Eigen::Vector3d& p3);

/// S = 3 r / R; 0 for degenerate or inverted tetrahedra.
double tetRadiusRatio(const Eigen::Vector3d& p0,
                      const Eigen::Vector3d& p1,
                      const Eigen::Vector3d& p2,
                      const Eigen::Vector3d& p3);

/// tetRadiusRatio(p0, p1, p2, p3) for one face (p0, p1, p2) and many apexes p3: the face's terms
/// are computed once, the result is the same bit for bit (digging evaluates its some 30 key nodes
/// per step with these terms in one loop: FaceRadiusRatios in BatchedRadiusRatios.h).
/// (tetRadiusRatio itself stays separate: it returns before the face's terms for inverted tets,
/// and the swaps and collapses call it for every candidate tet.)
class TetRadiusRatioOnFace
{
public:
  TetRadiusRatioOnFace(const Eigen::Vector3d& p0,
                       const Eigen::Vector3d& p1,
                       const Eigen::Vector3d& p2);
  double operator()(const Eigen::Vector3d& p3) const;

private:
  friend class FaceRadiusRatios; // evaluates many apexes with these terms in one loop
  Eigen::Vector3d P0, P1;
  Eigen::Vector3d A, B, Opposite; // p1 - p0, p2 - p0, p2 - p1
  Eigen::Vector3d AxB;
  double AxBNorm, A2, B2;
};

/// S of the tet `tet` as its vertex number `moving` goes to q, the other three fixed: for the
/// smoother, which scores each trial position on every tet of the node's star (all of them in
/// one loop: StarRadiusRatios in BatchedRadiusRatios.h). The fixed face's
/// terms are computed once, with one division and four square roots per position (S =
/// 6 (6V)^2 / (sum of twice the face areas * |circumcentre numerator|)). Equal to
/// tetRadiusRatio up to rounding (not bit for bit); 0 for degenerate or inverted positions.
class TetRadiusRatioOfMovingVertex
{
public:
  TetRadiusRatioOfMovingVertex(const std::array<Eigen::Vector3d, 4>& tet, int moving);

  double operator()(const Eigen::Vector3d& q) const
  {
    const Eigen::Vector3d w = q - A;
    const double volume6 = w.dot(N);
    if (!(volume6 > 0))
      return 0.0;
    const double areas2 = NNorm + U.cross(w).norm() + V.cross(w).norm() + (E.cross(w) + N).norm();
    const double numerator = (M.cross(w) + w.squaredNorm() * N).norm();
    return std::min(1.0, 6.0 * volume6 * volume6 / (areas2 * numerator));
  }

private:
  friend class StarRadiusRatios; // keeps these terms one array per component
  // With the fixed vertices a, b, c ordered so that (a, b, c, q) has the tet's orientation:
  Eigen::Vector3d A;       // a
  Eigen::Vector3d U, V, E; // b - a, c - a, c - b
  Eigen::Vector3d N;       // U x V: 6V = (q - a) . N
  Eigen::Vector3d M;       // |U|^2 V - |V|^2 U: the circumcentre numerator is M x w + |w|^2 N
  double NNorm;            // twice the fixed face's area
};

struct DihedralRange
{
  double minDegrees;
  double maxDegrees;
};
/// Smallest and largest of the six interior dihedral angles, in degrees.
DihedralRange dihedralAngles(const Eigen::Vector3d& p0,
                             const Eigen::Vector3d& p1,
                             const Eigen::Vector3d& p2,
                             const Eigen::Vector3d& p3);
/// The smallest of them alone, equal to dihedralAngles(...).minDegrees bit for bit (acos is
/// monotone, so one acos of the largest cosine is enough).
double minDihedralAngle(const Eigen::Vector3d& p0,
                        const Eigen::Vector3d& p1,
                        const Eigen::Vector3d& p2,
                        const Eigen::Vector3d& p3);
/// acos in degrees, as the dihedral angle functions convert.
double degreesFromCosine(double cosine);
/// Largest cosine of the six dihedral angles (the smallest angle's), for callers that take the
/// minimum over many tets before the one acos.
double maxDihedralCosine(const Eigen::Vector3d& p0,
                         const Eigen::Vector3d& p1,
                         const Eigen::Vector3d& p2,
                         const Eigen::Vector3d& p3);
/// The dihedral angle at edge (a, b) of the tet (a, b, c, d), in degrees.
double dihedralAngleAtEdge(const Eigen::Vector3d& a,
                           const Eigen::Vector3d& b,
                           const Eigen::Vector3d& c,
                           const Eigen::Vector3d& d);

/// Scaled Jacobian of a 10-node tetrahedron (VTK node order: corners 0..3, mid-nodes on edges
/// (0,1),(1,2),(2,0),(0,3),(1,3),(2,3)): the minimum over the nodes and the centroid of
/// det J / (|J_1| |J_2| |J_3|), scaled by sqrt(2) so that the regular straight tetrahedron gives 1.
/// Negative when the curved element is inverted at a sample point.
double quadraticTetScaledJacobian(const std::array<Eigen::Vector3d, 10>& nodes);

} // namespace afm
