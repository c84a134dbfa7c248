// Topology counts, volume and bounding box of a shape: what models.json records and what the
// regeneration check compares.
#pragma once

#include <TopoDS_Shape.hxx>

#include <array>
#include <string>
#include <vector>

namespace afm::data
{
struct ShapeSummary
{
  int solids = 0;
  int shells = 0;
  int faces = 0; // distinct faces: a face shared by two solids counts once
  int edges = 0; // distinct edges, degenerate ones (sphere poles) included
  int vertices = 0;
  double volume = 0.0;             // sum over the solids (BRepGProp)
  double area = 0.0;               // sum over the distinct faces (BRepGProp)
  std::array<double, 6> bbox = {}; // xmin, ymin, zmin, xmax, ymax, zmax, tolerances excluded
};

ShapeSummary Summarize(const TopoDS_Shape& shape);

// Throws unless the shape holds at least one solid, BRepCheck_Analyzer accepts it, and every
// solid has a positive volume.
void RequireValidModel(const TopoDS_Shape& shape, const std::string& name);

// Human-readable differences between two summaries (empty when they agree): counts must be
// equal, volume and area agree to `relativeTolerance`, bounding boxes to that fraction of the
// diagonal.
std::vector<std::string> CompareSummaries(const ShapeSummary& expected,
                                          const ShapeSummary& actual,
                                          double relativeTolerance);
} // namespace afm::data
