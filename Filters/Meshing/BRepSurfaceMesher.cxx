#include "BRepSurfaceMesher.h"

#include "BRepFaceSurface.h"
#include "BoundaryGaps.h"
#include "CurveDiscretizer.h"
#include "FaceMesher.h"
#include "MidsideNode.h"
#include "OCCT/CreaseSplit.h"
#include "ParallelFor.h"
#include "SurfaceIntersections.h"
#include "TangentCorners.h"
#include "WallThickness.h"

#include <BRepAdaptor_Curve.hxx>
#include <BRepAdaptor_Surface.hxx>
#include <BRepBndLib.hxx>
#include <BRepGProp.hxx>
#include <BRepTools_WireExplorer.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <GProp_GProps.hxx>
#include <Geom2d_Curve.hxx>
#include <Standard_Failure.hxx>
#include <TopExp.hxx>
#include <TopExp_Explorer.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Vertex.hxx>
#include <TopoDS_Wire.hxx>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <thread>
#include <tuple>
#include <unordered_map>

namespace afm
{
namespace
{
// Proximity sizing (walls, gaps) adds a size only where it is this much below the current one.
constexpr double kProximityMargin = 1.2;

Eigen::Vector3d toEigen(const gp_Pnt& p)
{
  return { p.X(), p.Y(), p.Z() };
}

// The nodes an edge end shares with the other edge of its zipped zero-angle corner, from the
// vertex outwards, with the edge's parameters there and the segments' mid-nodes (order 2).
struct ZippedEnd
{
  std::vector<double> parameters;
  std::vector<int> nodes, mids;
};

// One B-Rep edge discretized once: its nodes (global ids) at curve parameters, and for
// quadratic meshes the mid-node of every segment, at the arc-length midpoint on the curve.
struct EdgeMesh
{
  std::vector<double> parameters;
  std::vector<int> nodes;
  std::vector<int> mids;
  double collapsedTolerance = 0; // an edge collapsed into its vertex: how far apart its points are
};

using NodeList = std::vector<Eigen::Vector3d>;

int addNode(NodeList& points, const Eigen::Vector3d& p)
{
  points.push_back(p);
  return static_cast<int>(points.size()) - 1;
}

// A face's triangles before they are assigned to solids: along Su x Sv of the forward face.
// Faces are meshed apart (on several threads), each adding its own nodes (inside the face, and
// the mid-nodes of its interior edges) to `points`; until the faces are merged in face order the
// triangles refer to them as firstOwnNode + k, firstOwnNode being the number of edge nodes, so
// that ids below it are the shared edge nodes.
struct FaceTriangles
{
  std::vector<std::array<int, 6>> triangles;
  NodeList points;
  int firstOwnNode = 0;

  int addOwnNode(const Eigen::Vector3d& p) { return firstOwnNode + addNode(points, p); }
};

// What meshing one face said, merged into the result in face order.
struct FaceOutcome
{
  bool failed = false;
  std::string message; // the error when failed, else a warning or empty
};

std::array<int, 6> flipped(const std::array<int, 6>& t)
{
  // (a, b, c) with mids (ab, bc, ca) becomes (a, c, b) with mids (ac, cb, ba).
  return { t[0], t[2], t[1], t[5], t[4], t[3] };
}

class SurfaceMesher
{
public:
  SurfaceMesher(const TopoDS_Shape& shape, const BRepSurfaceMeshOptions& options)
    : Options(options)
  {
    CreaseSplit split = splitFacesAtCreases(shape);
    Shape = split.shape;
    OriginalFace = std::move(split.originalFace);
    OriginalFaceCount = split.inputFaces;
  }

  BRepSurfaceMeshResult run();

private:
  void buildSizeField();
  void computeSizeFloors(bool automatic);
  std::vector<std::array<int, 3>> solidTriangles(int solidId, std::vector<int>* index) const;
  bool addWallSizes();
  bool addGapSizes();
  bool refineCrossings(bool lastChance);
  bool refineFailedFaces();
  void remesh();
  bool meshEdgesAndFaces(double progressStart, double progressEnd);
  void meshEdges();
  std::vector<std::array<ZippedEnd, 2>> zipEnds(const std::vector<TangentCornerZip>& zips,
                                                const std::vector<EdgeLoopRole>& roles,
                                                NodeList& points);
  void addFaceSizes();
  void addFaceSize(int face, double requested);
  void addSourcesAlongEdges(const TopoDS_Shape& face, double h, double spacing, int minSamples);
  // The face loop: reads the members only (run on several threads at once).
  void removeZippedTips(BoundaryLoop& loop) const;
  bool meshFace(int faceIndex, FaceTriangles& out, std::string& error) const;
  FaceOutcome meshOneFace(int faceIndex, FaceTriangles& out) const;
  void mergeFace(int faceIndex, FaceTriangles& face, const FaceOutcome& outcome);
  void assembleSolids(const std::vector<FaceTriangles>& faces);
  void checkClosed(int solidId, size_t firstTriangle);
  bool aborted() const { return Options.abortRequested && Options.abortRequested(); }

