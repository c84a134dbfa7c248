#include "Manifest.h"

#include "Json.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace afm::data
{
namespace
{
JsonValue SummaryToJson(const ShapeSummary& summary)
{
  JsonValue json = JsonValue::Object();
  json.Set("solids", JsonValue::Number(summary.solids));
  json.Set("shells", JsonValue::Number(summary.shells));
  json.Set("faces", JsonValue::Number(summary.faces));
  json.Set("edges", JsonValue::Number(summary.edges));
  json.Set("vertices", JsonValue::Number(summary.vertices));
  json.Set("volume", JsonValue::Number(summary.volume));
  json.Set("area", JsonValue::Number(summary.area));
  JsonValue bbox = JsonValue::Array();
  for (const double value : summary.bbox)
  {
    bbox.Append(JsonValue::Number(value));
  }
  json.Set("bbox", bbox);
  return json;
}

ShapeSummary SummaryFromJson(const JsonValue& json)
{
  ShapeSummary summary;
  summary.solids = json["solids"].AsInt();
  summary.shells = json["shells"].AsInt();
  summary.faces = json["faces"].AsInt();
  summary.edges = json["edges"].AsInt();
  summary.vertices = json["vertices"].AsInt();
  summary.volume = json["volume"].AsNumber();
  summary.area = json["area"].AsNumber();
  const std::vector<JsonValue>& bbox = json["bbox"].Items();
  if (bbox.size() != summary.bbox.size())
  {
    throw std::runtime_error("bbox must hold 6 numbers");
  }
  for (size_t i = 0; i < bbox.size(); ++i)
  {
    summary.bbox[i] = bbox[i].AsNumber();
  }
  return summary;
}
} // namespace

void WriteManifest(const Manifest& manifest, const std::filesystem::path& file)
{
  JsonValue root = JsonValue::Object();
  root.Set("units", JsonValue::String("mm"));
  root.Set("generator", JsonValue::String("afm_generate_models (Data/GenerateModels)"));
  JsonValue models = JsonValue::Array();
  for (const ModelRecord& model : manifest.models)
  {
    JsonValue entry = JsonValue::Object();
    entry.Set("name", JsonValue::String(model.name));
    entry.Set("description", JsonValue::String(model.description));
    entry.Set("original", SummaryToJson(model.original));
    JsonValue files = JsonValue::Array();
    for (const FileRecord& record : model.files)
    {
      JsonValue fileEntry = JsonValue::Object();
      fileEntry.Set("file", JsonValue::String(record.file));
      fileEntry.Set("form", JsonValue::String(record.form));
      JsonValue entities = JsonValue::Object();
      for (const auto& [type, count] : record.entities)
      {
        entities.Set(std::to_string(type), JsonValue::Number(count));
      }
      fileEntry.Set("entities", entities);
      fileEntry.Set("read_back", SummaryToJson(record.readBack));
      files.Append(fileEntry);
    }
    entry.Set("files", files);
    models.Append(entry);
  }
  root.Set("models", models);

  std::ofstream out(file, std::ios::binary);
  out << root.Dump();
  if (!out)
  {
    throw std::runtime_error("cannot write " + file.string());
  }
}

Manifest ReadManifest(const std::filesystem::path& file)
{
  std::ifstream in(file, std::ios::binary);
  if (!in)
  {
    throw std::runtime_error("cannot open " + file.string());
  }
  std::ostringstream text;
  text << in.rdbuf();
  try
  {
    const JsonValue root = ParseJson(text.str());
    Manifest manifest;
    for (const JsonValue& entry : root["models"].Items())
    {
      ModelRecord model;
      model.name = entry["name"].AsString();
      model.description = entry["description"].AsString();
      model.original = SummaryFromJson(entry["original"]);
      for (const JsonValue& fileEntry : entry["files"].Items())
      {
        FileRecord record;
        record.file = fileEntry["file"].AsString();
        record.form = fileEntry["form"].AsString();
        for (const auto& [type, count] : fileEntry["entities"].Members())
        {
          record.entities[std::stoi(type)] = count.AsInt();
        }
        record.readBack = SummaryFromJson(fileEntry["read_back"]);
        model.files.push_back(record);
      }
      manifest.models.push_back(model);
    }
    return manifest;
  }
  catch (const std::exception& error)
  {
    throw std::runtime_error(file.string() + ": " + error.what());
  }
}
} // namespace afm::data
