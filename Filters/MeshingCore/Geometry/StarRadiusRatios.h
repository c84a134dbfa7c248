// S = 3r/R of every tetrahedron of a vertex's star as that vertex moves: the smoother scores
// some thirty trial positions per node on every tet of its star, and that was most of the
// optimizer's time. The fixed faces' terms are kept one array per component, so that one loop
// evaluates two tets per instruction.
#pragma once

#include "Quality.h"

#include <Eigen/Dense>

#include <array>
#include <cstddef>
#include <vector>

namespace afm
{

class StarRadiusRatios
{
public:
  /// Room for `count` tets, each to be set once.
  void resize(std::size_t count);
  std::size_t size() const { return Count; }
  /// Tet i of the star, whose vertex number `moving` is the one that moves.
  void set(std::size_t i, const std::array<Eigen::Vector3d, 4>& tet, int moving);
  /// S of every tet with the moving vertex at q, into out[0 .. size()): bit for bit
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

} // namespace afm
