// Minimal ASCII legacy VTK writer for the tests (meshes for meshcheck.py and for viewing).
#pragma once

#include "Tetrahedralizer.h"

#include <string>

namespace afm::testing
{

/// UNSTRUCTURED_GRID of VTK_TETRA (type 10) with CELL_DATA scalars NormalizedRadiusRatio and
/// Operator. Returns false when the file cannot be written.
bool writeTetrahedraVtk(const std::string& path, const TetrahedralizeResult& mesh);

/// UNSTRUCTURED_GRID of VTK_TRIANGLE (type 5).
bool writeSurfaceVtk(const std::string& path, const SurfaceTriangulation& surface);

} // namespace afm::testing
