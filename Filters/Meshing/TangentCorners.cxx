#include "TangentCorners.h"

#include <BRepAdaptor_Curve.hxx>
#include <BRepClass_FaceClassifier.hxx>
#include <BRep_Tool.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <Geom2d_Curve.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Vertex.hxx>

#include <algorithm>
#include <cmath>

namespace afm
{
namespace
{
constexpr double kCuspDegrees = 3;    // the corner's angle: tangents, and chords near it
constexpr double kGoodDegrees = 30;   // the tip triangle's angle a pin aims for
constexpr double kMinGain = 1.5;      // a pin must improve the tip triangle's angle this much
constexpr double kMaxFraction = 0.45; // of each edge; pins at both ends leave a middle
constexpr int kSamples = 24;
constexpr double kMaxStretch = 5; // of the size at the tip: the neighbouring faces still take it

// One edge seen from the corner's vertex: points at arc lengths from it, on the curve and on
// the face's pcurve.
struct EdgeFromCorner
{
  int index = -1; // in the edge map, from 0
  bool atFirst = false;
  double tCorner = 0, length = 0;
  BRepAdaptor_Curve curve; // of the forward edge
  Handle(Geom2d_Curve) pcurve;

  EdgeFromCorner(const TopoDS_Edge& oriented,
                 const TopoDS_Face& face,
                 bool cornerAtWireStart,
                 int edgeIndex)
    : index(edgeIndex)
  {
    const TopoDS_Edge edge = TopoDS::Edge(oriented.Oriented(TopAbs_FORWARD));
    curve.Initialize(edge);
    // The wire runs through a reversed edge from its last parameter to its first.
    const bool reversed = oriented.Orientation() == TopAbs_REVERSED;
    atFirst = cornerAtWireStart != reversed;
    double p0, p1;
    pcurve = BRep_Tool::CurveOnSurface(edge, face, p0, p1);
    tCorner = atFirst ? curve.FirstParameter() : curve.LastParameter();
  }
  // The curve's direction away from the corner (zero where its derivative vanishes).
  gp_Vec away() const
  {
    gp_Pnt p;
    gp_Vec d;
    curve.D1(tCorner, p, d);
    return atFirst ? d : -d;
  }
  // The curve parameter at arc length d from the corner (NaN if OCCT cannot tell).
  double parameterAt(double d) const
  {
    GCPnts_AbscissaPoint at(curve, atFirst ? d : -d, tCorner);
    return at.IsDone() ? at.Parameter() : std::nan("");
  }
};

double degreesBetween(const gp_Pnt& tip, const gp_Pnt& a, const gp_Pnt& b)
{
  const gp_Vec u(tip, a), v(tip, b);
  if (u.Magnitude() <= 0 || v.Magnitude() <= 0)
    return 0;
  return u.Angle(v) * 180.0 / M_PI;
}

// The tip triangle's angle with its far corners at arc length d on both edges.
double tipDegrees(const EdgeFromCorner& a, const EdgeFromCorner& b, const gp_Pnt& tip, double d)
{
  const double ta = a.parameterAt(d), tb = b.parameterAt(d);
  if (std::isnan(ta) || std::isnan(tb))
    return 0;
  return degreesBetween(tip, a.curve.Value(ta), b.curve.Value(tb));
}

// Whether the edges leave the corner in the same direction (measured first by their tangents,
// which is cheap, then by chords at a hundredth of the shorter edge), with their lengths.
bool zeroAngle(EdgeFromCorner& a, EdgeFromCorner& b, const gp_Pnt& tip)
{
  const gp_Vec u = a.away(), v = b.away();
  if (u.Magnitude() <= 0 || v.Magnitude() <= 0 || u.Angle(v) * 180.0 / M_PI >= kCuspDegrees)
    return false;
  a.length = GCPnts_AbscissaPoint::Length(a.curve);
  b.length = GCPnts_AbscissaPoint::Length(b.curve);
  const double shorter = std::min(a.length, b.length);
  return shorter > 0 && tipDegrees(a, b, tip, 0.01 * shorter) < kCuspDegrees;
}

// The pin length for the zero-angle corner between edges a and b at `tip`, or 0.
double pinLength(const EdgeFromCorner& a,
                 const EdgeFromCorner& b,
                 const gp_Pnt& tip,
                 const TopoDS_Face& face,
                 double sizeAtTip,
                 double maxLength)
{
  const double shorter = std::min(a.length, b.length);
  const double longest = std::min({ kMaxFraction * shorter, maxLength, kMaxStretch * sizeAtTip });
  const double first = std::min(sizeAtTip, longest);
  if (!(longest > first))
    return 0;
  const double before = tipDegrees(a, b, tip, first);
  double best = first, bestDegrees = before;
  for (int k = 1; k <= kSamples && bestDegrees < kGoodDegrees; ++k)
  {
    const double d = first + (longest - first) * k / kSamples;
    const double degrees = tipDegrees(a, b, tip, d);
    if (degrees > bestDegrees)
    {
      best = d;
      bestDegrees = degrees;
    }
  }
  // (Zero degrees: OCCT could not place the points.)
  if (!(bestDegrees > 0) || bestDegrees < kMinGain * before || a.pcurve.IsNull() ||
      b.pcurve.IsNull())
    return 0;
  // The tip triangle must lie on the face: not so at a corner of 360 degrees.
  const gp_Pnt2d ua = a.pcurve->Value(a.parameterAt(best)),
                 ub = b.pcurve->Value(b.parameterAt(best));
  const gp_Pnt2d middle(0.5 * (ua.X() + ub.X()), 0.5 * (ua.Y() + ub.Y()));
  BRepClass_FaceClassifier inside(face, middle, BRep_Tool::Tolerance(face));
  return inside.State() == TopAbs_IN ? best : 0;
}
} // namespace

std::vector<TangentCornerPin> tangentCornerPins(
  const TopTools_IndexedMapOfShape& faces,
  const TopTools_IndexedMapOfShape& edges,
  const std::function<std::vector<TopoDS_Edge>(const TopoDS_Wire&, const TopoDS_Face&)>& wireEdges,
  const std::function<double(const gp_Pnt&)>& size,
  const std::function<double(int)>& maxLength)
{
  std::vector<TangentCornerPin> pins(static_cast<size_t>(edges.Extent()));
  for (int f = 1; f <= faces.Extent(); ++f)
  {
    const TopoDS_Face face = TopoDS::Face(faces(f).Oriented(TopAbs_FORWARD));
    for (TopExp_Explorer wires(face, TopAbs_WIRE); wires.More(); wires.Next())
    {
      // A pole's degenerate edge between two edges makes no corner of its own: skip it.
      std::vector<TopoDS_Edge> loop;
      for (const TopoDS_Edge& edge : wireEdges(TopoDS::Wire(wires.Current()), face))
        if (!BRep_Tool::Degenerated(edge) && BRep_Tool::IsGeometric(edge) &&
            edges.FindIndex(edge) > 0)
          loop.push_back(edge);
      for (size_t k = 0; loop.size() >= 2 && k < loop.size(); ++k)
      {
        const TopoDS_Edge& into = loop[k];
        const TopoDS_Edge& out = loop[(k + 1) % loop.size()];
        const TopoDS_Vertex corner = TopExp::LastVertex(into, Standard_True);
        if (corner.IsNull() || !corner.IsSame(TopExp::FirstVertex(out, Standard_True)))
          continue;
        try
        {
          EdgeFromCorner a(into, face, false, edges.FindIndex(into) - 1);
          EdgeFromCorner b(out, face, true, edges.FindIndex(out) - 1);
          const gp_Pnt tip = BRep_Tool::Pnt(corner);
          if (!zeroAngle(a, b, tip))
            continue;
          const double sizeAtTip = size(tip);
          const double length =
            pinLength(a, b, tip, face, sizeAtTip, std::min(maxLength(a.index), maxLength(b.index)));
          for (const EdgeFromCorner* e : { &a, &b })
          {
            double& pin = e->atFirst ? pins[static_cast<size_t>(e->index)].fromFirst
                                     : pins[static_cast<size_t>(e->index)].fromLast;
            pin = std::max(pin, length);
          }
        }
        catch (const Standard_Failure&)
        {
          // A corner OCCT cannot measure keeps the size field's nodes.
        }
      }
    }
  }
  return pins;
}

} // namespace afm
