// Closed triangle surfaces built in code for the tests: voxel solids (cubes, boxes with through
// holes, thin plates), icospheres, tori, hollow spheres, Schonhardt prisms and twisted octahedra.
#pragma once

#include "Tetrahedralizer.h"

#include <functional>

namespace afm::testing
{

/// Boundary of the union of unit voxels (i,j,k) in [0,nx)x[0,ny)x[0,nz) where filled(i,j,k),
/// scaled by `spacing`; every boundary square is split into two triangles. The solid must not
/// have voxels touching only along an edge or at a corner.
SurfaceTriangulation voxelSolid(int nx,
                                int ny,
                                int nz,
                                const std::function<bool(int, int, int)>& filled,
                                const Eigen::Vector3d& spacing = Eigen::Vector3d::Ones());

/// Cube [0,size]^3 with n x n squares on each side.
SurfaceTriangulation subdividedCube(int n, double size = 1.0);

/// Box with `holes` square through holes along z (1 or 3).
SurfaceTriangulation boxWithHoles(int holes);

/// Plate of 50 x 10 x 1 cells: thickness 1/50 of its length.
SurfaceTriangulation thinPlate();

/// Icosphere: icosahedron subdivided `level` times, outward normals.
SurfaceTriangulation icosphere(int level,
                               double radius = 1.0,
                               const Eigen::Vector3d& centre = Eigen::Vector3d::Zero());

/// Torus around z: tube radius r, centre-line radius R, nu x nv quads.
SurfaceTriangulation torus(double R, double r, int nu, int nv);

/// Sphere of radius 1 with a spherical cavity of radius 0.5 (two shells). When
/// `cavityOrientedOutward` the inner shell's normals are given pointing away from its centre
/// (the wrong way for a cavity), to test that orientation is detected.
SurfaceTriangulation hollowSphere(int level, bool cavityOrientedOutward = false);

/// Prism over a regular polygon (triangle by default) whose top is twisted by `twistDegrees` with
/// the side quads split along the reflex diagonals: 30 degrees gives the Schonhardt polyhedron,
/// which cannot be split into tetrahedra without a new node. `topScale` and `topShift` distort it
/// further.
SurfaceTriangulation twistedPrism(double twistDegrees,
                                  double topScale = 1.0,
                                  const Eigen::Vector3d& topShift = Eigen::Vector3d::Zero(),
                                  int sides = 3);

/// Subdivided cube with a few nodes moved to make needle and cap triangles.
SurfaceTriangulation cubeWithPoorTriangles();

/// Reverses the orientation of every triangle.
SurfaceTriangulation reversed(SurfaceTriangulation surface);

/// Enclosed volume (divergence theorem) of an outward-oriented surface.
double enclosedVolume(const SurfaceTriangulation& surface);

} // namespace afm::testing
