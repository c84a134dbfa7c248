// Exact validity of 10-node (quadratic) tetrahedra. The Jacobian determinant of the quadratic map
// is a cubic polynomial in the barycentric coordinates; its 20 Bernstein (Bezier) coefficients
// bound it from below and above over the whole element, and subdivision makes the bounds converge
// (Johnen, Remacle, Geuzaine, JCP 2013). Sampling det J at the nodes can miss an inversion; the
// Bezier bound cannot.
//
// Node order (VTK): corners 0..3, mid-nodes 4..9 on edges (0,1),(1,2),(2,0),(0,3),(1,3),(2,3).
// det J is taken with respect to the parametric coordinates (r,s,t) in which corner 1 is r=1,
// corner 2 s=1, corner 3 t=1; a straight tetrahedron has det J = 6 V.
#pragma once

#include <Eigen/Dense>

#include <array>

namespace afm
{

using QuadraticTetNodes = std::array<Eigen::Vector3d, 10>;

/// det J at the parametric point (r,s,t).
double quadraticTetDetJ(const QuadraticTetNodes& nodes, double r, double s, double t);

/// The 20 Bernstein coefficients of det J (degree 3), in the order of
/// bezierMultiIndex(i) = (a0,a1,a2,a3) with a0+a1+a2+a3 = 3, a_m the power of barycentric m.
std::array<double, 20> detJBezierCoefficients(const QuadraticTetNodes& nodes);
std::array<int, 4> bezierMultiIndex(int i);

/// lower <= min det J <= upper over the element. `certified` when the sign of the minimum is
/// decided: lower > tolerance (valid) or upper <= tolerance (a point with det J <= tolerance was
/// found). tolerance = 1e-12 times the scale of det J (product of the largest column norms), so
/// elements degenerate to rounding are not called valid.
struct DetJBounds
{
  double lower;
  double upper;
  double tolerance;
  bool certified;
  int subTetsVisited;
};
/// Best-first subdivision (8 children per level) of the sub-tetrahedron with the lowest Bezier
/// coefficient until the sign is certified, maxDepth is reached or maxSubTets were examined.
DetJBounds detJBounds(const QuadraticTetNodes& nodes, int maxDepth = 8, int maxSubTets = 4096);

/// A lower bound of det J over the element, tightened by subdivision until its sign is certified
/// (positive only for elements valid everywhere).
double minDetJLowerBound(const QuadraticTetNodes& nodes);

/// det J > tolerance everywhere in the element, certified; false when it cannot be certified.
bool isValidEverywhere(const QuadraticTetNodes& nodes);

/// Minimum of det J / (|J_1| |J_2| |J_3|) over the barycentric lattice with samplesPerEdge
/// intervals per edge (includes the nodes; the centroid too when samplesPerEdge is a multiple of
/// 4), times sqrt(2) so the regular straight tetrahedron gives 1. Same definition as
/// quadraticTetScaledJacobian in Geometry/Quality.h (which samples the nodes and centroid only);
/// 0 at points where a column vanishes.
double scaledJacobian(const QuadraticTetNodes& nodes, int samplesPerEdge = 8);

} // namespace afm