  // The model with faces divided at their creases (CreaseSplit); every FaceId the mesher reports
  // or is given is the input's: OriginalFace of a face of Shape (by index - 1).
  TopoDS_Shape Shape;
  std::vector<int> OriginalFace;
  int OriginalFaceCount = 0;
  const BRepSurfaceMeshOptions& Options;
  TopTools_IndexedMapOfShape Faces, Edges, Vertices, Solids, FacesInSolids;
  std::unique_ptr<GradedSizeField> Size;
  std::unique_ptr<MinimumSizeFunction> WithSizeField; // Size and Options.sizeField
  const SizeFunction* Sizing = nullptr;               // what the meshing asks: one of the two
  std::vector<double> FaceCaps, EdgeCaps; // Options.faceSizes by face and edge index - 1
  double MinSize = 0;
  // The smallest size each solid, face and edge may ask for (by index - 1): MinSize, or less for
  // a solid smaller than ElementSize when MinElementSize is automatic.
  std::vector<double> SolidFloors, FaceFloors, EdgeFloors;
  std::vector<EdgeMesh> EdgeMeshes;
  std::set<int> ZippedAway;           // the tip vertices and inner shared nodes of zipped corners
  std::vector<int> FailedFaceIndices; // faces of the last pass that could not be meshed (index - 1)
  BRepSurfaceMeshResult Result;
};

void SurfaceMesher::buildSizeField()
{
  // The tight box of the geometry: BRepBndLib::Add would include NURBS control points.
  Bnd_Box box;
  BRepBndLib::AddOptimal(Shape, box, Standard_False, Standard_False);
  const double diagonal = box.IsVoid() ? 1.0 : std::sqrt(box.SquareExtent());
  SizeParameters p;
  p.elementSize = Options.elementSize > 0 ? Options.elementSize : diagonal / 20.0;
  p.minElementSize = Options.minElementSize > 0 ? Options.minElementSize : p.elementSize / 100.0;
  p.curvatureElements = Options.curvatureElements;
  p.growthRate = Options.growthRate;
  Result.elementSize = p.elementSize;
  MinSize = p.minElementSize;
  computeSizeFloors(!(Options.minElementSize > 0));
  for (const double floor : FaceFloors)
  {
    p.minElementSize = std::min(p.minElementSize, floor);
  }
  Size = std::make_unique<GradedSizeField>(p);

  if (p.curvatureElements > 0)
  {
    for (int f = 1; f <= Faces.Extent(); ++f)
    {
      Size->setSourceFloor(FaceFloors[f - 1]);
      const BRepFaceSurface surface(TopoDS::Face(Faces(f)));
      Size->addSurfaceCurvature(
        surface, surface.uMin(), surface.uMax(), surface.vMin(), surface.vMax());
    }
  }
  // A narrow face (a chamfer, a thin strip) gets elements no longer than its width 2A/P along
  // its edges; otherwise its triangles can only be slivers spanning the strip.
  for (int f = 1; f <= Faces.Extent(); ++f)
  {
    GProp_GProps areaProps, lengthProps;
    BRepGProp::SurfaceProperties(Faces(f), areaProps);
    BRepGProp::LinearProperties(Faces(f), lengthProps);
    const double width =
      lengthProps.Mass() > 0 ? 2.0 * areaProps.Mass() / lengthProps.Mass() : p.elementSize;
    if (width >= p.elementSize)
    {
      continue;
    }
    Size->setSourceFloor(FaceFloors[f - 1]);
    // Sources two sizes apart at most (at least 16 per edge): between sources further apart the
    // graded field rises well above the width (16 per edge on a ring of radius 400 times its
    // width in as1_motor left needles of 2.8 degrees).
    addSourcesAlongEdges(Faces(f), std::max(width, FaceFloors[f - 1]), 2.0, 16);
  }
  addFaceSizes();
  Sizing = Size.get();
  if (Options.sizeField && Options.sizeFieldSamples)
  {
    Size->setSourceFloor(MinSize);
    WithSizeField = std::make_unique<MinimumSizeFunction>(*Size, *Options.sizeField, MinSize);
    Sizing = WithSizeField.get();
    // Grading from the field's points; one whose cone reaches the shape's box only above
    // elementSize changes nothing.
    const double slope = std::max(p.growthRate - 1.0, 0.01);
    for (const auto& [x, h] : *Options.sizeFieldSamples)
    {
      Bnd_Box at;
      at.Add(gp_Pnt(x[0], x[1], x[2]));
      if (h < p.elementSize && (box.IsVoid() || box.Distance(at) * slope < p.elementSize - h))
      {
        Size->addSizeSource(x, h);
      }
    }
  }
  for (int e = 1; e <= Edges.Extent(); ++e)
  {
    const TopoDS_Edge& edge = TopoDS::Edge(Edges(e));
    if (BRep_Tool::Degenerated(edge) || !BRep_Tool::IsGeometric(edge))
    {
      continue;
    }
    Size->setSourceFloor(EdgeFloors[e - 1]);
    BRepAdaptor_Curve curve(edge);
    auto at = [&curve](double t) { return toEigen(curve.Value(t)); };
    if (p.curvatureElements > 0)
    {
      Size->addCurveCurvature(at, curve.FirstParameter(), curve.LastParameter());
    }
    // A short edge asks for elements of its length around it, so its neighbours stay shaped.
    const double length = GCPnts_AbscissaPoint::Length(curve);
    if (length < p.elementSize)
    {
      Size->addSizeSource(at(curve.FirstParameter()), length);
      Size->addSizeSource(at(curve.LastParameter()), length);
    }
  }
}

// MinSize everywhere; when MinElementSize is automatic, a solid smaller than ElementSize gets
// 1/100 of its own diagonal instead, so that a small part of a large model is still sized by its
// own curvature and walls. A face takes the smallest floor of its solids (MinSize in none), an
// edge the smallest of its faces.
void SurfaceMesher::computeSizeFloors(bool automatic)
{
  SolidFloors.assign(Solids.Extent(), MinSize);
  FaceFloors.assign(Faces.Extent(), MinSize);
  EdgeFloors.assign(Edges.Extent(), MinSize);
  if (!automatic)
  {
    return;
  }
  for (int s = 1; s <= Solids.Extent(); ++s)
  {
    Bnd_Box box;
    BRepBndLib::AddOptimal(Solids(s), box, Standard_False, Standard_False);
    if (!box.IsVoid())
    {
      SolidFloors[s - 1] = std::min(MinSize, std::sqrt(box.SquareExtent()) / 100.0);
    }
    for (TopExp_Explorer ex(Solids(s), TopAbs_FACE); ex.More(); ex.Next())
    {
      double& f = FaceFloors[Faces.FindIndex(ex.Current()) - 1];
      f = std::min(f, SolidFloors[s - 1]);
    }
  }
  for (int f = 1; f <= Faces.Extent(); ++f)
  {
    for (TopExp_Explorer ex(Faces(f), TopAbs_EDGE); ex.More(); ex.Next())
    {
      double& e = EdgeFloors[Edges.FindIndex(ex.Current()) - 1];
      e = std::min(e, FaceFloors[f - 1]);
    }
  }
}

// The faces' own sizes (Options.faceSizes): each face and edge remembers its cap, and sources
// along the edges of the face (every quarter of its size) grade its neighbours from it.
void SurfaceMesher::addFaceSizes()
{
  FaceCaps.assign(Faces.Extent(), std::numeric_limits<double>::infinity());
  EdgeCaps.assign(Edges.Extent(), std::numeric_limits<double>::infinity());
  for (const auto& [faceId, requested] : Options.faceSizes)
  {
    if (faceId < 0 || faceId >= OriginalFaceCount || !(requested > 0))
    {
      Result.warnings.push_back("FaceSizes: face " + std::to_string(faceId) +
                                (faceId < 0 || faceId >= OriginalFaceCount
                                   ? " does not exist (the model has " +
                                       std::to_string(OriginalFaceCount) + " faces, 0 to " +
                                       std::to_string(OriginalFaceCount - 1) + ")"
                                   : " needs a positive size") +
                                "; ignored");
      continue;
    }
    for (int f = 0; f < Faces.Extent(); ++f)
    {
      if (OriginalFace[f] == faceId)
      {
        addFaceSize(f, requested);
      }
    }
  }
}

// One face's own size: its cap, its edges' caps, and sources along its edges.
void SurfaceMesher::addFaceSize(int face, double requested)
{
  const double h = std::max(requested, FaceFloors[face]);
  Size->setSourceFloor(FaceFloors[face]);
  FaceCaps[face] = std::min(FaceCaps[face], h);
  for (TopExp_Explorer ex(Faces(face + 1), TopAbs_EDGE); ex.More(); ex.Next())
  {
    const int e = Edges.FindIndex(ex.Current()) - 1;
    EdgeCaps[e] = std::min(EdgeCaps[e], h);
  }
  addSourcesAlongEdges(Faces(face + 1), h, 0.25, 1);
}

// Size sources of h along every edge of the face, about `spacing` times h apart (uniform in the
// curve parameter, as many as its arc length asks for), at least minSamples + 1 per edge.
void SurfaceMesher::addSourcesAlongEdges(const TopoDS_Shape& face,
                                         double h,
                                         double spacing,
                                         int minSamples)
{
  for (TopExp_Explorer ex(face, TopAbs_EDGE); ex.More(); ex.Next())
  {
    const TopoDS_Edge& edge = TopoDS::Edge(ex.Current());
    if (BRep_Tool::Degenerated(edge) || !BRep_Tool::IsGeometric(edge))
    {
      continue;
    }
    BRepAdaptor_Curve curve(edge);
    const double length = GCPnts_AbscissaPoint::Length(curve);
    const int samples =
      std::max(minSamples, static_cast<int>(std::min(std::ceil(length / (spacing * h)), 1e5)));
    for (int k = 0; k <= samples; ++k)
    {
      const double t =
        curve.FirstParameter() + (curve.LastParameter() - curve.FirstParameter()) * k / samples;
      Size->addSizeSource(toEigen(curve.Value(t)), h);
    }
  }
}

// An edge whose 3D curve is one point within the tolerance, or lies inside its vertex's
// tolerance (a pole or apex written without the degenerate flag, a sliver edge, a circle or a
// stub smaller than the sewing tolerance whose ends sewing merged): meshed like a degenerate
// edge, one node. Returns how far apart the surface points along it may be and still be that
// node (0 for a degenerate edge), or -1 when the edge is not collapsed.
double collapsedEdgeTolerance(const TopoDS_Edge& edge, double tolerance)
{
  if (BRep_Tool::Degenerated(edge) || !BRep_Tool::IsGeometric(edge))
  {
    return 0;
  }
  TopoDS_Vertex first, last;
  TopExp::Vertices(edge, first, last);
  if (first.IsNull() || !first.IsSame(last))
  {
    return -1;
  }
  BRepAdaptor_Curve curve(edge);
  const double t0 = curve.FirstParameter(), t1 = curve.LastParameter();
  const gp_Pnt p0 = curve.Value(t0), vertex = BRep_Tool::Pnt(first);
  const double vertexTolerance = BRep_Tool::Tolerance(first);
  bool onePoint = true, inVertex = true;
  for (int k = 0; k <= 16 && (onePoint || inVertex); ++k)
  {
    const gp_Pnt p = curve.Value(t0 + (t1 - t0) * k / 16.0);
    onePoint = onePoint && p.Distance(p0) <= tolerance;
    inVertex = inVertex && p.Distance(vertex) <= vertexTolerance;
  }
  // Two points within the vertex's tolerance of it are within twice that of each other.
  return onePoint || inVertex ? std::max(tolerance, 2 * vertexTolerance) : -1;
}

// The ends of an edge's pcurve on the face in the direction the wire runs through it; false
// without a pcurve.
bool pcurveEnds(const TopoDS_Edge& edge, const TopoDS_Face& face, gp_Pnt2d& start, gp_Pnt2d& end)
{
  double p0, p1;
  const Handle(Geom2d_Curve) pcurve = BRep_Tool::CurveOnSurface(edge, face, p0, p1);
  if (pcurve.IsNull())
    return false;
  const bool forward = edge.Orientation() != TopAbs_REVERSED;
  start = pcurve->Value(forward ? p0 : p1);
  end = pcurve->Value(forward ? p1 : p0);
  return true;
}

// The oriented edges of a wire in loop order. BRepTools_WireExplorer stops early on wires it
// cannot walk (edges stored out of order, a wire of a corrupted file); then the edges are
// chained by their uv ends on the face instead.
std::vector<TopoDS_Edge> wireEdges(const TopoDS_Wire& wire, const TopoDS_Face& face)
{
  std::vector<TopoDS_Edge> walked, stored;
  for (BRepTools_WireExplorer it(wire, face); it.More(); it.Next())
  {
    walked.push_back(it.Current());
  }
  for (TopExp_Explorer it(wire, TopAbs_EDGE); it.More(); it.Next())
  {
    stored.push_back(TopoDS::Edge(it.Current()));
  }
  if (walked.size() >= stored.size())
  {
    return walked;
  }
  struct Ends
  {
    gp_Pnt2d start, end;
    bool valid;
  };
  std::vector<Ends> ends;
  for (const TopoDS_Edge& edge : stored)
  {
    Ends e{};
    e.valid = pcurveEnds(edge, face, e.start, e.end);
    ends.push_back(e);
  }
  std::vector<TopoDS_Edge> chained;
  std::vector<char> used(stored.size(), 0);
  size_t current = 0;
  for (size_t count = 0; count < stored.size(); ++count)
  {
    used[current] = 1;
    chained.push_back(stored[current]);
    double best = std::numeric_limits<double>::infinity();
    size_t next = stored.size();
    for (size_t k = 0; k < stored.size(); ++k)
    {
      if (used[k])
      {
        continue;
      }
      const double d = ends[current].valid && ends[k].valid
                         ? ends[current].end.Distance(ends[k].start)
                         : std::numeric_limits<double>::max();
      if (d < best)
      {
        best = d;
        next = k;
      }
    }
    if (next == stored.size())
    {
      break;
    }
    current = next;
  }
  return chained;
}

// Where a wire of the face does not close (its last edge ends elsewhere than its first
// begins: a corrupted file's face bounded by a quarter circle alone), a description of the gap;
// empty when every wire closes. Such a face encloses nothing: there is nothing to mesh.
std::string openWireGap(const TopoDS_Face& face)
{
  for (TopExp_Explorer wires(face, TopAbs_WIRE); wires.More(); wires.Next())
  {
    TopoDS_Vertex first, last;
    TopExp::Vertices(TopoDS::Wire(wires.Current()), first, last);
    if (first.IsNull() || last.IsNull() || first.IsSame(last))
      continue;
    const gp_Pnt a = BRep_Tool::Pnt(first), b = BRep_Tool::Pnt(last);
    if (a.Distance(b) <= BRep_Tool::Tolerance(first) + BRep_Tool::Tolerance(last))
      continue;
    std::ostringstream out;
    out << "its boundary wire is open, from (" << a.X() << ", " << a.Y() << ", " << a.Z()
        << ") to (" << b.X() << ", " << b.Y() << ", " << b.Z() << ")";
    return out.str();
  }
  return std::string();
}

// Where two consecutive edges of a wire meet only through their common vertex, a description of
// the widest such gap; empty when there is none. On the face (its pcurves' ends on the surface),
// one edge ends farther from where the next begins than either of them is long and than a tenth
// of the wire: the file's vertices sit away from its curves, their tolerances raised to match
// (occt__bug25415_part_of_hdrv8w64p254_4x2_1016x502h838p.stp, vertex tolerances 0.5-3 in faces
// 1-2 across). Such a wire bounds no definite region.
std::string wideJunctionGap(const TopoDS_Face& face)
{
  const BRepAdaptor_Surface surface(face);
  double widest = 0;
  gp_Pnt where;
  for (TopExp_Explorer wires(face, TopAbs_WIRE); wires.More(); wires.Next())
  {
    // Each edge's ends on the surface, in the wire's direction.
    std::vector<std::pair<gp_Pnt, gp_Pnt>> ends;
    double wireLength = 0;
    for (const TopoDS_Edge& edge : wireEdges(TopoDS::Wire(wires.Current()), face))
    {
      gp_Pnt2d start, end;
      if (BRep_Tool::Degenerated(edge) || !pcurveEnds(edge, face, start, end))
        continue;
      ends.emplace_back(surface.Value(start.X(), start.Y()), surface.Value(end.X(), end.Y()));
      wireLength += ends.back().first.Distance(ends.back().second);
    }
    for (std::size_t i = 0; ends.size() > 1 && i < ends.size(); ++i)
    {
      const auto& before = ends[i];
      const auto& after = ends[(i + 1) % ends.size()];
      const double gap = before.second.Distance(after.first);
      const double joined =
        std::max(before.first.Distance(before.second), after.first.Distance(after.second));
      if (gap > joined && gap > 0.1 * wireLength && gap > widest)
      {
        widest = gap;
        where = before.second;
      }
    }
  }
  if (widest == 0)
    return std::string();
  std::ostringstream out;
  out << "its boundary wire joins two edges across a gap of " << widest << " at (" << where.X()
      << ", " << where.Y() << ", " << where.Z() << "), wider than the edges it joins";
  return out.str();
}

// The part [ta, tb] of an edge's range [t0, t1] that does not run back through the edge's own
// ends. A curve that overshoots its start vertex and comes back through it (a badly fitted
// B-spline: an edge of occt__OCC131-3.igs runs 1.2 past its start, 7.7 back along its
// neighbour, returns through its start and goes on) gives its faces' boundaries a spike of no
// area that no triangulation can recover; the spike is left out: the range starts at the curve's
// last pass within `near` of its start, and ends at its first pass within `near` of its end,
// where the part left out encloses no area (see enclosesNothing: a loop that encloses some is
// kept, the face's boundary then touches itself there, and the face says so).
std::pair<double, double> spikeFreeRange(const BRepAdaptor_Curve& curve,
                                         double t0,
                                         double t1,
                                         double near)
{
  constexpr int samples = 64;
  std::vector<gp_Pnt> p(samples + 1);
  for (int k = 0; k <= samples; ++k)
    p[k] = curve.Value(t0 + (t1 - t0) * k / samples);
  // The parameter of the curve's point nearest to q between samples k and k + 1, and its
  // distance: golden-section search where the chord comes near q (the distance is unimodal
  // there; a kink, as at a degree-1 B-spline's pole, is no obstacle).
  const auto nearest = [&](int k, const gp_Pnt& q, double& t)
  {
    const gp_Vec chord(p[k], p[k + 1]);
    const double length2 = chord.SquareMagnitude();
    const double s = length2 > 0 ? std::clamp(gp_Vec(p[k], q).Dot(chord) / length2, 0.0, 1.0) : 0.0;
    if (p[k].Translated(s * chord).Distance(q) > 0.5 * std::sqrt(length2) + near)
    {
      t = t0 + (t1 - t0) * (k + s) / samples;
      return p[k].Translated(s * chord).Distance(q);
    }
    constexpr double golden = 0.6180339887498949;
    double lo = t0 + (t1 - t0) * k / samples, hi = t0 + (t1 - t0) * (k + 1) / samples;
    for (int i = 0; i < 60; ++i)
    {
      const double a = hi - golden * (hi - lo), b = lo + golden * (hi - lo);
      if (curve.Value(a).Distance(q) <= curve.Value(b).Distance(q))
        hi = b;
      else
        lo = a;
    }
    t = 0.5 * (lo + hi);
    return curve.Value(t).Distance(q);
  };
  // Whether the closed polygon `loop` encloses no area: no more than its length times `near`
  // or a thousandth of its length (the chords out and back along a curved spike do not
  // coincide).
  const auto enclosesNothing = [&](const std::vector<gp_Pnt>& loop)
  {
    gp_XYZ twiceArea(0, 0, 0);
    double length = 0;
    for (std::size_t k = 0; k + 1 < loop.size(); ++k)
    {
      twiceArea += (loop[k].XYZ() - loop[0].XYZ()).Crossed(loop[k + 1].XYZ() - loop[0].XYZ());
      length += loop[k].Distance(loop[k + 1]);
    }
    return 0.5 * twiceArea.Modulus() <= std::max(near, 1e-3 * length) * length;
  };
  double ta = t0, tb = t1;
  bool away = false;
  for (int k = 0; k < samples; ++k)
  {
    away = away || p[k].Distance(p[0]) > 4 * near;
    double t = 0;
    if (away && nearest(k, p[0], t) <= near)
    {
      std::vector<gp_Pnt> loop(p.begin(), p.begin() + k + 1);
      loop.push_back(curve.Value(t));
      if (enclosesNothing(loop))
        ta = t;
    }
  }
  away = false;
  for (int k = samples - 1; k >= 0; --k)
  {
    away = away || p[k + 1].Distance(p[samples]) > 4 * near;
    double t = 0;
    if (away && nearest(k, p[samples], t) <= near)
    {
      std::vector<gp_Pnt> loop{ curve.Value(t) };
      loop.insert(loop.end(), p.begin() + k + 1, p.end());
      if (enclosesNothing(loop))
        tb = t;
    }
  }
  return ta < tb ? std::make_pair(ta, tb) : std::make_pair(t0, t1);
}

// The point halfway along the curve between parameters t0 and t1.
Eigen::Vector3d curveMidpoint(const BRepAdaptor_Curve& curve, double t0, double t1)
{
  const double half = 0.5 * GCPnts_AbscissaPoint::Length(curve, t0, t1);
  GCPnts_AbscissaPoint midpoint(curve, half, t0);
  return toEigen(curve.Value(midpoint.IsDone() ? midpoint.Parameter() : 0.5 * (t0 + t1)));
}

void SurfaceMesher::meshEdges()
{
  NodeList& points = Result.points;
  for (int v = 1; v <= Vertices.Extent(); ++v)
  {
    addNode(points, toEigen(BRep_Tool::Pnt(TopoDS::Vertex(Vertices(v)))));
  }
  Bnd_Box box;
  BRepBndLib::AddOptimal(Shape, box, Standard_False, Standard_False);
  const double diagonal = box.IsVoid() ? 1.0 : std::sqrt(box.SquareExtent());

  // The fewest segments per edge: three on a closed edge (or one whose ends coincide), more on
  // the edges of a loop that would get fewer than three nodes (minimumEdgeSegments).
  const int edgeCount = Edges.Extent();
  std::vector<EdgeLoopRole> roles(edgeCount);
  std::vector<double> collapsedTolerance(edgeCount, -1); // collapsedEdgeTolerance
  for (int e = 1; e <= edgeCount; ++e)
  {
    const TopoDS_Edge edge = TopoDS::Edge(Edges(e).Oriented(TopAbs_FORWARD));
    const double tolerance = std::max(BRep_Tool::Tolerance(edge), 1e-9 * diagonal);
    collapsedTolerance[e - 1] = collapsedEdgeTolerance(edge, tolerance);
    roles[e - 1].collapsed = collapsedTolerance[e - 1] >= 0;
    if (roles[e - 1].collapsed)
    {
      continue;
    }
    TopoDS_Vertex first, last;
    TopExp::Vertices(edge, first, last);
    BRepAdaptor_Curve curve(edge);
    roles[e - 1].endsMeet =
      first.IsNull() || last.IsNull() || first.IsSame(last) ||
      curve.Value(curve.FirstParameter()).Distance(curve.Value(curve.LastParameter())) <=
        BRep_Tool::Tolerance(first) + BRep_Tool::Tolerance(last);
  }
  std::vector<std::vector<int>> loops;
  for (int f = 1; f <= Faces.Extent(); ++f)
  {
    for (TopExp_Explorer wires(Faces(f), TopAbs_WIRE); wires.More(); wires.Next())
    {
      loops.emplace_back();
      for (TopExp_Explorer it(wires.Current(), TopAbs_EDGE); it.More(); it.Next())
      {
        loops.back().push_back(Edges.FindIndex(it.Current()) - 1);
      }
    }
  }
  const std::vector<int> minSegments = minimumEdgeSegments(roles, loops);
  const TangentCorners corners = tangentCorners(
    Faces,
    Edges,
    wireEdges,
    [this](const gp_Pnt& x) { return Sizing->size(toEigen(x)); },
    [this](int e) { return EdgeCaps[static_cast<size_t>(e)]; });
  const std::vector<TangentCornerPin>& pins = corners.pins;
  const std::vector<std::array<ZippedEnd, 2>> zipped = zipEnds(corners.zips, roles, points);

  EdgeMeshes.resize(edgeCount);
  for (int e = 1; e <= edgeCount; ++e)
  {
    const TopoDS_Edge edge = TopoDS::Edge(Edges(e).Oriented(TopAbs_FORWARD));
    TopoDS_Vertex first, last;
    TopExp::Vertices(edge, first, last);
    EdgeMesh& mesh = EdgeMeshes[e - 1];
    const int firstNode = first.IsNull() ? -1 : Vertices.FindIndex(first) - 1;
    const int lastNode = last.IsNull() ? -1 : Vertices.FindIndex(last) - 1;
    double t0, t1;
    BRep_Tool::Range(edge, t0, t1);
    if (roles[e - 1].collapsed)
    {
      // A pole or apex: one 3D point, two ends in the parameter plane.
      mesh.parameters = { t0, t1 };
      mesh.nodes = { firstNode, firstNode };
      mesh.mids = { firstNode };
      mesh.collapsedTolerance = collapsedTolerance[e - 1];
      continue;
    }
    BRepAdaptor_Curve curve(edge);
    CurveDiscretizationOptions discretization;
    discretization.minSegments = minSegments[e - 1];
    const CappedSizeFunction edgeSize(*Sizing, EdgeCaps[e - 1]);
    if (!roles[e - 1].endsMeet)
    {
      const double near = std::max(BRep_Tool::Tolerance(edge), 1e-9 * diagonal);
      std::tie(t0, t1) = spikeFreeRange(curve, t0, t1, near);
    }
    // A zero-angle corner's pinned first node (TangentCorners.h) bounds the size field's part.
    const TangentCornerPin& pin = pins[static_cast<size_t>(e - 1)];
    double a = t0, b = t1;
    if (pin.fromFirst > 0 || pin.fromLast > 0)
    {
      GCPnts_AbscissaPoint from(curve, pin.fromFirst, t0), to(curve, -pin.fromLast, t1);
      if (pin.fromFirst > 0 && from.IsDone() && from.Parameter() > t0 && from.Parameter() < t1)
        a = from.Parameter();
      if (pin.fromLast > 0 && to.IsDone() && to.Parameter() > a && to.Parameter() < t1)
        b = to.Parameter();
      discretization.minSegments =
        std::max(1, discretization.minSegments - (a != t0 ? 1 : 0) - (b != t1 ? 1 : 0));
    }
    CurveDiscretization d = discretizeCurve(
      [&curve](double t) { return toEigen(curve.Value(t)); }, a, b, edgeSize, discretization);
    // A zipped end's nodes up to the pin are shared with the other edge of its corner.
    const ZippedEnd& zipFirst = zipped[e - 1][1];
    const ZippedEnd& zipLast = zipped[e - 1][0];
    // (Not where a spike was cut off the end: the zip was measured from the curve's ends.)
    const size_t sharedFirst = a != t0 && t0 == curve.FirstParameter() ? zipFirst.nodes.size() : 0;
    const size_t sharedLast = b != t1 && t1 == curve.LastParameter() ? zipLast.nodes.size() : 0;
    // From t0 to t1: the end vertex, the shared nodes before the pin, the discretization from
    // pin to pin (its end node at a zipped pin being the zip's last one), the same backwards.
    const auto add = [&mesh](double t, int node)
    {
      mesh.parameters.push_back(t);
      mesh.nodes.push_back(node);
    };
    if (a != t0)
      add(t0, firstNode);
    for (size_t k = 0; k + 1 < sharedFirst; ++k)
      add(zipFirst.parameters[k], zipFirst.nodes[k]);
    const size_t m = d.parameters.size();
    for (size_t k = 0; k < m; ++k)
    {
      if (k == 0 && (a == t0 || sharedFirst))
        add(d.parameters[k], a == t0 ? firstNode : zipFirst.nodes.back());
      else if (k + 1 == m && (b == t1 || sharedLast))
        add(d.parameters[k], b == t1 ? lastNode : zipLast.nodes.back());
      else
        add(d.parameters[k], addNode(points, d.points[k]));
    }
    for (size_t k = sharedLast; k-- > 1;)
      add(zipLast.parameters[k - 1], zipLast.nodes[k - 1]);
    if (b != t1)
      add(t1, lastNode);
    const size_t n = mesh.parameters.size();
    if (Options.order == 2)
    {
      for (size_t k = 0; k + 1 < n; ++k)
      {
        if (k < sharedFirst)
        {
          mesh.mids.push_back(zipFirst.mids[k]);
          continue;
        }
        if (n - 2 - k < sharedLast)
        {
          mesh.mids.push_back(zipLast.mids[n - 2 - k]);
          continue;
        }
        mesh.mids.push_back(
          addNode(points, curveMidpoint(curve, mesh.parameters[k], mesh.parameters[k + 1])));
      }
    }
  }
}

// The shared nodes of each zipped corner (TangentCorners.h), by edge and end ([1] at the first
// vertex, [0] at the last), from the vertex outwards: the k-th node midway between the two
// edges' points at arc length length * k / nodes, each segment's mid-node midway between the
// edges' midpoints of their segments.
std::vector<std::array<ZippedEnd, 2>> SurfaceMesher::zipEnds(
  const std::vector<TangentCornerZip>& zips,
  const std::vector<EdgeLoopRole>& roles,
  NodeList& points)
{
  std::vector<std::array<ZippedEnd, 2>> ends(static_cast<size_t>(Edges.Extent()));
  ZippedAway.clear();
  // A collapsed edge gets no pins (meshEdges), so it could not take the shared nodes; a closed
  // one keeps its pins only (both its ends at one vertex: not tried with shared nodes).
  const auto unzippable = [&roles](int e)
  { return roles[static_cast<size_t>(e)].collapsed || roles[static_cast<size_t>(e)].endsMeet; };
  for (const TangentCornerZip& zip : zips)
  {
    if (unzippable(zip.edge[0]) || unzippable(zip.edge[1]))
      continue;
    BRepAdaptor_Curve curves[2];
    std::vector<double> at[2]; // parameters at arc lengths length * j / (2 nodes), j = 0..2 nodes
    bool placed = true;
    for (int i = 0; i < 2; ++i)
    {
      curves[i].Initialize(TopoDS::Edge(Edges(zip.edge[i] + 1).Oriented(TopAbs_FORWARD)));
      const double from = zip.atFirst[i] ? curves[i].FirstParameter() : curves[i].LastParameter();
      for (int j = 0; j <= 2 * zip.nodes; ++j)
      {
        const double d = zip.length * j / (2 * zip.nodes);
        GCPnts_AbscissaPoint p(curves[i], zip.atFirst[i] ? d : -d, from);
        placed = placed && p.IsDone();
        at[i].push_back(p.IsDone() ? p.Parameter() : from);
      }
    }
    if (!placed)
      continue;
    const auto middle = [&](int j) -> Eigen::Vector3d
    { return 0.5 * (toEigen(curves[0].Value(at[0][j])) + toEigen(curves[1].Value(at[1][j]))); };
    std::vector<int> nodes, mids;
    for (int k = 1; k <= zip.nodes; ++k)
    {
      nodes.push_back(addNode(points, middle(2 * k)));
      if (Options.order == 2)
        mids.push_back(addNode(points, middle(2 * k - 1)));
    }
    const TopoDS_Edge first = TopoDS::Edge(Edges(zip.edge[0] + 1).Oriented(TopAbs_FORWARD));
    const TopoDS_Vertex tip =
      zip.atFirst[0] ? TopExp::FirstVertex(first) : TopExp::LastVertex(first);
    ZippedAway.insert(Vertices.FindIndex(tip) - 1);
    ZippedAway.insert(nodes.begin(), nodes.end() - 1);
    for (int i = 0; i < 2; ++i)
    {
      ZippedEnd& end = ends[static_cast<size_t>(zip.edge[i])][zip.atFirst[i] ? 1 : 0];
      end.nodes = nodes;
      end.mids = mids;
      for (int k = 1; k <= zip.nodes; ++k)
        end.parameters.push_back(at[i][2 * k]);
    }
  }
  return ends;
}

// At a zipped corner the face's loop runs out over the shared nodes to the tip and back over
// the same nodes (..., M2, M1, tip, M1, M2, ...; the tip twice where a pole's degenerate edge
// lies between the two edges): that part is left to the neighbouring faces, which meet along
// it. The node where the loop turns back keeps the middle of its two uv points.
void SurfaceMesher::removeZippedTips(BoundaryLoop& loop) const
{
  for (size_t i = 0; loop.size() >= 5 && i < loop.size();)
  {
    const size_t n = loop.size();
    size_t run = 1; // copies of loop[i]'s node from i on
    while (run + 2 < n && loop[(i + run) % n].id == loop[i].id)
      ++run;
    const size_t before = (i + n - 1) % n, after = (i + run) % n;
    if (!ZippedAway.count(loop[i].id) || loop[before].id == loop[i].id ||
        loop[before].id != loop[after].id || n < run + 4)
    {
      ++i;
      continue;
    }
    loop[before].uv = 0.5 * (loop[before].uv + loop[after].uv);
    std::vector<char> erase(n, 0);
    for (size_t k = 0; k <= run; ++k)
      erase[(i + k) % n] = 1;
    BoundaryLoop kept;
    for (size_t k = 0; k < n; ++k)
      if (!erase[k])
        kept.push_back(loop[k]);
    loop = std::move(kept);
    i = 0;
  }
}

bool SurfaceMesher::meshFace(int faceIndex, FaceTriangles& out, std::string& error) const
{
  const TopoDS_Face face = TopoDS::Face(Faces(faceIndex).Oriented(TopAbs_FORWARD));
  const BRepFaceSurface surface(face);

  // Boundary loops in uv; boundaryMid maps a boundary segment (by its two global node ids; a
  // seam's two sides are the same segment) to the mid-node of its edge segment on the 3D curve.
  std::vector<BoundaryLoop> loops;
  std::map<std::pair<int, int>, int> boundaryMid;
  for (TopExp_Explorer wires(face, TopAbs_WIRE); wires.More(); wires.Next())
  {
    BoundaryLoop loop;
    for (const TopoDS_Edge& edge : wireEdges(TopoDS::Wire(wires.Current()), face))
    {
      const int edgeIndex = Edges.FindIndex(edge);
      double p0, p1;
      const Handle(Geom2d_Curve) pcurve = BRep_Tool::CurveOnSurface(edge, face, p0, p1);
      if (edgeIndex == 0 || pcurve.IsNull())
      {
        error =
          "edge " + std::to_string(edgeIndex - 1) + " has no curve in the face's parameter plane";
        return false;
      }
      const EdgeMesh& mesh = EdgeMeshes[edgeIndex - 1];
      const bool forward = edge.Orientation() != TopAbs_REVERSED;
      const size_t n = mesh.nodes.size();
      for (size_t j = 0; j + 1 < n; ++j)
      {
        const size_t k = forward ? j : n - 1 - j;
        const gp_Pnt2d uv = pcurve->Value(mesh.parameters[k]);
        loop.push_back({ Eigen::Vector2d(uv.X(), uv.Y()), mesh.nodes[k], mesh.collapsedTolerance });
      }
      if (Options.order == 2)
      {
        for (size_t j = 0; j + 1 < n; ++j)
        {
          const int a = mesh.nodes[j], b = mesh.nodes[j + 1];
          if (a != b) // a degenerate edge (pole) has no segment in 3D
          {
            boundaryMid[{ std::min(a, b), std::max(a, b) }] = mesh.mids[j];
          }
        }
      }
    }
    removeZippedTips(loop);
    if (!loop.empty())
    {
      loops.push_back(std::move(loop));
    }
  }
  if (loops.empty())
  {
    error = "the face has no boundary loop";
    return false;
  }

  FaceMesherOptions options;
  options.rejectFolds = FacesInSolids.Contains(face);
  const FaceMesh mesh =
    afm::meshFace(surface, CappedSizeFunction(*Sizing, FaceCaps[faceIndex - 1]), loops, options);
  if (mesh.status != FaceMeshStatus::Ok)
  {
    error = mesh.message;
    return false;
  }
  // A face meshed on a projection plane has its nodes' uv on that plane's surface.
  const ParametricSurface& midSurface = mesh.nodeSurface(surface);
  std::vector<int> global(mesh.nodes.size());
  for (size_t i = 0; i < mesh.nodes.size(); ++i)
  {
    const FaceMeshNode& node = mesh.nodes[i];
    global[i] = node.boundaryId >= 0 ? node.boundaryId : out.addOwnNode(node.point);
  }
  // Interior edges get the surface point closest to their chord midpoint, shared by the two
  // triangles of the edge (keyed by global ids, so the uv copies of a pole or seam node agree).
  std::map<std::pair<int, int>, int> interiorMid;
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
  {
    const auto& tri = mesh.triangles[t];
    std::array<int, 6> cell = { global[tri[0]], global[tri[1]], global[tri[2]], -1, -1, -1 };
    if (Options.order == 2)
    {
      for (int k = 0; k < 3; ++k)
      {
        const int a = tri[k], b = tri[(k + 1) % 3];
        const auto key =
          std::make_pair(std::min(global[a], global[b]), std::max(global[a], global[b]));
        auto found = boundaryMid.find(key);
        if (!mesh.onBoundary[t][k] || found == boundaryMid.end())
        {
          found = interiorMid.find(key);
          if (found == interiorMid.end())
          {
            const MidsideNode m =
              projectedMidsideNode(midSurface, mesh.nodes[a].uv, mesh.nodes[b].uv);
            found = interiorMid.emplace(key, out.addOwnNode(m.point)).first;
          }
        }
        cell[3 + k] = found->second;
      }
    }
    out.triangles.push_back(cell);
  }
  return true;
}

// Every edge of a closed, consistently oriented surface is used once in each direction.
void SurfaceMesher::checkClosed(int solidId, size_t firstTriangle)
{
  // Sorted directed edges, repeats kept: an edge's uses are the length of its run.
  std::vector<std::pair<int, int>> directed;
  directed.reserve(3 * (Result.triangles.size() - firstTriangle));
  for (size_t t = firstTriangle; t < Result.triangles.size(); ++t)
  {
    const auto& n = Result.triangles[t].nodes;
    for (int k = 0; k < 3; ++k)
    {
      directed.emplace_back(n[k], n[(k + 1) % 3]);
    }
  }
  std::sort(directed.begin(), directed.end());
  const auto usesOf = [&directed](const std::pair<int, int>& edge)
  {
    const auto range = std::equal_range(directed.begin(), directed.end(), edge);
    return static_cast<int>(range.second - range.first);
  };
  std::ostringstream bad;
  int count = 0;
  for (size_t i = 0, next = 0; i < directed.size(); i = next)
  {
    const std::pair<int, int> edge = directed[i];
    while (next < directed.size() && directed[next] == edge)
    {
      ++next;
    }
    const int uses = static_cast<int>(next - i);
    const int back = usesOf({ edge.second, edge.first });
    if (uses == 1 && back == 1)
    {
      continue;
    }
    if (edge.first > edge.second && back > 0)
    {
      continue; // reported with its reverse
    }
    if (++count <= 10)
    {
      const Eigen::Vector3d& a = Result.points[edge.first];
      const Eigen::Vector3d& b = Result.points[edge.second];
      bad << "\n  edge (" << edge.first << ", " << edge.second << ") from (" << a.x() << ", "
          << a.y() << ", " << a.z() << ") to (" << b.x() << ", " << b.y() << ", " << b.z()
          << "): used " << uses << " time(s) this way and " << back << " the other way";
    }
  }
  if (count > 0)
  {
    std::ostringstream msg;
    msg << "the surface mesh of solid " << solidId
        << " is not closed and consistently oriented: " << count << " bad edge(s)" << bad.str()
        << (count > 10 ? "\n  ..." : "");
    Result.errors.push_back(msg.str());
  }
}

void SurfaceMesher::assembleSolids(const std::vector<FaceTriangles>& faces)
{
  auto emit = [&](const TopoDS_Shape& face, int solidId, bool flip)
  {
    const int faceId = Faces.FindIndex(face) - 1;
    const bool reversed = (face.Orientation() == TopAbs_REVERSED) != flip;
    for (const auto& t : faces[faceId].triangles)
    {
      Result.triangles.push_back({ reversed ? flipped(t) : t, OriginalFace[faceId], solidId });
    }
  };
  for (int s = 1; s <= Solids.Extent(); ++s)
  {
    GProp_GProps props;
    BRepGProp::VolumeProperties(Solids(s), props);
    const bool inverted = props.Mass() < 0; // a solid whose faces point inwards
    const size_t first = Result.triangles.size();
    bool complete = true;
    for (TopExp_Explorer ex(Solids(s), TopAbs_FACE); ex.More(); ex.Next())
    {
      const int faceId = OriginalFace[Faces.FindIndex(ex.Current()) - 1];
      complete =
        complete && std::find(Result.failedFaces.begin(), Result.failedFaces.end(), faceId) ==
                      Result.failedFaces.end();
      emit(ex.Current(), s - 1, inverted);
    }
    if (complete)
    {
      checkClosed(s - 1, first);
    }
  }
  for (TopExp_Explorer ex(Shape, TopAbs_FACE, TopAbs_SOLID); ex.More(); ex.Next())
  {
    emit(ex.Current(), -1, false);
  }
}

// The corner triangles of one solid's surface; `index`, if given, gets their places in
// Result.triangles.
std::vector<std::array<int, 3>> SurfaceMesher::solidTriangles(int solidId,
                                                              std::vector<int>* index) const
{
  std::vector<std::array<int, 3>> triangles;
  for (size_t t = 0; t < Result.triangles.size(); ++t)
  {
    if (Result.triangles[t].solidId == solidId)
    {
      const auto& n = Result.triangles[t].nodes;
      triangles.push_back({ n[0], n[1], n[2] });
      if (index)
      {
        index->push_back(static_cast<int>(t));
      }
    }
  }
  return triangles;
}

// Proximity sizing: where a solid's wall is thinner than elementsAcrossThickness elements of the
// current size, the size there becomes thickness / elementsAcrossThickness; where that is below
// the minimum size, nothing changes and a warning names the solid. True if any size was added.
bool SurfaceMesher::addWallSizes()
{
  const double layers = Options.elementsAcrossThickness;
  bool added = false;
  for (int s = 0; s < Solids.Extent(); ++s)
  {
    const std::vector<std::array<int, 3>> triangles = solidTriangles(s, nullptr);
    const NodeList& points = Result.points;
    const std::vector<double> thickness = wallThicknessAtNodes(
      points, triangles, [&](int n) { return layers * Sizing->size(points[n]); });
    double thinnest = NoWall;
    Eigen::Vector3d where = Eigen::Vector3d::Zero();
    for (size_t n = 0; n < thickness.size(); ++n)
    {
      if (thickness[n] == NoWall)
        continue;
      const double wanted = thickness[n] / layers;
      if (wanted < SolidFloors[s])
      {
        // Elements of the minimum size would still span the wall, in far greater numbers:
        // left as it is, and said.
        if (thickness[n] < thinnest)
        {
          thinnest = thickness[n];
          where = points[n];
        }
      }
      else if (wanted < Sizing->size(points[n]) / kProximityMargin)
      {
        Size->setSourceFloor(SolidFloors[s]);
        Size->addSizeSource(points[n], wanted);
        added = true;
      }
    }
    if (thinnest < NoWall)
    {
      std::ostringstream msg;
      msg << "solid " << s << " has a wall about " << thinnest << " thick (near " << where.x()
          << ", " << where.y() << ", " << where.z() << "), thinner than " << layers
          << " elements of the minimum size " << SolidFloors[s]
          << ": its elements span the wall there; MinElementSize " << thinnest / layers
          << " (and ElementSize about " << 5 * thinnest / layers << " or less, for a mesh of "
          << "moderate size) would give it " << layers << " elements across";
      Result.warnings.push_back(msg.str());
    }
  }
  return added;
}

// Gap sizing: where a face's boundary curves come closer across the face than an element of
// the current size (a hole beside the outer boundary or another hole), the elements there get
// the gap's width, not below the face's floor: triangles spanning it are then well shaped, not
// needles (one element across is what a face needs; walls ask for more, for the volume).
// Which side of a boundary segment is the face comes from its triangle in the face. True if
// any size was added.
bool SurfaceMesher::addGapSizes()
{
  const NodeList& points = Result.points;
  const auto key = [](int a, int b)
  { return (static_cast<uint64_t>(std::min(a, b)) << 32) | static_cast<uint32_t>(std::max(a, b)); };
  // Every edge segment, and the (FaceId, third corner) of each triangle standing on it.
  std::unordered_map<uint64_t, std::vector<std::pair<int, int>>> sides;
  for (const EdgeMesh& mesh : EdgeMeshes)
    for (size_t k = 0; k + 1 < mesh.nodes.size(); ++k)
      sides[key(mesh.nodes[k], mesh.nodes[k + 1])];
  for (const SurfaceMeshTriangle& t : Result.triangles)
    for (int k = 0; k < 3; ++k)
    {
      const auto it = sides.find(key(t.nodes[k], t.nodes[(k + 1) % 3]));
      const std::pair<int, int> side(t.faceId, t.nodes[(k + 2) % 3]);
      if (it != sides.end() &&
          std::find(it->second.begin(), it->second.end(), side) == it->second.end())
        it->second.push_back(side);
    }
  bool added = false;
  for (int f = 1; f <= Faces.Extent(); ++f)
  {
    const int faceId = OriginalFace[f - 1];
    std::vector<FaceBoundaryCurve> curves;
    std::set<int> seen;
    for (TopExp_Explorer ex(Faces(f), TopAbs_EDGE); ex.More(); ex.Next())
    {
      const int e = Edges.FindIndex(ex.Current()) - 1;
      const EdgeMesh& mesh = EdgeMeshes[static_cast<size_t>(e)];
      if (!seen.insert(e).second || mesh.nodes.size() < 2)
        continue;
      FaceBoundaryCurve curve;
      curve.ends = { mesh.nodes.front(), mesh.nodes.back() };
      for (size_t k = 0; k < mesh.nodes.size(); ++k)
        curve.points.push_back(points[static_cast<size_t>(mesh.nodes[k])]);
      for (size_t k = 0; k + 1 < mesh.nodes.size(); ++k)
      {
        // Known where exactly one triangle of the face stands on the segment (a seam or a
        // crease has the face on both sides).
        int third = -1, count = 0;
        for (const auto& [id, node] : sides.at(key(mesh.nodes[k], mesh.nodes[k + 1])))
          if (id == faceId)
          {
            third = node;
            ++count;
          }
        Eigen::Vector3d into = Eigen::Vector3d::Zero();
        const Eigen::Vector3d along = curve.points[k + 1] - curve.points[k];
        if (count == 1 && along.norm() > 0)
        {
          const Eigen::Vector3d u = along.normalized();
          into = points[static_cast<size_t>(third)] - curve.points[k];
          into -= into.dot(u) * u;
          into = into.norm() > 0 ? Eigen::Vector3d(into.normalized()) : Eigen::Vector3d::Zero();
        }
        curve.inward.push_back(into);
      }
      curves.push_back(std::move(curve));
    }
    const std::vector<BoundaryGap> gaps =
      gapsAcrossFace(curves, [&](const Eigen::Vector3d& x) { return Sizing->size(x); });
    for (const BoundaryGap& gap : gaps)
    {
      // Narrower than the floor allows: elements of the floor would still span it.
      if (gap.width >= FaceFloors[f - 1] && gap.width < Sizing->size(gap.at) / kProximityMargin)
      {
        Size->setSourceFloor(FaceFloors[f - 1]);
        Size->addSizeSource(gap.at, gap.width);
        added = true;
      }
    }
  }
  return added;
}

// Meshes one face into `out`. Touches nothing shared: OCCT exceptions and any other are caught
// here, in the thread that meshes the face.
FaceOutcome SurfaceMesher::meshOneFace(int faceIndex, FaceTriangles& out) const
{
  FaceOutcome outcome;
  std::string error;
  bool ok = false;
  const TopoDS_Face& face = TopoDS::Face(Faces(faceIndex));
  std::string gap;
  try
  {
    gap = openWireGap(face);
    if (!gap.empty() && !FacesInSolids.Contains(face))
    {
      // A face of no solid that encloses nothing: skipped, and said.
      outcome.message = "face " + std::to_string(OriginalFace[faceIndex - 1]) +
                        " is not meshed: it belongs to no solid and " + gap +
                        ", so it encloses nothing";
      return outcome;
    }
    ok = meshFace(faceIndex, out, error);
  }
  catch (const Standard_Failure& failure)
  {
    error = std::string("OpenCASCADE failed: ") + failure.GetMessageString();
  }
  catch (const std::exception& e)
  {
    error = e.what();
  }
  catch (...)
  {
    // Nothing may leave a worker thread (std::terminate).
    error = "an unknown exception";
  }
  if (!ok)
  {
    out.triangles.clear();
    // A face of no solid that could not be meshed because its boundary does not hold together:
    // skipped, and said why.
    const std::string junction = FacesInSolids.Contains(face) ? "" : wideJunctionGap(face);
    if (!junction.empty())
    {
      outcome.message = "face " + std::to_string(OriginalFace[faceIndex - 1]) +
                        " is not meshed: it belongs to no solid and " + junction +
                        ", so it encloses nothing definite (" + error + ")";
      return outcome;
    }
    outcome.failed = true;
    outcome.message = (gap.empty() ? "" : gap + ": ") + error;
  }
  return outcome;
}

// Appends a meshed face's own nodes to Result.points and renumbers its triangles to match, and
// records what it said: called in face order, it gives what meshing the faces one after the
// other in one thread gives.
void SurfaceMesher::mergeFace(int faceIndex, FaceTriangles& face, const FaceOutcome& outcome)
{
  const int shift = static_cast<int>(Result.points.size()) - face.firstOwnNode;
  for (std::array<int, 6>& t : face.triangles)
  {
    for (int& n : t)
    {
      if (n >= face.firstOwnNode)
      {
        n += shift;
      }
    }
  }
  // A failed face's nodes stay too (as they did when faces were meshed into one list).
  Result.points.insert(Result.points.end(), face.points.begin(), face.points.end());
  NodeList().swap(face.points);
  if (outcome.failed)
  {
    FailedFaceIndices.push_back(faceIndex - 1);
    const int faceId = OriginalFace[faceIndex - 1];
    if (std::find(Result.failedFaces.begin(), Result.failedFaces.end(), faceId) ==
        Result.failedFaces.end())
    {
      Result.failedFaces.push_back(faceId);
    }
    Result.errors.push_back("face " + std::to_string(faceId) +
                            " could not be meshed: " + outcome.message);
  }
  else if (!outcome.message.empty() &&
           std::find(Result.warnings.begin(), Result.warnings.end(), outcome.message) ==
             Result.warnings.end())
  {
    Result.warnings.push_back(outcome.message); // once over the passes
  }
}

// Discretizes every edge, then meshes every face, reporting progress from progressStart to
// progressEnd. False if aborted.
//
// The faces are meshed on Options.threads threads, each taking the next face not yet started
// (faces differ widely in cost). meshFace only reads the mesher's state (the shape's maps, the
// edge meshes, the size field, the options) and builds its own OCCT adaptors; each face's nodes,
// triangles and messages are its own until they are merged in face order, so the result does
// not depend on the number of threads. Progress and abort go through the calling thread only
// (they reach VTK); a face not started after an abort is skipped.
bool SurfaceMesher::meshEdgesAndFaces(double progressStart, double progressEnd)
{
  FailedFaceIndices.clear();
  meshEdges();
  const int faceCount = Faces.Extent();
  const int firstOwnNode = static_cast<int>(Result.points.size());
  std::vector<FaceTriangles> faces(faceCount);
  std::vector<FaceOutcome> outcomes(faceCount);
  for (FaceTriangles& face : faces)
  {
    face.firstOwnNode = firstOwnNode;
  }

  std::atomic<int> finished{ 0 };
  std::atomic<bool> stop{ false };
  const std::thread::id caller = std::this_thread::get_id();
  // Abort is asked, and progress told, on the calling thread only.
  const auto stopRequested = [&]()
  {
    if (std::this_thread::get_id() == caller && !stop && aborted())
    {
      stop = true;
    }
    return stop.load();
  };
  const auto meshFace = [&](std::size_t f)
  {
    outcomes[f] = meshOneFace(static_cast<int>(f) + 1, faces[f]);
    const int done = ++finished;
    if (std::this_thread::get_id() == caller && Options.progress)
    {
      Options.progress(progressStart +
                       (progressEnd - progressStart) * static_cast<double>(done) / faceCount);
    }
  };
  parallelForEachItem(static_cast<std::size_t>(faceCount),
                      resolveThreadCount(Options.threads),
                      meshFace,
                      stopRequested);
  // A backend may run no worker on the calling thread: ask once more.
  if (stop || aborted())
  {
    Result.aborted = true;
    return false;
  }
  for (int f = 0; f < faceCount; ++f)
  {
    mergeFace(f + 1, faces[f], outcomes[f]);
  }
  assembleSolids(faces);
  return true;
}

BRepSurfaceMeshResult SurfaceMesher::run()
{
  TopExp::MapShapes(Shape, TopAbs_FACE, Faces);
  TopExp::MapShapes(Shape, TopAbs_EDGE, Edges);
  TopExp::MapShapes(Shape, TopAbs_VERTEX, Vertices);
  TopExp::MapShapes(Shape, TopAbs_SOLID, Solids);
  for (int s = 1; s <= Solids.Extent(); ++s)
  {
    TopExp::MapShapes(Solids(s), TopAbs_FACE, FacesInSolids);
  }
  buildSizeField();
  const bool proximity = Options.elementsAcrossThickness > 0;
  if (!meshEdgesAndFaces(0, proximity ? 0.5 : 1))
  {
    return std::move(Result);
  }
  // A second pass where thin walls or narrow gaps across faces asked for smaller elements.
  if (proximity)
  {
    const bool walls = addWallSizes();
    const bool gaps = addGapSizes();
    if (walls || gaps)
    {
      remesh();
    }
  }
  // A face that could not be meshed is meshed again with smaller elements, twice at most.
  for (int round = 0; round < 2 && !Result.aborted && refineFailedFaces(); ++round)
  {
    remesh();
  }
  // Faces meshed apart can cut each other where they come close: both are refined there, twice
  // at most; what still crosses is an error naming the faces.
  for (int round = 0; round < 3 && !Result.aborted && refineCrossings(round == 2); ++round)
  {
    remesh();
  }
  return std::move(Result);
}

// Meshes every edge and face again with the size field as it is now, keeping the warnings.
void SurfaceMesher::remesh()
{
  BRepSurfaceMeshResult previous = std::move(Result);
  Result = BRepSurfaceMeshResult();
  Result.elementSize = previous.elementSize;
  Result.warnings = std::move(previous.warnings);
  EdgeMeshes.clear();
  meshEdgesAndFaces(0.5, 1);
}

// The faces that could not be meshed ask for elements half as long as the longest segment of
// their boundary, along and inside them, below the size floor if need be (a boundary too coarse
// for its face: on occt__bug32314_corrupted.stp at 1/8 of the diagonal, a triangle had to join
// the two copies of a seam node); true if one did. Each says so in a warning.
bool SurfaceMesher::refineFailedFaces()
{
  bool refined = false;
  for (const int f : FailedFaceIndices)
  {
    double longest = 0;
    for (TopExp_Explorer ex(Faces(f + 1), TopAbs_EDGE); ex.More(); ex.Next())
    {
      const EdgeMesh& mesh = EdgeMeshes[Edges.FindIndex(ex.Current()) - 1];
      for (std::size_t k = 0; k + 1 < mesh.nodes.size(); ++k)
        longest = std::max(
          longest, (Result.points[mesh.nodes[k]] - Result.points[mesh.nodes[k + 1]]).norm());
    }
    const double wanted = 0.5 * longest;
    if (!(wanted > 0) || !(wanted < FaceCaps[f]))
      continue;
    // The size floor (MinElementSize, or a small solid's own) gives way: a face left unmeshed
    // leaves its solid without a mesh.
    const bool belowFloor = wanted < FaceFloors[f];
    const double floor = FaceFloors[f];
    FaceFloors[f] = std::min(FaceFloors[f], wanted);
    addFaceSize(f, wanted);
    refined = true;
    std::ostringstream text;
    text << "face " << OriginalFace[f] << " could not be meshed at the size asked for: tried "
         << "again with elements of at most " << wanted;
    if (belowFloor)
      text << ", below the smallest size " << floor << " (MinElementSize) there";
    Result.warnings.push_back(text.str());
  }
  return refined;
}

// Finds the triangles of each solid's surface that cross others away from shared nodes. Unless
// this is the last chance, asks for elements half as large around both (true if it did for some
// solid); where it cannot (last chance, or already at the minimum size) the faces that still
// cross are an error.
bool SurfaceMesher::refineCrossings(bool lastChance)
{
  bool refined = false;
  for (int s = 0; s < Solids.Extent(); ++s)
  {
    std::vector<int> index;
    const std::vector<std::array<int, 3>> triangles = solidTriangles(s, &index);
    const auto pairs =
      intersectingTriangles(Result.points, triangles, 200, resolveThreadCount(Options.threads));
    if (pairs.empty())
    {
      continue;
    }
    bool refinedHere = false;
    for (const auto& [a, b] : pairs)
    {
      for (const int t : { a, b })
      {
        const auto& tri = triangles[t];
        double longest = 0;
        for (int k = 0; k < 3 && !lastChance; ++k)
        {
          longest =
            std::max(longest, (Result.points[tri[k]] - Result.points[tri[(k + 1) % 3]]).norm());
        }
        for (const int n : tri)
        {
          const Eigen::Vector3d& p = Result.points[n];
          const double wanted = 0.5 * std::min(longest, Sizing->size(p));
          if (!lastChance && wanted >= SolidFloors[s] && wanted < Sizing->size(p))
          {
            Size->setSourceFloor(SolidFloors[s]);
            Size->addSizeSource(p, wanted);
            refinedHere = true;
          }
        }
      }
    }
    refined = refined || refinedHere;
    if (refinedHere)
    {
      continue;
    }
    std::set<std::pair<int, int>> faces;
    for (const auto& [a, b] : pairs)
    {
      const int fa = Result.triangles[index[a]].faceId, fb = Result.triangles[index[b]].faceId;
      faces.insert({ std::min(fa, fb), std::max(fa, fb) });
    }
    const Eigen::Vector3d& at = Result.points[triangles[pairs.front().first][0]];
    std::ostringstream msg;
    msg << "the surface mesh of solid " << s << " intersects itself"
        << (lastChance ? " after refining: " : ": ") << pairs.size()
        << (pairs.size() >= 200 ? "+" : "") << " pair(s) of triangles cross, between faces";
    int listed = 0;
    for (const auto& [fa, fb] : faces)
    {
      if (listed++ < 10)
      {
        msg << (listed > 1 ? "," : "") << " " << fa << " and " << fb;
      }
    }
    msg << " (first near " << at.x() << ", " << at.y() << ", " << at.z() << ")";
    Result.errors.push_back(msg.str());
  }
  return refined;
}
}

BRepSurfaceMeshResult meshBRepSurface(const TopoDS_Shape& shape,
                                      const BRepSurfaceMeshOptions& options)
{
  return SurfaceMesher(shape, options).run();
}
}
