// The regeneration check behind the data.regenerate test.
#pragma once

#include <filesystem>
#include <ostream>

namespace afm::data
{
// Regenerates every model into `workFolder` (never `dataFolder`) and compares with the committed
// files in `dataFolder`: per file the IGES entity counts and the read-back summary (topology
// counts, volume, area, bounding box), and models.json record by record. Prints one line per
// mismatch, naming the file and what differs, and returns the number of mismatches.
int CheckAgainst(const std::filesystem::path& dataFolder,
                 const std::filesystem::path& workFolder,
                 std::ostream& log);
} // namespace afm::data
