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
constexpr double kZipBelowDegrees = 15; // a tip no pin gets this far is zipped
constexpr double kZipGap = 0.25;        // of the size at the tip: how far apart zipped edges may be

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

// Whether the middle of the points at arc length d on both edges lies on the face (not so at a
// corner of 360 degrees).
bool onFace(const EdgeFromCorner& a, const EdgeFromCorner& b, const TopoDS_Face& face, double d)
{
  if (a.pcurve.IsNull() || b.pcurve.IsNull())
    return false;
  const gp_Pnt2d ua = a.pcurve->Value(a.parameterAt(d)), ub = b.pcurve->Value(b.parameterAt(d));
  const gp_Pnt2d middle(0.5 * (ua.X() + ub.X()), 0.5 * (ua.Y() + ub.Y()));
  BRepClass_FaceClassifier inside(face, middle, BRep_Tool::Tolerance(face));
  return inside.State() == TopAbs_IN;
}

// The pin length for the zero-angle corner between edges a and b at `tip`, or 0; bestDegrees is
// the largest tip angle a pin can give (0 when none was measured).
double pinLength(const EdgeFromCorner& a,
                 const EdgeFromCorner& b,
                 const gp_Pnt& tip,
                 const TopoDS_Face& face,
                 double sizeAtTip,
                 double maxLength,
                 double& bestDegrees)
{
  bestDegrees = 0;
  const double shorter = std::min(a.length, b.length);
  const double longest = std::min({ kMaxFraction * shorter, maxLength, kMaxStretch * sizeAtTip });
  const double first = std::min(sizeAtTip, longest);
  if (!(longest > first))
    return 0;
  const double before = tipDegrees(a, b, tip, first);
  double best = first;
  bestDegrees = before;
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
  if (!(bestDegrees > 0) || bestDegrees < kMinGain * before)
    return 0;
  return onFace(a, b, face, best) ? best : 0;
}

// The zip length for the zero-angle corner between edges a and b at `tip`, or 0: the longest
// arc length (sampled, at most 0.45 of either edge) up to which the edges' points at equal arc
// lengths stay within kZipGap * sizeAtTip of each other, when it is at least sizeAtTip.
double zipLength(const EdgeFromCorner& a,
                 const EdgeFromCorner& b,
                 const TopoDS_Face& face,
                 double sizeAtTip)
{
  const double longest = kMaxFraction * std::min(a.length, b.length);
  if (!(longest >= sizeAtTip))
    return 0;
  const int samples = std::min(200, 4 * static_cast<int>(std::ceil(longest / sizeAtTip)));
  double zipped = 0;
  for (int k = 1; k <= samples; ++k)
  {
    const double d = longest * k / samples;
    const double ta = a.parameterAt(d), tb = b.parameterAt(d);
    if (std::isnan(ta) || std::isnan(tb) ||
        a.curve.Value(ta).Distance(b.curve.Value(tb)) > kZipGap * sizeAtTip)
      break;
    zipped = d;
  }
  return zipped >= sizeAtTip && onFace(a, b, face, 0.5 * zipped) ? zipped : 0;
}

// One zero-angle corner of a face: its two edge ends and what is done there.
struct Corner
{
  int edge[2];
  bool atFirst[2];
  double pin = 0, zip = 0, spacing = 0;
};
} // namespace

