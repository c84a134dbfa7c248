// The list of shipped models: name (file stem), one-line description, and builder.
#pragma once

#include <TopoDS_Shape.hxx>

#include <functional>
#include <string>
#include <vector>

namespace afm::data
{
struct ModelDefinition
{
  std::string name;
  std::string description;
  std::function<TopoDS_Shape()> build;
};

// All models, in the order they are written and listed in models.json.
const std::vector<ModelDefinition>& ModelCatalog();
} // namespace afm::data
