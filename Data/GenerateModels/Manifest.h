// models.json: per model the summary of the original solid(s), and per written file its IGES
// entity counts and the summary of the file read back (sewn into solids for trimmed files).
#pragma once

#include "ShapeSummary.h"

#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace afm::data
{
struct FileRecord
{
  std::string file;            // name inside the Data folder, e.g. "cube.igs"
  std::string form;            // "brep" (entity 186) or "trimmed" (entity 144)
  std::map<int, int> entities; // IGES entity type -> count, from the Directory Entry section
  ShapeSummary readBack;       // what IGESControl_Reader (and sewing) makes of the file
};

struct ModelRecord
{
  std::string name;
  std::string description;
  ShapeSummary original; // the solid(s) as modelled, before conversion and writing
  std::vector<FileRecord> files;
};

struct Manifest
{
  std::vector<ModelRecord> models;
};

void WriteManifest(const Manifest& manifest, const std::filesystem::path& file);
Manifest ReadManifest(const std::filesystem::path& file); // throws on a missing or bad file
} // namespace afm::data
