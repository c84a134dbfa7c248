// Independent checks of a tetrahedralization in the tests: orientation (exact), face conformity,
// boundary faces equal to the input triangles, volume, and quality statistics.
#pragma once

#include "Tetrahedralizer.h"

#include <array>
#include <string>

namespace afm::testing
{

struct MeshReport
{
  int tets = 0;
  int nonPositive = 0; // orient3d <= 0 or floating-point volume <= 0
  int facesSharedByMoreThanTwo = 0;
  int boundaryFacesNotInInput = 0;
  int inputTrianglesNotOnce = 0; // input triangles not a face of exactly one tet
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
    return nonPositive == 0 && facesSharedByMoreThanTwo == 0 && boundaryFacesNotInInput == 0 &&
           inputTrianglesNotOnce == 0 && relativeVolumeError < 1e-9;
  }
  std::string summary() const;
};

MeshReport checkMesh(const SurfaceTriangulation& input, const TetrahedralizeResult& result);

} // namespace afm::testing
