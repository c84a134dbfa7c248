#include "DisplayTessellation.h"

#include "IsolatedWorker.h"
#include "OCCTGuard.h"

#include <BRepAdaptor_Curve.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRep_Tool.hxx>
#include <GCPnts_TangentialDeflection.hxx>
#include <Poly_Triangulation.hxx>
#include <TopExp.hxx>
#include <TopLoc_Location.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>
#include <TopoDS_Face.hxx>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <stdexcept>

namespace afm
{
namespace
{
// The work: items 0..F-1 are the faces, F..F+E-1 the edges.
struct Items
{
  TopTools_IndexedMapOfShape faces, edges;
  int count() const { return faces.Extent() + edges.Extent(); }
  bool isFace(int item) const { return item < faces.Extent(); }
  // Edges first: they are quick, and they are what shows a face that cannot be drawn.
  std::vector<int> inOrder() const
  {
    std::vector<int> order;
    for (int e = 0; e < edges.Extent(); ++e)
      order.push_back(faces.Extent() + e);
    for (int f = 0; f < faces.Extent(); ++f)
      order.push_back(f);
    return order;
  }
};

struct Attempt
{
  double deflection, angle;
};

void tessellateFace(const TopoDS_Face& face, const Attempt& a, DisplayFaceMesh& out)
{
  BRepMesh_IncrementalMesh(face, a.deflection, Standard_False, a.angle, Standard_False);
  TopLoc_Location location;
  const Handle(Poly_Triangulation) triangulation = BRep_Tool::Triangulation(face, location);
  if (triangulation.IsNull())
    return;
  const gp_Trsf trsf = location.Transformation();
  for (int i = 1; i <= triangulation->NbNodes(); ++i)
  {
    const gp_Pnt p = triangulation->Node(i).Transformed(trsf);
    out.points.insert(out.points.end(), { p.X(), p.Y(), p.Z() });
  }
  for (int i = 1; i <= triangulation->NbTriangles(); ++i)
  {
    int n1, n2, n3;
    triangulation->Triangle(i).Get(n1, n2, n3);
    out.triangles.insert(out.triangles.end(), { n1 - 1, n2 - 1, n3 - 1 });
  }
}

void tessellateEdge(const TopoDS_Edge& edge, const Attempt& a, DisplayEdgeLine& out)
{
  if (BRep_Tool::Degenerated(edge) || !BRep_Tool::IsGeometric(edge))
    return;
  BRepAdaptor_Curve curve(edge);
  GCPnts_TangentialDeflection sampler(curve, a.angle, a.deflection, 2);
  if (sampler.NbPoints() < 2)
    return;
  for (int k = 1; k <= sampler.NbPoints(); ++k)
  {
    const gp_Pnt p = sampler.Value(k);
    out.points.insert(out.points.end(), { p.X(), p.Y(), p.Z() });
  }
}

// Binary records: 'T' (item tessellated) int32 item, int32 #doubles, int32 #ints, the doubles,
// the ints; 'X' (item failed) int32 item, then the reason.
template<typename T>
void append(std::string& out, const T* data, size_t n)
{
  out.append(reinterpret_cast<const char*>(data), n * sizeof(T));
}

template<typename T>
void take(const std::string& in, size_t& pos, T* data, size_t n)
{
  if (pos + n * sizeof(T) > in.size())
    throw std::runtime_error("a display tessellation record is cut short");
  std::memcpy(data, in.data() + pos, n * sizeof(T));
  pos += n * sizeof(T);
}

std::string encodeItem(int item, const std::vector<double>& points, const std::vector<int>& ints)
{
  std::string out;
  const int32_t head[3] = { item,
                            static_cast<int32_t>(points.size()),
                            static_cast<int32_t>(ints.size()) };
  append(out, head, 3);
  append(out, points.data(), points.size());
  append(out, ints.data(), ints.size());
  return out;
}

class Tessellator
{
public:
  Tessellator(const TopoDS_Shape& shape, const DisplayTessellationOptions& options)
    : Options(options)
  {
    TopExp::MapShapes(shape, TopAbs_FACE, Work.faces);
    TopExp::MapShapes(shape, TopAbs_EDGE, Work.edges);
    Result.faces.resize(Work.faces.Extent());
    Result.edges.resize(Work.edges.Extent());
  }

