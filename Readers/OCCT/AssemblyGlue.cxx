#include "AssemblyGlue.h"

#include "CreaseSplit.h"

#include <BOPAlgo_Builder.hxx>
#include <BOPAlgo_MakerVolume.hxx>
#include <BRepBndLib.hxx>
#include <BRepGProp.hxx>
#include <Bnd_Box.hxx>
#include <GProp_GProps.hxx>
#include <Message_ProgressScope.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_DataMapOfShapeInteger.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopTools_MapOfShape.hxx>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <utility>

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

namespace
{
// "solid 3", "solids 1 and 4", "solids 0, 2 and 5".
std::string solidList(const std::vector<size_t>& indices)
{
  std::string text = indices.size() == 1 ? "solid " : "solids ";
  for (size_t k = 0; k < indices.size(); ++k)
  {
    if (k > 0)
    {
      text += k + 1 == indices.size() ? " and " : ", ";
    }
    text += std::to_string(indices[k]);
  }
  return text;
}

// One General Fuse of `solids` with the fuzzy values `fuzzy` tried in turn until one succeeds.
// On success `images[i]` holds the solids that argument i became; `error` says why the last
// attempt failed otherwise.
bool generalFuse(const std::vector<TopoDS_Shape>& solids,
                 const std::vector<double>& fuzzy,
                 std::vector<std::vector<TopoDS_Shape>>& images,
                 std::string& error,
                 const Message_ProgressRange& progress)
{
  Message_ProgressScope scope(progress, "General Fuse", static_cast<double>(fuzzy.size()));
  for (const double tolerance : fuzzy)
  {
    BOPAlgo_Builder builder;
    TopTools_ListOfShape arguments;
    for (const auto& s : solids)
    {
      arguments.Append(s);
    }
    builder.SetArguments(arguments);
    builder.SetFuzzyValue(tolerance);
    builder.SetRunParallel(Standard_False);
    builder.SetNonDestructive(Standard_True);
    builder.Perform(scope.Next());
    if (scope.UserBreak())
    {
      error = "stopped";
      return false;
    }
    if (builder.HasErrors())
    {
      std::ostringstream out;
      builder.DumpErrors(out);
      error = out.str();
      while (!error.empty() && std::isspace(static_cast<unsigned char>(error.back())))
      {
        error.pop_back();
      }
      continue;
    }
    const TopoDS_Shape result = builder.Shape();
    TopTools_MapOfShape inResult;
    for (TopExp_Explorer ex(result, TopAbs_SOLID); ex.More(); ex.Next())
    {
      inResult.Add(ex.Current());
    }
    images.assign(solids.size(), {});
    for (size_t i = 0; i < solids.size(); ++i)
    {
      const TopTools_ListOfShape& modified = builder.Modified(solids[i]);
      if (modified.IsEmpty())
      {
        if (!builder.IsDeleted(solids[i]))
        {
          images[i].push_back(solids[i]);
        }
        continue;
      }
      for (TopTools_ListIteratorOfListOfShape it(modified); it.More(); it.Next())
      {
        if (it.Value().ShapeType() == TopAbs_SOLID && inResult.Contains(it.Value()))
        {
          images[i].push_back(it.Value());
        }
      }
    }
    return true;
  }
  return false;
}

std::vector<std::pair<size_t, size_t>> touchingPairs(const std::vector<TopoDS_Shape>& solids,
                                                     double tolerance)
{
  std::vector<Bnd_Box> boxes;
  for (const auto& s : solids)
  {
    boxes.push_back(boxOf(s));
    boxes.back().Enlarge(tolerance);
  }
  std::vector<std::pair<size_t, size_t>> pairs;
  for (size_t i = 0; i < boxes.size(); ++i)
  {
    for (size_t j = i + 1; j < boxes.size(); ++j)
    {
      if (!boxes[i].IsOut(boxes[j]))
      {
        pairs.emplace_back(i, j);
      }
    }
  }
  return pairs;
}
}

