#include "CreaseSplit.h"
#include "ParameterDistortion.h"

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
const double maxTurnCosine = std::cos(distortingTurnDegrees * M_PI / 180.0);
constexpr double maxStretch = distortingStretch;
constexpr int samplesAlongLine = 9;
// Where the surface is one plane on both sides of a knot line, the line only kinks the
// parametrization: dividing there makes no piece better and can make needle faces (a flat cap
// that a B-spline spans as a degenerate end, its corners' knot lines running to its centre, was
// cut along its diagonals into triangles with 1.4 degree corners). Flat at a sample: the normals
// on the line and halfway to the neighbouring knot lines agree within this angle.
const double flatNormalCosine = std::cos(flatNormalDegrees * M_PI / 180.0);

enum class Crease
{
  None,    // smooth, or flat, at every sample along the line
  Partial, // a crease at some samples only (the line also runs through smooth or flat parts)
  Full     // a crease at every sample
};

struct Sample
{
  gp_Vec across; // the derivative across the line
  gp_Vec normal;
};

Sample sampleAt(const Adaptor3d_Surface& s, bool alongU, double t, double w)
{
  gp_Pnt p;
  gp_Vec du, dv;
  if (alongU)
  {
    s.D1(t, w, p, du, dv);
  }
  else
  {
    s.D1(w, t, p, du, dv);
  }
  return { alongU ? du : dv, du.Crossed(dv) };
}

bool parallel(const gp_Vec& a, const gp_Vec& b, double cosine)
{
  const double la = a.Magnitude(), lb = b.Magnitude();
  return la > 0 && lb > 0 && a.Dot(b) >= cosine * la * lb;
}

// The knot line at t (between the knot lines `previous` and `next`) of `s`, sampled at
// w in [across0, across1]: a crease where the derivative across it turns by more than
// maxTurnCosine or changes its length more than maxStretch times, unless the surface is flat there.
Crease creaseAt(const Adaptor3d_Surface& s,
                bool alongU,
                double t,
                double previous,
                double next,
                double across0,
                double across1,
                double step)
{
  int creased = 0, sampled = 0;
  for (int k = 0; k < samplesAlongLine; ++k)
  {
    const double w = across0 + (across1 - across0) * (k + 0.5) / samplesAlongLine;
    const Sample before = sampleAt(s, alongU, t - step, w),
                 after = sampleAt(s, alongU, t + step, w);
    const double a = before.across.Magnitude(), b = after.across.Magnitude();
    if (!(a > 0) || !(b > 0))
    {
      continue; // at a pole the derivative has no direction
    }
    ++sampled;
    if (!(before.across.Dot(after.across) < maxTurnCosine * a * b ||
          std::max(a, b) > maxStretch * std::min(a, b)))
    {
      continue;
    }
    const gp_Vec farBefore = sampleAt(s, alongU, 0.5 * (previous + t), w).normal;
    const gp_Vec farAfter = sampleAt(s, alongU, 0.5 * (t + next), w).normal;
    const bool flat = parallel(before.normal, after.normal, flatNormalCosine) &&
                      parallel(before.normal, farBefore, flatNormalCosine) &&
                      parallel(after.normal, farAfter, flatNormalCosine);
    creased += flat ? 0 : 1;
  }
  return creased == 0 ? Crease::None : creased == sampled ? Crease::Full : Crease::Partial;
}

// The creases of `s` on [u0, u1] x [v0, v1] that are lines u = const (alongU) or v = const; with
// fullOnly, only those that are creases at every sample.
std::vector<double> creases(const Adaptor3d_Surface& s,
                            bool alongU,
                            double u0,
                            double u1,
                            double v0,
                            double v1,
                            bool fullOnly = false)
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
    const double previous = std::max(first, bounds(i - 1)), next = std::min(last, bounds(i + 1));
    const Crease crease = creaseAt(s, alongU, t, previous, next, across0, across1, step);
    if (crease == Crease::Full || (crease == Crease::Partial && !fullOnly))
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

// OCCT's surface splitter, told where to split: at the creases (the full ones only, or all).
class CreaseSplitSurface : public ShapeUpgrade_SplitSurface
{
public:
  explicit CreaseSplitSurface(bool fullOnly)
    : fullOnly_(fullOnly)
  {
  }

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
    SetUSplitValues(sequence(creases(s, true, u0, u1, v0, v1, fullOnly_)));
    SetVSplitValues(sequence(creases(s, false, u0, u1, v0, v1, fullOnly_)));
  }

