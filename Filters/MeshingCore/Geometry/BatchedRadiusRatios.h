// S = 3r/R of many tetrahedra in one loop, for the two places that score many candidates: the
// smoother (some thirty trial positions per node, each on every tet of the node's star: most of
// the optimizer's time) and digging (some thirty apexes per front step on the same two faces).
// The terms are kept one array per component, so that the compiler evaluates two tets per
// instruction; each value is the same bit for bit as the one-tet class's in Quality.h.
#pragma once

#include "Quality.h"

#include <Eigen/Dense>

#include <array>
#include <cstddef>
#include <vector>

namespace afm
{

/// S of the tets of a vertex's star as that vertex moves (TetRadiusRatioOfMovingVertex each).
class StarRadiusRatios
{
public:
  /// Room for `count` tets, each to be set once.
  void resize(std::size_t count);
  /// Tet i of the star, whose vertex number `moving` is the one that moves.
  void set(std::size_t i, const std::array<Eigen::Vector3d, 4>& tet, int moving);
  /// S of every tet with the moving vertex at q, into out[0 .. count): bit for bit
  /// TetRadiusRatioOfMovingVertex(tet, moving)(q).
  void evaluate(const Eigen::Vector3d& q, double* out) const;
  /// S of tet i alone, the same value.
  double operator()(std::size_t i, const Eigen::Vector3d& q) const;

private:
  // The members of TetRadiusRatioOfMovingVertex, component by component.
  enum Term
  {
    Ax,
    Ay,
    Az,
    Ux,
    Uy,
    Uz,
    Vx,
    Vy,
    Vz,
    Ex,
    Ey,
    Ez,
    Nx,
    Ny,
    Nz,
    Mx,
    My,
    Mz,
    NNorm,
    NumTerms
  };
  const double* term(Term t) const { return Terms.data() + static_cast<std::size_t>(t) * Count; }
  double* term(Term t) { return Terms.data() + static_cast<std::size_t>(t) * Count; }

  std::size_t Count = 0;
  std::vector<double> Terms;
};

/// S of the tets (p0, p1, p2, apex) for many apexes: TetRadiusRatioOnFace(p0, p1, p2) on each.
class FaceRadiusRatios
{
public:
  FaceRadiusRatios(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2)
    : Face(p0, p1, p2)
  {
  }
  /// out[i] = S of (p0, p1, p2, apexes[i]) for i < count.
  void evaluate(const Eigen::Vector3d* apexes, std::size_t count, double* out) const;

private:
  TetRadiusRatioOnFace Face;
};

} // namespace afm
