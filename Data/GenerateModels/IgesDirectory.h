// Entity statistics read straight from an IGES file's Directory Entry section, independent of OCCT.
#pragma once

#include <filesystem>
#include <map>

namespace afm::data
{
// Number of entities of each IGES entity type (columns 1-8 of the first line of every DE pair).
// Throws if the file cannot be opened or its DE section is malformed.
std::map<int, int> CountEntityTypes(const std::filesystem::path& file);
} // namespace afm::data
