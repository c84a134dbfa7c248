// Reading an IGES file back into solids, the way the regeneration check verifies a file.
#pragma once

#include <TopoDS_Shape.hxx>

#include <filesystem>

namespace afm::data
{
// All roots of the file as one shape. Faces that do not already form solids (trimmed-surface
// files) are sewn, and each closed shell becomes an outward-oriented solid; a shell that stays
// open is kept as a shell so the counts show it. Throws if the file cannot be read.
TopoDS_Shape ReadIgesAsSolids(const std::filesystem::path& file);
} // namespace afm::data
