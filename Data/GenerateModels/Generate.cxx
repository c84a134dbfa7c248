#include "Generate.h"

#include "IgesDirectory.h"
#include "IgesExport.h"
#include "IgesImport.h"
#include "ModelCatalog.h"

#include <cmath>
#include <stdexcept>

namespace afm::data
{
namespace
{
// Entity types each form must contain: the B-Rep structure over NURBS, or trimmed surfaces.
const std::vector<int> kBRepEntities = { 186, 514, 510, 508, 504, 502, 128, 126 };
const std::vector<int> kTrimmedEntities = { 144 };

void RequireEntities(const FileRecord& record, const std::vector<int>& required)
{
  for (const int type : required)
  {
    if (record.entities.count(type) == 0)
    {
      throw std::runtime_error(record.file + ": no entity of type " + std::to_string(type) +
                               " (has " + FormatEntityCounts(record.entities) + ")");
    }
  }
}

// A file is only good if it reads back into solids enclosing the original volume. Trimmed
// surfaces carry no solid membership, so sewing an assembly's faces need not give back its
// solids (two_boxes' shared face is written twice); there only the enclosed volume must agree.
void RequireFaithfulReadBack(const FileRecord& record, const ShapeSummary& original)
{
  const double volume = record.readBack.volume;
  const bool solidsMustMatch = record.form == "brep" || original.solids == 1;
  if ((solidsMustMatch && record.readBack.solids != original.solids) ||
      std::abs(volume - original.volume) > kReadBackTolerance * original.volume)
  {
    throw std::runtime_error(
      record.file + " reads back as " + std::to_string(record.readBack.solids) +
      " solid(s) of volume " + std::to_string(volume) + "; the model has " +
      std::to_string(original.solids) + " of volume " + std::to_string(original.volume));
  }
}

FileRecord WriteFile(const TopoDS_Shape& shape,
                     const std::filesystem::path& folder,
                     const std::string& name,
                     bool brep)
{
  FileRecord record;
  record.file = brep ? name + ".igs" : name + "_trimmed.igs";
  record.form = brep ? "brep" : "trimmed";
  const std::filesystem::path path = folder / record.file;
  if (brep)
  {
    WriteIgesBRep(shape, path);
  }
  else
  {
    WriteIgesTrimmed(shape, path);
  }
  record.entities = CountEntityTypes(path);
  RequireEntities(record, brep ? kBRepEntities : kTrimmedEntities);
  record.readBack = Summarize(ReadIgesAsSolids(path));
  return record;
}
} // namespace

std::string FormatEntityCounts(const std::map<int, int>& counts)
{
  std::string text;
  for (const auto& [type, count] : counts)
  {
    text += (text.empty() ? "" : " ") + std::to_string(type) + ":" + std::to_string(count);
  }
  return text;
}

Manifest GenerateAll(const std::filesystem::path& folder, std::ostream& log)
{
  std::filesystem::create_directories(folder);
  SilenceOcctMessages();
  Manifest manifest;
  for (const ModelDefinition& definition : ModelCatalog())
  {
    const TopoDS_Shape shape = definition.build();
    RequireValidModel(shape, definition.name);

    ModelRecord model;
    model.name = definition.name;
    model.description = definition.description;
    model.original = Summarize(shape);
    for (const bool brep : { true, false })
    {
      model.files.push_back(WriteFile(shape, folder, definition.name, brep));
      RequireFaithfulReadBack(model.files.back(), model.original);
    }
    log << definition.name << ": " << model.original.solids << " solid(s), " << model.original.faces
        << " faces, " << model.original.edges << " edges, volume " << model.original.volume
        << " mm^3\n";
    manifest.models.push_back(model);
  }
  WriteManifest(manifest, folder / "models.json");
  return manifest;
}

void WriteStepCopies(const std::filesystem::path& folder, std::ostream& log)
{
  std::filesystem::create_directories(folder);
  SilenceOcctMessages();
  for (const ModelDefinition& definition : ModelCatalog())
  {
    const TopoDS_Shape shape = definition.build();
    RequireValidModel(shape, definition.name);
    WriteStep(shape, folder / (definition.name + ".step"));
    log << "wrote " << (folder / (definition.name + ".step")).string() << "\n";
  }
}
} // namespace afm::data
