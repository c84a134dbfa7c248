#include "Manifest.h"

// nlohmann/json as ParaView's VTK ships it (VTK::nlohmannjson; the namespace is vtknlohmann).
#include "vtk_nlohmannjson.h"
#include VTK_NLOHMANN_JSON(json.hpp)

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace afm::data
{
namespace
{
// Keeps members in insertion order, as models.json lists them.
using Json = nlohmann::ordered_json;

Json SummaryToJson(const ShapeSummary& summary)
{
  Json json = Json::object();
  json["solids"] = summary.solids;
  json["shells"] = summary.shells;
  json["faces"] = summary.faces;
  json["edges"] = summary.edges;
  json["vertices"] = summary.vertices;
  json["volume"] = summary.volume;
  json["area"] = summary.area;
  json["bbox"] = summary.bbox;
  return json;
}

// A count: the file must hold an integer there, not a number that would be truncated.
int Count(const Json& value)
{
  if (!value.is_number_integer())
  {
    throw std::runtime_error("expected an integer, found " + value.dump());
  }
  return value.get<int>();
}

ShapeSummary SummaryFromJson(const Json& json)
{
  ShapeSummary summary;
  summary.solids = Count(json.at("solids"));
  summary.shells = Count(json.at("shells"));
  summary.faces = Count(json.at("faces"));
  summary.edges = Count(json.at("edges"));
  summary.vertices = Count(json.at("vertices"));
  summary.volume = json.at("volume").get<double>();
  summary.area = json.at("area").get<double>();
  const Json& bbox = json.at("bbox");
  if (!bbox.is_array() || bbox.size() != summary.bbox.size())
  {
    throw std::runtime_error("bbox must hold 6 numbers");
  }
  for (size_t i = 0; i < bbox.size(); ++i)
  {
    summary.bbox[i] = bbox[i].get<double>();
  }
  return summary;
}

// The layout of models.json, which the library's dump() cannot give: two-space indent, arrays of
// numbers on one line, floating-point numbers to 12 significant digits (exact for the counts, far
// finer than the check's 1e-6, and stable against last-digit noise of the integrations). Strings
// and integers are the library's.
void Write(std::string& out, const Json& value, int indent)
{
  const std::string pad(static_cast<size_t>(indent) + 2, ' ');
  const std::string close = "\n" + std::string(static_cast<size_t>(indent), ' ');
  if (value.is_number_float())
  {
    char text[32];
    std::snprintf(text, sizeof text, "%.12g", value.get<double>());
    out += text;
  }
  else if (value.is_array())
  {
    bool flat = true;
    for (const Json& item : value)
    {
      flat = flat && item.is_number();
    }
    out += '[';
    for (size_t i = 0; i < value.size(); ++i)
    {
      out += i == 0 ? "" : ",";
      out += flat ? (i == 0 ? "" : " ") : "\n" + pad;
      Write(out, value[i], indent + 2);
    }
    out += flat || value.empty() ? "]" : close + "]";
  }
  else if (value.is_object())
  {
    out += '{';
    bool first = true;
    for (const auto& member : value.items())
    {
      out += (first ? "\n" : ",\n") + pad + Json(member.key()).dump() + ": ";
      Write(out, member.value(), indent + 2);
      first = false;
    }
    out += value.empty() ? "}" : close + "}";
  }
  else
  {
    out += value.dump();
  }
}
} // namespace

void WriteManifest(const Manifest& manifest, const std::filesystem::path& file)
{
  Json root = Json::object();
  root["units"] = "mm";
  root["generator"] = "afm_generate_models (Data/GenerateModels)";
  Json models = Json::array();
  for (const ModelRecord& model : manifest.models)
  {
    Json entry = Json::object();
    entry["name"] = model.name;
    entry["description"] = model.description;
    entry["original"] = SummaryToJson(model.original);
    Json files = Json::array();
    for (const FileRecord& record : model.files)
    {
      Json fileEntry = Json::object();
      fileEntry["file"] = record.file;
      fileEntry["form"] = record.form;
      Json entities = Json::object();
      for (const auto& [type, count] : record.entities)
      {
        entities[std::to_string(type)] = count;
      }
      fileEntry["entities"] = entities;
      fileEntry["read_back"] = SummaryToJson(record.readBack);
      files.push_back(fileEntry);
    }
    entry["files"] = files;
    models.push_back(entry);
  }
  root["models"] = models;

  std::string text;
  Write(text, root, 0);
  text += '\n';
  std::ofstream out(file, std::ios::binary);
  out << text;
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
    const Json root = Json::parse(text.str());
    Manifest manifest;
    for (const Json& entry : root.at("models"))
    {
      ModelRecord model;
      model.name = entry.at("name").get<std::string>();
      model.description = entry.at("description").get<std::string>();
      model.original = SummaryFromJson(entry.at("original"));
      for (const Json& fileEntry : entry.at("files"))
      {
        FileRecord record;
        record.file = fileEntry.at("file").get<std::string>();
        record.form = fileEntry.at("form").get<std::string>();
        for (const auto& [type, count] : fileEntry.at("entities").items())
        {
          record.entities[std::stoi(type)] = Count(count);
        }
        record.readBack = SummaryFromJson(fileEntry.at("read_back"));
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