private:
  const bool fullOnly_;
};

// One division of `shape`'s faces at their creases. False where OCCT fails or the division
// changes the solids; else `shape` is the result (unchanged if nothing was divided) and
// origin[i] the face of the former shape that its face i is part of.
bool divideOnce(TopoDS_Shape& shape, bool fullOnly, std::vector<int>& origin)
{
  TopTools_IndexedMapOfShape faces, solidsBefore;
  TopExp::MapShapes(shape, TopAbs_FACE, faces);
  TopExp::MapShapes(shape, TopAbs_SOLID, solidsBefore);
  ShapeUpgrade_ShapeDivide divide(shape);
  Handle(ShapeUpgrade_FaceDivide) faceDivide = new ShapeUpgrade_FaceDivide();
  faceDivide->SetSplitSurfaceTool(new CreaseSplitSurface(fullOnly));
  divide.SetSplitFaceTool(faceDivide);
  divide.Perform(); // true when it divided something
  origin.resize(static_cast<size_t>(faces.Extent()));
  for (int f = 0; f < faces.Extent(); ++f)
  {
    origin[static_cast<size_t>(f)] = f;
  }
  if (!divide.Status(ShapeExtend_DONE))
  {
    return !divide.Status(ShapeExtend_FAIL); // nothing divided
  }
  const TopoDS_Shape result = divide.Result();
  TopTools_IndexedMapOfShape pieces, solidsAfter;
  TopExp::MapShapes(result, TopAbs_FACE, pieces);
  TopExp::MapShapes(result, TopAbs_SOLID, solidsAfter);
  if (solidsBefore.Extent() != solidsAfter.Extent())
  {
    return false;
  }
  // Each piece under the face it came from; a piece of none means the division changed more
  // than the faces it split.
  origin.assign(static_cast<size_t>(pieces.Extent()), -1);
  const Handle(ShapeBuild_ReShape) context = divide.GetContext();
  for (int f = 1; f <= faces.Extent(); ++f)
  {
    for (TopExp_Explorer ex(context->Apply(faces(f)), TopAbs_FACE); ex.More(); ex.Next())
    {
      const int piece = pieces.FindIndex(ex.Current());
      if (piece > 0)
      {
        origin[static_cast<size_t>(piece - 1)] = f - 1;
      }
    }
  }
  if (std::find(origin.begin(), origin.end(), -1) != origin.end())
  {
    return false;
  }
  shape = result;
  return true;
}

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
  try
  {
    bool anyCrease = false;
    for (int f = 1; f <= faces.Extent() && !anyCrease; ++f)
    {
      anyCrease = hasCrease(TopoDS::Face(faces(f)));
    }
    if (!anyCrease)
    {
      return unchanged(input, faces.Extent());
    }
    // The lines that are creases all along first, again on the pieces until none is left, so
    // that a knot line which is a crease across the walls but runs on through a flat cap is
    // divided in the walls only (the cap is a piece of its own by then); then whatever else is
    // a crease somewhere.
    CreaseSplit result = unchanged(input, faces.Extent());
    constexpr int maxFullPasses = 4;
    for (int pass = 0; pass <= maxFullPasses; ++pass)
    {
      const bool fullOnly = pass < maxFullPasses;
      const size_t before = result.originalFace.size();
      std::vector<int> origin;
      if (!divideOnce(result.shape, fullOnly, origin))
      {
        return unchanged(input, faces.Extent());
      }
      std::vector<int> composed(origin.size());
      for (size_t i = 0; i < origin.size(); ++i)
      {
        composed[i] = result.originalFace[static_cast<size_t>(origin[i])];
      }
      result.originalFace = composed;
      if (fullOnly && result.originalFace.size() == before)
      {
        pass = maxFullPasses - 1; // no full crease left: the last pass divides at the others
      }
    }
    std::vector<int> pieces(static_cast<size_t>(faces.Extent()), 0);
    for (const int f : result.originalFace)
    {
      ++pieces[static_cast<size_t>(f)];
    }
    result.creasedFaces =
      static_cast<int>(std::count_if(pieces.begin(), pieces.end(), [](int n) { return n > 1; }));
    return result;
  }
  catch (const Standard_Failure&)
  {
    return unchanged(input, faces.Extent());
  }
}
} // namespace afm
