#include "ShapeSummary.h"

#include <BRepBndLib.hxx>
#include <BRepCheck_Analyzer.hxx>
#include <BRepGProp.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace afm::data
{
namespace
{
int CountDistinct(const TopoDS_Shape& shape, TopAbs_ShapeEnum type)
{
  TopTools_IndexedMapOfShape map;
  TopExp::MapShapes(shape, type, map);
  return map.Extent();
}

// Adaptive integration: the default Gauss rule is not accurate enough on NURBS read back from IGES
// for a 1e-6 relative comparison.
constexpr double kIntegrationTolerance = 1e-9;

double SolidVolume(const TopoDS_Shape& solid)
{
  GProp_GProps properties;
  BRepGProp::VolumeProperties(solid, properties, kIntegrationTolerance, /*OnlyClosed=*/true);
  return properties.Mass();
}

std::string Format(double value)
{
  std::ostringstream out;
  out.precision(12);
  out << value;
  return out.str();
}
} // namespace

ShapeSummary Summarize(const TopoDS_Shape& shape)
{
  ShapeSummary summary;
  summary.solids = CountDistinct(shape, TopAbs_SOLID);
  summary.shells = CountDistinct(shape, TopAbs_SHELL);
  summary.faces = CountDistinct(shape, TopAbs_FACE);
  summary.edges = CountDistinct(shape, TopAbs_EDGE);
  summary.vertices = CountDistinct(shape, TopAbs_VERTEX);

  TopTools_IndexedMapOfShape solids;
  TopExp::MapShapes(shape, TopAbs_SOLID, solids);
  for (int i = 1; i <= solids.Extent(); ++i)
  {
    summary.volume += SolidVolume(solids(i));
  }
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  for (int i = 1; i <= faces.Extent(); ++i)
  {
    GProp_GProps properties;
    BRepGProp::SurfaceProperties(faces(i), properties, kIntegrationTolerance);
    summary.area += properties.Mass();
  }

  Bnd_Box box;
  BRepBndLib::AddOptimal(shape, box, /*useTriangulation=*/false, /*useShapeTolerance=*/false);
  if (!box.IsVoid())
  {
    box.Get(summary.bbox[0],
            summary.bbox[1],
            summary.bbox[2],
            summary.bbox[3],
            summary.bbox[4],
            summary.bbox[5]);
  }
  return summary;
}

void RequireValidModel(const TopoDS_Shape& shape, const std::string& name)
{
  if (shape.IsNull() || CountDistinct(shape, TopAbs_SOLID) == 0)
  {
    throw std::runtime_error(name + ": the model holds no solid");
  }
  if (!BRepCheck_Analyzer(shape).IsValid())
  {
    throw std::runtime_error(name + ": BRepCheck_Analyzer rejects the model");
  }
  for (TopExp_Explorer it(shape, TopAbs_SOLID); it.More(); it.Next())
  {
    const double volume = SolidVolume(it.Current());
    if (!(volume > 0.0))
    {
      throw std::runtime_error(name + ": a solid has volume " + Format(volume));
    }
  }
}

std::vector<std::string> CompareSummaries(const ShapeSummary& expected,
                                          const ShapeSummary& actual,
                                          double relativeTolerance)
{
  std::vector<std::string> differences;
  auto compareCount = [&](const char* what, int want, int got)
  {
    if (want != got)
    {
      differences.push_back(std::string(what) + " " + std::to_string(want) + " expected, " +
                            std::to_string(got) + " found");
    }
  };
  compareCount("solids", expected.solids, actual.solids);
  compareCount("shells", expected.shells, actual.shells);
  compareCount("faces", expected.faces, actual.faces);
  compareCount("edges", expected.edges, actual.edges);
  compareCount("vertices", expected.vertices, actual.vertices);

  auto compareMeasure = [&](const char* what, double want, double got)
  {
    if (std::abs(want - got) > relativeTolerance * std::max(std::abs(want), 1e-300))
    {
      differences.push_back(std::string(what) + " " + Format(want) + " expected, " + Format(got) +
                            " found");
    }
  };
  compareMeasure("volume", expected.volume, actual.volume);
  compareMeasure("area", expected.area, actual.area);

  double diagonal = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    diagonal += std::pow(expected.bbox[i + 3] - expected.bbox[i], 2);
  }
  diagonal = std::sqrt(diagonal);
  static const char* const names[6] = { "xmin", "ymin", "zmin", "xmax", "ymax", "zmax" };
  for (int i = 0; i < 6; ++i)
  {
    if (std::abs(expected.bbox[i] - actual.bbox[i]) > relativeTolerance * diagonal)
    {
      differences.push_back(std::string("bounding box ") + names[i] + " " +
                            Format(expected.bbox[i]) + " expected, " + Format(actual.bbox[i]) +
                            " found");
    }
  }
  return differences;
}
} // namespace afm::data
