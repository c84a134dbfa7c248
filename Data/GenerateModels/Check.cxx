#include "Check.h"

#include "Generate.h"
#include "IgesDirectory.h"
#include "IgesImport.h"

#include <set>
#include <sstream>
#include <stdexcept>

namespace afm::data
{
namespace
{
class MismatchLog
{
public:
  explicit MismatchLog(std::ostream& log)
    : log_(log)
  {
  }

  void Add(const std::string& where, const std::string& what)
  {
    log_ << "MISMATCH " << where << ": " << what << "\n";
    ++count_;
  }

  void AddAll(const std::string& where, const std::vector<std::string>& differences)
  {
    for (const std::string& difference : differences)
    {
      Add(where, difference);
    }
  }

  int Count() const { return count_; }

private:
  std::ostream& log_;
  int count_ = 0;
};

std::vector<std::string> CompareEntities(const std::map<int, int>& expected,
                                         const std::map<int, int>& actual)
{
  std::set<int> types;
  for (const auto& entry : expected)
  {
    types.insert(entry.first);
  }
  for (const auto& entry : actual)
  {
    types.insert(entry.first);
  }
  std::vector<std::string> differences;
  for (const int type : types)
  {
    const int want = expected.count(type) ? expected.at(type) : 0;
    const int got = actual.count(type) ? actual.at(type) : 0;
    if (want != got)
    {
      differences.push_back("entity type " + std::to_string(type) + ": " + std::to_string(want) +
                            " expected, " + std::to_string(got) + " found");
    }
  }
  return differences;
}

const FileRecord* FindFile(const ModelRecord& model, const std::string& file)
{
  for (const FileRecord& record : model.files)
  {
    if (record.file == file)
    {
      return &record;
    }
  }
  return nullptr;
}

// The committed IGES file against the freshly written one, each parsed and read back on its own.
void CheckCommittedFile(const std::filesystem::path& dataFolder,
                        const FileRecord& fresh,
                        MismatchLog& mismatches)
{
  const std::filesystem::path path = dataFolder / fresh.file;
  if (!std::filesystem::exists(path))
  {
    mismatches.Add(fresh.file, "missing from " + dataFolder.string());
    return;
  }
  try
  {
    mismatches.AddAll(fresh.file, CompareEntities(fresh.entities, CountEntityTypes(path)));
    mismatches.AddAll(
      fresh.file + " (read back)",
      CompareSummaries(fresh.readBack, Summarize(ReadIgesAsSolids(path)), kRelativeTolerance));
  }
  catch (const std::exception& error)
  {
    mismatches.Add(fresh.file, error.what());
  }
}

// The committed models.json record against the regenerated one.
void CheckManifestModel(const ModelRecord& fresh,
                        const ModelRecord& committed,
                        MismatchLog& mismatches)
{
  const std::string where = "models.json " + fresh.name;
  if (committed.description != fresh.description)
  {
    mismatches.Add(where, "description differs");
  }
  mismatches.AddAll(where + " original",
                    CompareSummaries(fresh.original, committed.original, kRelativeTolerance));
  for (const FileRecord& freshFile : fresh.files)
  {
    const FileRecord* committedFile = FindFile(committed, freshFile.file);
    if (!committedFile)
    {
      mismatches.Add(where, "no record of " + freshFile.file);
      continue;
    }
    const std::string fileWhere = "models.json " + freshFile.file;
    if (committedFile->form != freshFile.form)
    {
      mismatches.Add(fileWhere,
                     "form " + committedFile->form + " recorded, " + freshFile.form + " generated");
    }
    mismatches.AddAll(fileWhere, CompareEntities(freshFile.entities, committedFile->entities));
    mismatches.AddAll(
      fileWhere + " read_back",
      CompareSummaries(freshFile.readBack, committedFile->readBack, kRelativeTolerance));
  }
  if (committed.files.size() != fresh.files.size())
  {
    mismatches.Add(where,
                   std::to_string(committed.files.size()) + " files recorded, " +
                     std::to_string(fresh.files.size()) + " generated");
  }
}
} // namespace

int CheckAgainst(const std::filesystem::path& dataFolder,
                 const std::filesystem::path& workFolder,
                 std::ostream& log)
{
  MismatchLog mismatches(log);
  // Never regenerate over the committed files; elsewhere, writing replaces only our own files.
  if (std::filesystem::exists(workFolder) && std::filesystem::equivalent(workFolder, dataFolder))
  {
    throw std::runtime_error("--work must not be the folder being checked");
  }
  std::ostringstream generationLog; // the per-model lines would only repeat the committed summary
  const Manifest fresh = GenerateAll(workFolder, generationLog);

  Manifest committed;
  try
  {
    committed = ReadManifest(dataFolder / "models.json");
  }
  catch (const std::exception& error)
  {
    mismatches.Add("models.json", error.what());
  }

  int files = 0;
  std::set<std::string> generatedNames;
  for (const ModelRecord& model : fresh.models)
  {
    generatedNames.insert(model.name);
    for (const FileRecord& record : model.files)
    {
      CheckCommittedFile(dataFolder, record, mismatches);
      ++files;
    }
    const ModelRecord* committedModel = nullptr;
    for (const ModelRecord& candidate : committed.models)
    {
      committedModel = candidate.name == model.name ? &candidate : committedModel;
    }
    if (committedModel)
    {
      CheckManifestModel(model, *committedModel, mismatches);
    }
    else if (!committed.models.empty())
    {
      mismatches.Add("models.json", "no record of model " + model.name);
    }
  }
  for (const ModelRecord& model : committed.models)
  {
    if (generatedNames.count(model.name) == 0)
    {
      mismatches.Add("models.json", "model " + model.name + " is no longer generated");
    }
  }

  log << "compared " << files << " IGES files of " << fresh.models.size() << " models in "
      << dataFolder.string() << " with " << workFolder.string() << ": " << mismatches.Count()
      << " mismatch(es)"
      << (mismatches.Count() ? " (expected: regenerated now; found: committed)" : "") << "\n";
  return mismatches.Count();
}
} // namespace afm::data