TangentCorners tangentCorners(
  const TopTools_IndexedMapOfShape& faces,
  const TopTools_IndexedMapOfShape& edges,
  const std::function<std::vector<TopoDS_Edge>(const TopoDS_Wire&, const TopoDS_Face&)>& wireEdges,
  const std::function<double(const gp_Pnt&)>& size,
  const std::function<double(int)>& maxLength)
{
  // The faces of each edge (by index - 1), each once.
  std::vector<std::vector<int>> edgeFaces(static_cast<size_t>(edges.Extent()));
  for (int f = 1; f <= faces.Extent(); ++f)
    for (TopExp_Explorer ex(faces(f), TopAbs_EDGE); ex.More(); ex.Next())
    {
      const int e = edges.FindIndex(ex.Current()) - 1;
      if (e >= 0 && std::find(edgeFaces[e].begin(), edgeFaces[e].end(), f) == edgeFaces[e].end())
        edgeFaces[e].push_back(f);
    }
  // Zipping lets the faces on the other sides of the two edges meet along the zipped part: they
  // must be two faces, neither this one (not across a seam, nor one face pinched onto itself).
  const auto zippable = [&edgeFaces](int f, int a, int b)
  {
    const std::vector<int>&fa = edgeFaces[static_cast<size_t>(a)],
          &fb = edgeFaces[static_cast<size_t>(b)];
    if (a == b || fa.size() != 2 || fb.size() != 2)
      return false;
    const int g = fa[0] == f ? fa[1] : fa[0], h = fb[0] == f ? fb[1] : fb[0];
    return g != f && h != f && g != h;
  };
  std::vector<Corner> corners;
  // The corner between the edge `into` ends at and the edge `out` starts from (in the wires'
  // direction), if it is one of zero angle that a pin or (when `zipAllowed`) a zip improves.
  const auto consider = [&](int f,
                            const TopoDS_Face& face,
                            const TopoDS_Edge& into,
                            bool intoAtWireStart,
                            const TopoDS_Edge& out,
                            bool outAtWireStart,
                            const TopoDS_Vertex& corner,
                            bool zipAllowed)
  {
    try
    {
      EdgeFromCorner a(into, face, intoAtWireStart, edges.FindIndex(into) - 1);
      EdgeFromCorner b(out, face, outAtWireStart, edges.FindIndex(out) - 1);
      const gp_Pnt tip = BRep_Tool::Pnt(corner);
      if (!zeroAngle(a, b, tip))
        return;
      const double sizeAtTip = size(tip);
      const double cap = std::min(maxLength(a.index), maxLength(b.index));
      Corner c{ { a.index, b.index }, { a.atFirst, b.atFirst } };
      double bestDegrees = 0;
      c.pin = pinLength(a, b, tip, face, sizeAtTip, cap, bestDegrees);
      if (zipAllowed && bestDegrees < kZipBelowDegrees && zippable(f, a.index, b.index))
      {
        c.zip = zipLength(a, b, face, sizeAtTip);
        c.spacing = std::min(sizeAtTip, cap);
      }
      if (c.pin > 0 || c.zip > 0)
        corners.push_back(c);
    }
    catch (const Standard_Failure&)
    {
      // A corner OCCT cannot measure keeps the size field's nodes.
    }
  };
  for (int f = 1; f <= faces.Extent(); ++f)
  {
    const TopoDS_Face face = TopoDS::Face(faces(f).Oriented(TopAbs_FORWARD));
    // Every edge end of the face at its vertex, by wire, for corners between two wires.
    struct End
    {
      TopoDS_Edge edge;
      bool atWireStart;
      int wire;
    };
    TopTools_IndexedMapOfShape vertices;
    std::vector<std::vector<End>> ends;
    int wire = 0;
    for (TopExp_Explorer wires(face, TopAbs_WIRE); wires.More(); wires.Next(), ++wire)
    {
      // A pole's degenerate edge between two edges makes no corner of its own: skip it.
      std::vector<TopoDS_Edge> loop;
      for (const TopoDS_Edge& edge : wireEdges(TopoDS::Wire(wires.Current()), face))
        if (!BRep_Tool::Degenerated(edge) && BRep_Tool::IsGeometric(edge) &&
            edges.FindIndex(edge) > 0)
          loop.push_back(edge);
      for (const TopoDS_Edge& edge : loop)
        for (const bool atStart : { true, false })
        {
          const TopoDS_Vertex v = atStart ? TopExp::FirstVertex(edge, Standard_True)
                                          : TopExp::LastVertex(edge, Standard_True);
          if (v.IsNull())
            continue;
          const int id = vertices.Add(v);
          if (id > static_cast<int>(ends.size()))
            ends.resize(static_cast<size_t>(id));
          ends[static_cast<size_t>(id - 1)].push_back({ edge, atStart, wire });
        }
      for (size_t k = 0; loop.size() >= 2 && k < loop.size(); ++k)
      {
        const TopoDS_Edge& into = loop[k];
        const TopoDS_Edge& out = loop[(k + 1) % loop.size()];
        const TopoDS_Vertex corner = TopExp::LastVertex(into, Standard_True);
        if (corner.IsNull() || !corner.IsSame(TopExp::FirstVertex(out, Standard_True)))
          continue;
        consider(f, face, into, false, out, true, corner, true);
      }
    }
    // A hole whose rim touches the outer boundary (or another hole) tangentially at a vertex
    // they share (a bore tangent to its plate's edge): the face tapers to nothing between an
    // edge of each wire. Pinned only: a zip would join the two loops.
    for (int v = 1; v <= vertices.Extent(); ++v)
    {
      const std::vector<End>& at = ends[static_cast<size_t>(v - 1)];
      for (size_t i = 0; i < at.size(); ++i)
        for (size_t j = i + 1; j < at.size(); ++j)
          if (at[i].wire != at[j].wire)
            consider(f,
                     face,
                     at[i].edge,
                     at[i].atWireStart,
                     at[j].edge,
                     at[j].atWireStart,
                     TopoDS::Vertex(vertices(v)),
                     false);
    }
  }
  // An edge end can share its nodes with one other edge only: a zip whose ends take part in
  // another corner too falls back to its pin.
  std::vector<int> uses(2 * static_cast<size_t>(edges.Extent()), 0);
  const auto end = [](int edge, bool atFirst) { return 2 * static_cast<size_t>(edge) + atFirst; };
  for (const Corner& c : corners)
    for (int i = 0; i < 2; ++i)
      ++uses[end(c.edge[i], c.atFirst[i])];
  TangentCorners result;
  result.pins.resize(static_cast<size_t>(edges.Extent()));
  for (const Corner& c : corners)
  {
    const bool zipped = c.zip > 0 && uses[end(c.edge[0], c.atFirst[0])] == 1 &&
                        uses[end(c.edge[1], c.atFirst[1])] == 1;
    for (int i = 0; i < 2; ++i)
    {
      TangentCornerPin& pin = result.pins[static_cast<size_t>(c.edge[i])];
      double& length = c.atFirst[i] ? pin.fromFirst : pin.fromLast;
      length = std::max(length, zipped ? c.zip : c.pin);
    }
    if (zipped)
    {
      TangentCornerZip zip{ { c.edge[0], c.edge[1] }, { c.atFirst[0], c.atFirst[1] }, c.zip };
      zip.nodes = std::max(1, static_cast<int>(std::ceil(c.zip / c.spacing - 1e-9)));
      result.zips.push_back(zip);
    }
  }
  return result;
}

} // namespace afm
