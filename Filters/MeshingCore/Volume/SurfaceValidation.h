// Checks that an input surface bounds a solid (finite coordinates, no duplicated points, no
// degenerate triangles, closed, edge-manifold, consistently oriented, not self-intersecting) and
// orients every shell so that its normals point out of the solid material: outer shells outward,
// cavity shells (inside another shell) into the cavity, found from nesting and signed volume.
#pragma once

#include "Tetrahedralizer.h"

#include <optional>
#include <string>

namespace afm
{

struct ValidatedSurface
{
  std::vector<std::array<int, 3>> triangles; // oriented out of the solid material
  int shellCount = 0;
  int flippedShells = 0; // shells whose orientation was reversed
  double enclosedVolume = 0;
};

struct SurfaceValidation
{
  std::optional<ValidatedSurface> surface;
  std::string error; // when !surface: what is wrong, with ids and coordinates
};

SurfaceValidation validateSurface(const SurfaceTriangulation& input);

} // namespace afm
