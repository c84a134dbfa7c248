// The growing volume mesh together with its front: points, tetrahedra (with the operator that
// made each one) and the front they leave. Adding or removing a tetrahedron updates the front.
#pragma once

#include "Front.h"
#include "Tetrahedralizer.h"

#include <array>
#include <vector>

namespace afm
{

using Tet = std::array<int, 4>;

/// Outward faces of a positively oriented tetrahedron (t0,t1,t2,t3).
std::array<Face, 4> outwardFaces(const Tet& t);

class MeshState
{
public:
  explicit MeshState(std::vector<Eigen::Vector3d> points);
  MeshState(const MeshState&) = delete; // the front refers to `points`
  MeshState& operator=(const MeshState&) = delete;

  std::vector<Eigen::Vector3d> points;
  Front front;
  std::vector<Tet> tets;
  std::vector<Operator> tetOperator;
  std::vector<bool> tetAlive;

  int addPoint(const Eigen::Vector3d& p);
  /// Adds a tetrahedron (assumed checked): its faces already on the front are consumed, the
  /// others become front faces facing into it. Returns the tetrahedron id.
  int addTet(const Tet& t, Operator op);
  /// Records a tetrahedron whose front changes were made elsewhere (merging ParallelFront's
  /// boxes). Returns the tetrahedron id.
  int recordTet(const Tet& t, Operator op);
  /// Removes a tetrahedron again, giving its volume back to the region to mesh.
  void removeTet(int tetId);
  /// Takes back the most recently added tetrahedron entirely (used to roll back a move).
  void popLastTet();
  /// How many of the tetrahedron's outward faces are front faces now (those it would consume).
  int consumedFaceCount(const Tet& t) const;
  double meshedVolume() const { return MeshedVolume; }
  int liveTetCount() const { return LiveTets; }

private:
  double MeshedVolume = 0;
  int LiveTets = 0;
};

} // namespace afm