std::vector<TopoDS_Shape> glueTouchingSolids(const std::vector<TopoDS_Shape>& solids,
                                             double tolerance,
                                             double maxTolerance,
                                             std::vector<std::string>& warnings,
                                             const Message_ProgressRange& progress)
{
  const auto pairs = touchingPairs(solids, maxTolerance);
  if (pairs.empty())
  {
    return solids;
  }
  // Exact (tight) gluing first; a fuzzy value up to maxTolerance when that fails.
  std::vector<double> fuzzy;
  for (double t = tolerance; t <= maxTolerance * 1.0001; t *= 10)
  {
    fuzzy.push_back(t);
  }
  if (fuzzy.empty())
  {
    fuzzy.push_back(maxTolerance);
  }

  // The solids taking part in the gluing; those that cannot be glued drop out.
  std::vector<bool> active(solids.size(), false);
  for (const auto& p : pairs)
  {
    active[p.first] = active[p.second] = true;
  }
  // A part whose walls and flat ends are one B-spline (creases at C0 knot lines) hides the face
  // where it meets its neighbour from the General Fuse: divide such faces first.
  std::vector<TopoDS_Shape> parts = solids;
  for (size_t i = 0; i < solids.size(); ++i)
  {
    if (active[i])
    {
      parts[i] = splitFacesAtCreases(solids[i]).shape;
    }
  }
  // Each General Fuse below takes a step of its own (a range serves one algorithm only).
  Message_ProgressScope scope(progress, "Gluing", static_cast<double>(3 + pairs.size()));
  std::vector<TopoDS_Shape> glued = parts;
  std::vector<size_t> failed, overlapping;
  std::string failure;
  for (int round = 0; round < 3; ++round)
  {
    std::vector<size_t> members;
    std::vector<TopoDS_Shape> arguments;
    for (size_t i = 0; i < solids.size(); ++i)
    {
      if (active[i])
      {
        members.push_back(i);
        arguments.push_back(parts[i]);
      }
    }
    if (members.size() < 2)
    {
      break;
    }
    std::vector<std::vector<TopoDS_Shape>> images;
    std::string error;
    if (!generalFuse(arguments, fuzzy, images, error, scope.Next()))
    {
      if (scope.UserBreak())
      {
        warnings.emplace_back("gluing the touching solids was stopped; their meshes will not "
                              "conform");
        return solids;
      }
      // Find the pairs that cannot be glued and leave their solids out.
      failure = error;
      for (const auto& p : pairs)
      {
        if (!active[p.first] || !active[p.second])
        {
          continue;
        }
        std::vector<std::vector<TopoDS_Shape>> pairImages;
        std::string pairError;
        if (!generalFuse({ parts[p.first], parts[p.second] },
                         { fuzzy.back() },
                         pairImages,
                         pairError,
                         scope.Next()))
        {
          active[p.first] = active[p.second] = false;
          failed.push_back(p.first);
          failed.push_back(p.second);
        }
      }
      if (failed.empty())
      {
        // Every pair glues but not all together: give up on gluing this group.
        failed = members;
        break;
      }
      continue;
    }
    // A solid split in pieces, or a piece shared by two solids, means overlapping solids:
    // those keep their own shape and the others are glued again without them.
    std::vector<int> owners(members.size(), 0);
    TopTools_DataMapOfShapeInteger owner;
    bool overlap = false;
    for (size_t k = 0; k < members.size(); ++k)
    {
      if (images[k].size() != 1)
      {
        active[members[k]] = false;
        overlapping.push_back(members[k]);
        overlap = true;
      }
      for (const auto& image : images[k])
      {
        if (owner.IsBound(image))
        {
          const size_t other = static_cast<size_t>(owner.Find(image));
          for (const size_t m : { members[k], members[other] })
          {
            if (active[m])
            {
              active[m] = false;
              overlapping.push_back(m);
            }
          }
          overlap = true;
        }
        else
        {
          owner.Bind(image, static_cast<int>(k));
        }
      }
    }
    if (overlap)
    {
      continue;
    }
    for (size_t k = 0; k < members.size(); ++k)
    {
      glued[members[k]] = images[k].front();
    }
    break;
  }
  auto report = [&](std::vector<size_t> list, const std::string& one, const std::string& many)
  {
    if (list.empty())
    {
      return;
    }
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    warnings.push_back(solidList(list) + (list.size() == 1 ? one : many));
  };
  report(overlapping,
         " overlaps another solid and is kept as it is, not glued to its neighbours; meshes "
         "will not conform there",
         " overlap other solids and are kept as they are, not glued to their neighbours; "
         "meshes will not conform there");
  const std::string why = " (OCCT's General Fuse failed" +
                          (failure.empty() ? std::string() : ": " + failure) +
                          "); meshes will not conform at those contacts";
  report(failed,
         " touches other solids but could not be glued to them" + why,
         " touch other solids but could not be glued to them" + why);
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
  // Maker Volume makes a solid of every closed region, the voids between the parts of an
  // assembly (and the cavity of a hollow part) included. A void is bounded only by pieces of
  // single input faces that also bound another solid; a part has an outer face of its own, or
  // a face where it touches a neighbour that the file holds twice (once per part).
  TopTools_DataMapOfShapeInteger origins; // output face -> how many input faces it comes from
  for (const auto& f : faces)
  {
    const TopTools_ListOfShape& modified = maker.Modified(f);
    if (modified.IsEmpty())
    {
      if (!maker.IsDeleted(f))
      {
        origins.Bind(f, origins.IsBound(f) ? origins.Find(f) + 1 : 1);
      }
      continue;
    }
    for (TopTools_ListIteratorOfListOfShape it(modified); it.More(); it.Next())
    {
      const TopoDS_Shape& piece = it.Value();
      origins.Bind(piece, origins.IsBound(piece) ? origins.Find(piece) + 1 : 1);
    }
  }
  const TopoDS_Shape result = maker.Shape();
  TopTools_IndexedDataMapOfShapeListOfShape faceSolids;
  TopExp::MapShapesAndUniqueAncestors(result, TopAbs_FACE, TopAbs_SOLID, faceSolids);
  std::vector<TopoDS_Shape> solids;
  for (const auto& solid : solidsOf(result))
  {
    bool isVoid = true;
    for (TopExp_Explorer ex(solid, TopAbs_FACE); ex.More() && isVoid; ex.Next())
    {
      const TopoDS_Shape& face = ex.Current();
      const int from = origins.IsBound(face) ? origins.Find(face) : 0;
      const int bounding = faceSolids.Contains(face) ? faceSolids.FindFromKey(face).Extent() : 0;
      isVoid = from == 1 && bounding >= 2;
    }
    if (!isVoid)
    {
      solids.push_back(solid);
    }
  }
  return solids;
}
}
