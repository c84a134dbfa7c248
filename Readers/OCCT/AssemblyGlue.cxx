#include "AssemblyGlue.h"

#include <BOPAlgo_Builder.hxx>
#include <BOPAlgo_MakerVolume.hxx>
#include <BRepBndLib.hxx>
#include <BRepGProp.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_ListOfShape.hxx>

#include <algorithm>
#include <cmath>

namespace afm
{
namespace
{
Bnd_Box boxOf(const TopoDS_Shape& shape)
{
  Bnd_Box box;
  BRepBndLib::Add(shape, box, Standard_False);
  return box;
}

std::vector<TopoDS_Shape> solidsOf(const TopoDS_Shape& shape)
{
  std::vector<TopoDS_Shape> solids;
  for (TopExp_Explorer ex(shape, TopAbs_SOLID); ex.More(); ex.Next())
  {
    solids.push_back(ex.Current());
  }
  return solids;
}

struct FaceKey
{
  double area;
  gp_Pnt centre;
  Bnd_Box box;
};
}

std::vector<TopoDS_Shape> glueTouchingSolids(const std::vector<TopoDS_Shape>& solids,
                                             double tolerance,
                                             std::vector<std::string>& warnings,
                                             const Message_ProgressRange& progress)
{
  if (solids.size() < 2)
  {
    return solids;
  }
  bool touching = false;
  std::vector<Bnd_Box> boxes;
  for (const auto& s : solids)
  {
    boxes.push_back(boxOf(s));
    boxes.back().Enlarge(tolerance);
  }
  for (size_t i = 0; i < boxes.size() && !touching; ++i)
  {
    for (size_t j = i + 1; j < boxes.size() && !touching; ++j)
    {
      touching = !boxes[i].IsOut(boxes[j]);
    }
  }
  if (!touching)
  {
    return solids;
  }
  BOPAlgo_Builder builder;
  TopTools_ListOfShape arguments;
  for (const auto& s : solids)
  {
    arguments.Append(s);
  }
  builder.SetArguments(arguments);
  builder.SetFuzzyValue(tolerance);
  builder.SetRunParallel(Standard_False);
  builder.Perform(progress);
  if (builder.HasErrors())
  {
    warnings.emplace_back("touching solids could not be glued; their meshes will not conform");
    return solids;
  }
  std::vector<TopoDS_Shape> glued = solidsOf(builder.Shape());
  if (glued.size() != solids.size())
  {
    warnings.emplace_back("some solids overlap (gluing them would give " +
                          std::to_string(glued.size()) + " solids instead of " +
                          std::to_string(solids.size()) + "); they are kept as they are");
    return solids;
  }
  return glued;
}

bool hasCoincidentFaces(const std::vector<TopoDS_Shape>& faces, double tolerance)
{
  std::vector<FaceKey> keys;
  keys.reserve(faces.size());
  for (const auto& f : faces)
  {
    GProp_GProps props;
    BRepGProp::SurfaceProperties(f, props);
    keys.push_back({ props.Mass(), props.CentreOfMass(), boxOf(f) });
  }
  for (size_t i = 0; i < keys.size(); ++i)
  {
    for (size_t j = i + 1; j < keys.size(); ++j)
    {
      const double areaTol = std::max(keys[i].area, keys[j].area) * 1e-6 + tolerance * tolerance;
      if (std::abs(keys[i].area - keys[j].area) > areaTol ||
          keys[i].centre.Distance(keys[j].centre) > tolerance)
      {
        continue;
      }
      const double d = std::sqrt(std::abs(keys[i].box.SquareExtent() - keys[j].box.SquareExtent()));
      if (d <= tolerance)
      {
        return true;
      }
    }
  }
  return false;
}

std::vector<TopoDS_Shape> solidsFromFaces(const std::vector<TopoDS_Shape>& faces,
                                          double tolerance,
                                          const Message_ProgressRange& progress)
{
  BOPAlgo_MakerVolume maker;
  TopTools_ListOfShape arguments;
  for (const auto& f : faces)
  {
    arguments.Append(f);
  }
  maker.SetArguments(arguments);
  maker.SetFuzzyValue(tolerance);
  maker.SetRunParallel(Standard_False);
  maker.SetIntersect(Standard_True);
  maker.SetAvoidInternalShapes(Standard_True);
  maker.Perform(progress);
  if (maker.HasErrors())
  {
    return {};
  }
  return solidsOf(maker.Shape());
}
}
