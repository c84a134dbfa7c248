// Independent checks of a tetrahedralization in the tests: indices, orientation (exact), face
// conformity, boundary faces equal to the input triangles, input points kept and used, volume, and
// quality statistics.
#pragma once

#include "Tetrahedralizer.h"

#include <array>
#include <string>

namespace afm::testing
{

struct MeshReport
{
  int tets = 0;
  int badTets = 0; // a vertex index out of range or repeated (such tets are not checked further)
  int nonPositive = 0; // orient3d <= 0 or floating-point volume <= 0
  int facesSharedByMoreThanTwo = 0;
  int facesSameSide = 0; // faces of two tets that lie on the same side of them (overlap)
  int boundaryFacesNotInInput = 0;
  int inputTrianglesNotOnce = 0; // input triangles not a face of exactly one tet
  int unusedInputPoints = 0;     // points of the input triangles that no tet uses
  int movedInputPoints = 0;      // input points not returned unchanged at their index
  bool operatorsMatch = true;    // one operator tag per tet
  double volume = 0;
  double enclosedVolume = 0;
  double relativeVolumeError = 0;
  double minQuality = 0;
  double meanQuality = 0;
  double fractionAbove08 = 0;
  double minDihedral = 0;
  std::array<int, operatorCount> operatorCounts{};
  bool valid() const
  {
    return badTets == 0 && nonPositive == 0 && facesSharedByMoreThanTwo == 0 &&
           facesSameSide == 0 && boundaryFacesNotInInput == 0 && inputTrianglesNotOnce == 0 &&
           unusedInputPoints == 0 && movedInputPoints == 0 && operatorsMatch &&
           relativeVolumeError < 1e-9;
  }
  std::string summary() const;
};

/// `input` must be oriented consistently (cavities into the cavity) for the enclosed volume; its
/// orientation does not matter for the face checks.
MeshReport checkMesh(const SurfaceTriangulation& input, const TetrahedralizeResult& result);

} // namespace afm::testing