  DisplayTessellation run()
  {
    std::vector<int> pending = Work.inOrder();
    const Attempt attempts[2] = { { Options.deflection, Options.angle },
                                  { Options.deflection * Options.coarsening,
                                    std::max(Options.angle, 1.0) } };
    for (int level = 0; level < 2 && !pending.empty() && !Result.aborted; ++level)
    {
      Failed.clear();
      runLevel(pending, attempts[level], static_cast<DisplayLevel>(level));
      pending = itemsOf(Failed);
      if (!Failed.empty() && !Result.aborted)
        warn(level);
    }
    return std::move(Result);
  }

private:
  struct Failure
  {
    int item;
    std::string why;
  };

  static std::vector<int> itemsOf(const std::vector<Failure>& failures)
  {
    std::vector<int> items;
    for (const Failure& f : failures)
      items.push_back(f.item);
    return items;
  }

  // Tessellates one item here, guarded; returns "" or why it failed.
  std::string tessellate(int item,
                         const Attempt& a,
                         std::vector<double>& points,
                         std::vector<int>& ints) const
  {
    try
    {
      runOCCTStage("tessellating for display",
                   [&]
                   {
                     if (Work.isFace(item))
                     {
                       DisplayFaceMesh mesh;
                       tessellateFace(TopoDS::Face(Work.faces(item + 1)), a, mesh);
                       points = std::move(mesh.points);
                       ints = std::move(mesh.triangles);
                     }
                     else
                     {
                       DisplayEdgeLine line;
                       tessellateEdge(
                         TopoDS::Edge(Work.edges(item - Work.faces.Extent() + 1)), a, line);
                       points = std::move(line.points);
                     }
                   });
    }
    catch (const std::exception& e)
    {
      return e.what();
    }
    return "";
  }

  void store(int item, std::vector<double>&& points, std::vector<int>&& ints, DisplayLevel level)
  {
    if (Work.isFace(item))
    {
      DisplayFaceMesh& face = Result.faces[item];
      face.points = std::move(points);
      face.triangles = std::move(ints);
      face.level = level;
    }
    else
    {
      DisplayEdgeLine& edge = Result.edges[item - Work.faces.Extent()];
      edge.points = std::move(points);
      edge.level = level;
    }
    ++Done;
    if (Options.progress)
      Options.progress(static_cast<double>(Done) / Work.count());
  }

  bool abortRequested() const { return Options.abortRequested && Options.abortRequested(); }

  // The first attempt has a total limit: what it has not reached by then goes on to the second,
  // which has only the per-item limit (it is coarse, hence fast).
  void runLevel(const std::vector<int>& items, const Attempt& a, DisplayLevel level)
  {
    const bool first = level == DisplayLevel::Requested;
    WorkerLimits limits;
    limits.stallSeconds = Options.itemSeconds * (first ? 1.0 : 0.5);
    limits.cancelled = [this] { return abortRequested(); };
    OCCTDeadline deadline(first ? Options.totalSeconds : 0);
    size_t next = 0; // the first item not yet answered
    while (next < items.size())
    {
      if (abortRequested())
      {
        Result.aborted = true;
        return;
      }
      if (deadline.expired())
      {
        for (; next < items.size(); ++next)
          Failed.push_back({ items[next], timeText(Options.totalSeconds, "all of them") });
        return;
      }
      if (!Options.isolate || !runWorkerFrom(items, next, a, level, limits, deadline))
        runHereFrom(items, next, a, level, deadline);
    }
  }

