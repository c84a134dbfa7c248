#include "ShapeSummary.h"

#include "OCCTGuard.h"

#include <BRepAdaptor_Curve.hxx>
#include <BRepBndLib.hxx>
#include <BRepGProp.hxx>
#include <BRep_Tool.hxx>
#include <Bnd_Box.hxx>
#include <GCPnts_AbscissaPoint.hxx>
#include <GProp_GProps.hxx>
#include <TopExp.hxx>
#include <TopTools_IndexedDataMapOfShapeListOfShape.hxx>
#include <TopTools_IndexedMapOfShape.hxx>
#include <TopTools_ListOfShape.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Edge.hxx>

#include <cmath>

namespace afm
{
namespace
{
// An edge bounds the region of its face only if it is neither a seam (both sides on the
// same face), nor degenerate (a pole), nor collapsed to a point within its tolerance.
bool isBoundaryCandidate(const TopoDS_Edge& edge)
{
  if (BRep_Tool::Degenerated(edge))
  {
    return false;
  }
  if (!BRep_Tool::IsGeometric(edge))
  {
    return true;
  }
  BRepAdaptor_Curve curve(edge);
  const double length = GCPnts_AbscissaPoint::Length(curve);
  return length > 2 * BRep_Tool::Tolerance(edge);
}
}

// Edges used by exactly one face (once), i.e. holes in the boundary.
int countFreeEdges(const TopoDS_Shape& shape)
{
  TopTools_IndexedDataMapOfShapeListOfShape edgeFaces;
  TopExp::MapShapesAndUniqueAncestors(shape, TopAbs_EDGE, TopAbs_FACE, edgeFaces);
  int count = 0;
  for (int i = 1; i <= edgeFaces.Extent(); ++i)
  {
    const TopTools_ListOfShape& faces = edgeFaces(i);
    if (faces.Extent() != 1)
    {
      continue;
    }
    const TopoDS_Edge& edge = TopoDS::Edge(edgeFaces.FindKey(i));
    const TopoDS_Face& face = TopoDS::Face(faces.First());
    if (BRep_Tool::IsClosed(edge, face) || !isBoundaryCandidate(edge))
    {
      continue;
    }
    ++count;
  }
  return count;
}

BRepSummary summarizeShape(const TopoDS_Shape& shape)
{
  BRepSummary s;
  runOCCTStage("summarizing the shape",
               [&]
               {
                 TopTools_IndexedMapOfShape solids, shells, faces, edges;
                 TopExp::MapShapes(shape, TopAbs_SOLID, solids);
                 TopExp::MapShapes(shape, TopAbs_SHELL, shells);
                 TopExp::MapShapes(shape, TopAbs_FACE, faces);
                 TopExp::MapShapes(shape, TopAbs_EDGE, edges);
                 s.solids = solids.Extent();
                 s.shells = shells.Extent();
                 s.faces = faces.Extent();
                 s.edges = edges.Extent();
                 for (int i = 1; i <= shells.Extent(); ++i)
                 {
                   if (countFreeEdges(shells(i)) == 0)
                   {
                     ++s.closedShells;
                   }
                 }
                 s.freeEdges = countFreeEdges(shape);
                 for (int i = 1; i <= solids.Extent(); ++i)
                 {
                   // The adaptive integration: the default Gauss rule is ~1% off on NURBS faces.
                   GProp_GProps props;
                   BRepGProp::VolumeProperties(solids(i), props, 1e-9);
                   // Each solid counts with its size: an inside-out one (which the reader
                   // turns outwards or names in a warning) must not cancel another.
                   s.volume += std::abs(props.Mass());
                 }
                 // Tight bounds of the geometry, without the shape tolerances Bnd_Box adds by
                 // default.
                 Bnd_Box box;
                 BRepBndLib::AddOptimal(shape, box, Standard_False, Standard_False);
                 if (!box.IsVoid())
                 {
                   box.Get(
                     s.bounds[0], s.bounds[2], s.bounds[4], s.bounds[1], s.bounds[3], s.bounds[5]);
                 }
               });
  return s;
}
}
