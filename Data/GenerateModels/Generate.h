// Writing the whole model set: both IGES forms of every model plus models.json, or STEP copies.
#pragma once

#include "Manifest.h"

#include <filesystem>
#include <ostream>

namespace afm::data
{
// Relative tolerance for volumes, areas and bounding boxes between regenerated and committed files
// (the same computation on the same geometry, so only platform rounding can differ).
constexpr double kRelativeTolerance = 1e-6;

// Relative tolerance between a file read back and the original solid it was written from.
// BRepGProp's adaptive integration is exact to ~1e-12 on analytic faces but, on the NURBS faces of
// the B-Rep files, moves by up to ~1e-5 relative with its tolerance (connecting_rod: 8e-6).
constexpr double kReadBackTolerance = 1e-4;

// Builds and validates every model, writes <name>.igs (B-Rep) and <name>_trimmed.igs into
// `folder`, checks each file's entity types and read-back volume, writes models.json there and
// returns what it wrote. Throws on the first model or file that fails.
Manifest GenerateAll(const std::filesystem::path& folder, std::ostream& log);

// Writes <name>.step for every model into `folder`.
void WriteStepCopies(const std::filesystem::path& folder, std::ostream& log);

// Describes a file's entity counts as "186:1 514:1 ...".
std::string FormatEntityCounts(const std::map<int, int>& counts);
} // namespace afm::data
