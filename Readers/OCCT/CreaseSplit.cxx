#include "CreaseSplit.h"

#include <Adaptor3d_Surface.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <GeomAdaptor_Surface.hxx>
#include <Geom_Surface.hxx>
#include <ShapeBuild_ReShape.hxx>
#include <ShapeExtend.hxx>
#include <ShapeUpgrade_FaceDivide.hxx>
#include <ShapeUpgrade_ShapeDivide.hxx>
#include <ShapeUpgrade_SplitSurface.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_HSequenceOfReal.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <gp_Pnt.hxx>
#include <gp_Vec.hxx>

#include <algorithm>
#include <cmath>

namespace afm
{
namespace
{
// A knot line is a crease where the derivative across it turns by more than this angle or its
// length changes by more than this factor, at one of the samples along the line.
const double maxTurnCosine = std::cos(20.0 * M_PI / 180.0);
constexpr double maxStretch = 3.0;
constexpr int samplesAlongLine = 9;

// The creases of `s` on [u0, u1] x [v0, v1] that are lines u = const (alongU) or v = const.
std::vector<double> creases(const Adaptor3d_Surface& s,
                            bool alongU,
                            double u0,
                            double u1,
                            double v0,
                            double v1)
{
  std::vector<double> out;
  const int intervals = alongU ? s.NbUIntervals(GeomAbs_C1) : s.NbVIntervals(GeomAbs_C1);
  if (intervals < 2)
  {
    return out;
  }
  TColStd_Array1OfReal bounds(1, intervals + 1);
  if (alongU)
  {
    s.UIntervals(bounds, GeomAbs_C1);
  }
  else
  {
    s.VIntervals(bounds, GeomAbs_C1);
  }
  const double first = alongU ? u0 : v0, last = alongU ? u1 : v1;
  const double across0 = alongU ? v0 : u0, across1 = alongU ? v1 : u1;
  const double step = 1e-6 * (last - first);
  for (int i = 2; i <= intervals; ++i)
  {
    const double t = bounds(i);
    if (!(t > first + 10 * step && t < last - 10 * step))
    {
      continue;
    }
    bool crease = false;
    for (int k = 0; k < samplesAlongLine && !crease; ++k)
    {
      const double w = across0 + (across1 - across0) * (k + 0.5) / samplesAlongLine;
      gp_Pnt p;
      gp_Vec du0, dv0, du1, dv1;
      if (alongU)
      {
        s.D1(t - step, w, p, du0, dv0);
        s.D1(t + step, w, p, du1, dv1);
      }
      else
      {
        s.D1(w, t - step, p, du0, dv0);
        s.D1(w, t + step, p, du1, dv1);
      }
      const gp_Vec& before = alongU ? du0 : dv0;
      const gp_Vec& after = alongU ? du1 : dv1;
      const double a = before.Magnitude(), b = after.Magnitude();
      if (!(a > 0) || !(b > 0))
      {
        continue; // at a pole the derivative has no direction
      }
      crease =
        before.Dot(after) < maxTurnCosine * a * b || std::max(a, b) > maxStretch * std::min(a, b);
    }
    if (crease)
    {
      out.push_back(t);
    }
  }
  return out;
}

bool hasCrease(const TopoDS_Face& face)
{
  const BRepAdaptor_Surface s(face);
  const double u0 = s.FirstUParameter(), u1 = s.LastUParameter();
  const double v0 = s.FirstVParameter(), v1 = s.LastVParameter();
  return !creases(s, true, u0, u1, v0, v1).empty() || !creases(s, false, u0, u1, v0, v1).empty();
}

// OCCT's surface splitter, told where to split: at the creases.
class CreaseSplitSurface : public ShapeUpgrade_SplitSurface
{
public:
  void Compute(const Standard_Boolean) override
  {
    const double u0 = myUSplitValues->First(), u1 = myUSplitValues->Last();
    const double v0 = myVSplitValues->First(), v1 = myVSplitValues->Last();
    const GeomAdaptor_Surface s(mySurface, u0, u1, v0, v1);
    auto sequence = [](const std::vector<double>& values)
    {
      Handle(TColStd_HSequenceOfReal) out = new TColStd_HSequenceOfReal();
      for (const double t : values)
      {
        out->Append(t);
      }
      return out;
    };
    SetUSplitValues(sequence(creases(s, true, u0, u1, v0, v1)));
    SetVSplitValues(sequence(creases(s, false, u0, u1, v0, v1)));
  }
};

CreaseSplit unchanged(const TopoDS_Shape& input, int faces)
{
  CreaseSplit result;
  result.shape = input;
  result.inputFaces = faces;
  result.originalFace.resize(static_cast<size_t>(faces));
  for (int f = 0; f < faces; ++f)
  {
    result.originalFace[static_cast<size_t>(f)] = f;
  }
  return result;
}
} // namespace

CreaseSplit splitFacesAtCreases(const TopoDS_Shape& input)
{
  TopTools_IndexedMapOfShape faces;
  TopExp::MapShapes(input, TopAbs_FACE, faces);
  int creased = 0;
  try
  {
    for (int f = 1; f <= faces.Extent(); ++f)
    {
      creased += hasCrease(TopoDS::Face(faces(f))) ? 1 : 0;
    }
    if (creased == 0)
    {
      return unchanged(input, faces.Extent());
    }
    ShapeUpgrade_ShapeDivide divide(input);
    Handle(ShapeUpgrade_FaceDivide) faceDivide = new ShapeUpgrade_FaceDivide();
    faceDivide->SetSplitSurfaceTool(new CreaseSplitSurface());
    divide.SetSplitFaceTool(faceDivide);
    if (!divide.Perform() || !divide.Status(ShapeExtend_DONE))
    {
      return unchanged(input, faces.Extent());
    }
    CreaseSplit result;
    result.shape = divide.Result();
    result.inputFaces = faces.Extent();
    result.creasedFaces = creased;
    TopTools_IndexedMapOfShape splitFaces, solidsBefore, solidsAfter;
    TopExp::MapShapes(result.shape, TopAbs_FACE, splitFaces);
    TopExp::MapShapes(input, TopAbs_SOLID, solidsBefore);
    TopExp::MapShapes(result.shape, TopAbs_SOLID, solidsAfter);
    if (solidsBefore.Extent() != solidsAfter.Extent())
    {
      return unchanged(input, faces.Extent());
    }
    // Each piece under the input face it came from; a piece of none means the division changed
    // more than the faces it split.
    result.originalFace.assign(static_cast<size_t>(splitFaces.Extent()), -1);
    const Handle(ShapeBuild_ReShape) context = divide.GetContext();
    for (int f = 1; f <= faces.Extent(); ++f)
    {
      for (TopExp_Explorer ex(context->Apply(faces(f)), TopAbs_FACE); ex.More(); ex.Next())
      {
        const int piece = splitFaces.FindIndex(ex.Current());
        if (piece > 0)
        {
          result.originalFace[static_cast<size_t>(piece - 1)] = f - 1;
        }
      }
    }
    if (std::find(result.originalFace.begin(), result.originalFace.end(), -1) !=
        result.originalFace.end())
    {
      return unchanged(input, faces.Extent());
    }
    return result;
  }
  catch (const Standard_Failure&)
  {
    return unchanged(input, faces.Extent());
  }
}
} // namespace afm