  // One worker from items[next] on. Returns false if no worker could be started.
  bool runWorkerFrom(const std::vector<int>& items,
                     size_t& next,
                     const Attempt& a,
                     DisplayLevel level,
                     WorkerLimits limits,
                     const OCCTDeadline& deadline)
  {
    const size_t first = next;
    if (deadline.seconds() > 0)
      limits.totalSeconds = std::max(0.1, deadline.secondsLeft());
    const WorkerOutcome outcome = runInWorker(
      [&](WorkerChannel& channel)
      {
        for (size_t k = first; k < items.size(); ++k)
        {
          std::vector<double> points;
          std::vector<int> ints;
          const std::string why = tessellate(items[k], a, points, ints);
          if (why.empty())
            channel.put('T', encodeItem(items[k], points, ints));
          else
            channel.put('X', encodeItem(items[k], {}, {}) + why);
        }
      },
      [&](char type, std::string& body)
      {
        size_t pos = 0;
        int32_t head[3];
        take(body, pos, head, 3);
        if (next >= items.size() || head[0] != items[next])
          throw std::runtime_error("display tessellation records out of order");
        if (type == 'T')
        {
          std::vector<double> points(head[1]);
          std::vector<int> ints(head[2]);
          take(body, pos, points.data(), points.size());
          take(body, pos, ints.data(), ints.size());
          store(items[next], std::move(points), std::move(ints), level);
        }
        else
          Failed.push_back({ items[next], body.substr(pos) });
        ++next;
      },
      limits);
    if (!outcome.started)
      return false;
    if (outcome.cancelled)
      Result.aborted = true;
    else if (!outcome.completed && next < items.size())
    {
      // The item under way when the worker ended is the one that failed (at the total limit,
      // runLevel passes the rest on).
      std::string why;
      if (outcome.stalled)
        why = timeText(limits.stallSeconds, "");
      else if (outcome.timedOut)
        why = timeText(Options.totalSeconds, "all of them");
      else
        why = "OCCT crashed: " + outcome.endDescription();
      Failed.push_back({ items[next], why });
      ++next;
    }
    return true;
  }

  // In this process: a crash raising a signal is caught, a hang inside one call is not.
  void runHereFrom(const std::vector<int>& items,
                   size_t& next,
                   const Attempt& a,
                   DisplayLevel level,
                   const OCCTDeadline& deadline)
  {
    const InProcessOCCTScope inProcess;
    for (; next < items.size() && !deadline.expired() && !abortRequested(); ++next)
    {
      std::vector<double> points;
      std::vector<int> ints;
      const std::string why = tessellate(items[next], a, points, ints);
      if (why.empty())
        store(items[next], std::move(points), std::move(ints), level);
      else
        Failed.push_back({ items[next], why });
    }
  }

  static std::string timeText(double seconds, const char* what)
  {
    std::ostringstream out;
    out << "did not finish in " << seconds << " s" << (*what ? " (" : "") << what
        << (*what ? ")" : "");
    return out.str();
  }

  void warn(int level)
  {
    std::ostringstream out;
    std::vector<int> faces, edges;
    for (const Failure& f : Failed)
      (Work.isFace(f.item) ? faces : edges)
        .push_back(Work.isFace(f.item) ? f.item : f.item - Work.faces.Extent());
    out << "display tessellation of ";
    auto list = [&](const char* what, const std::vector<int>& ids)
    {
      out << what << (ids.size() > 1 ? "s " : " ");
      for (size_t i = 0; i < ids.size() && i < 20; ++i)
        out << (i ? ", " : "") << ids[i];
      if (ids.size() > 20)
        out << " and " << ids.size() - 20 << " more";
    };
    if (!faces.empty())
      list("face", faces);
    if (!edges.empty())
    {
      out << (faces.empty() ? "" : " and ");
      list("edge", edges);
    }
    out << ": " << Failed.front().why << "; "
        << (level == 0 ? "drawn with a " + std::to_string(static_cast<int>(Options.coarsening)) +
                           "x coarser deflection instead"
                       : std::string("not drawn (a face is shown by its edges; the exact shape "
                                     "is unaffected)"));
    Result.warnings.push_back(out.str());
  }

  const DisplayTessellationOptions& Options;
  Items Work;
  DisplayTessellation Result;
  std::vector<Failure> Failed;
  int Done = 0;
};
}

DisplayTessellation tessellateForDisplay(const TopoDS_Shape& shape,
                                         const DisplayTessellationOptions& options)
{
  try
  {
    return Tessellator(shape, options).run();
  }
  catch (const std::exception& e)
  {
    DisplayTessellation none;
    none.warnings.push_back(std::string("no display tessellation: ") + e.what());
    return none;
  }
}
}
