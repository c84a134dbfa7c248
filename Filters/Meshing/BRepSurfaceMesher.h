// Meshes every face of a B-Rep shape into size-controlled (quadratic) triangles, conforming
// across shared edges: each edge is discretized once, each face in its parameter plane by the
// meshing core. Output: one oriented, closed triangle set per solid. OCCT stays in here and in
// BRepFaceSurface; the VTK filter only sees the plain result.
#ifndef afm_BRepSurfaceMesher_h
#define afm_BRepSurfaceMesher_h

#include <TopoDS_Shape.hxx>

#include "SizeFunction.h"

#include <Eigen/Core>

#include <array>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace afm
{
struct BRepSurfaceMeshOptions
{
  int order = 2;                 // 1: 3-node triangles, 2: 6-node with mid-nodes on the geometry
  double elementSize = 0;        // 0: automatic, 1/20 of the bounding-box diagonal
  double minElementSize = 0;     // 0: elementSize / 100, at most 1/100 of a solid's diagonal
  double curvatureElements = 12; // elements per 2*pi radians of curvature; 0 = off
  double growthRate = defaultSurfaceGrowthRate; // largest ratio of neighbouring sizes
  // Proximity sizing: a solid's wall gets at least this many elements across its thickness
  // (down to minElementSize), and a narrow gap across a face between its boundary curves
  // elements of its width (BoundaryGaps.h); 0 = off.
  double elementsAcrossThickness = 2;
  // Sizes of single faces (FaceId -> largest edge length there): a face's triangles and the
  // edges of its boundary are no longer, its neighbours grade from it by growthRate. The
  // smallest wins where faces meet and where curvature or proximity ask for less.
  std::map<int, double> faceSizes;
  // A size field given as data (the filter's SizeField input), or null: the size is the
  // smallest of it and the other sizes, and it grades from sizeFieldSamples (its points).
  // Faces are meshed on several threads at once: its size() must be thread-safe.
  const SizeFunction* sizeField = nullptr;
  const std::vector<std::pair<Eigen::Vector3d, double>>* sizeFieldSamples = nullptr;
  // Threads that mesh the faces (0: one per core). The result is the same for any number: each
  // face is meshed on its own and the faces are merged in face order.
  int threads = 0;
  // Called from the calling thread only.
  std::function<void(double)> progress;
  std::function<bool()> abortRequested;
};

struct SurfaceMeshTriangle
{
  std::array<int, 6> nodes; // corners, then mid-nodes on edges (0,1), (1,2), (2,0); -1 if linear
  int faceId;
  int solidId; // -1 for faces of no solid
};

struct BRepSurfaceMeshResult
{
  bool aborted = false;
  std::vector<Eigen::Vector3d> points;
  std::vector<SurfaceMeshTriangle> triangles; // outward-oriented per solid; shared faces twice
  std::vector<int> failedFaces;               // FaceIds that could not be meshed
  std::vector<std::string> errors;            // one message per failed face or open solid
  std::vector<std::string> warnings;
  double elementSize = 0; // the size used (after the automatic choice)
};

BRepSurfaceMeshResult meshBRepSurface(const TopoDS_Shape& shape,
                                      const BRepSurfaceMeshOptions& options);
}

#endif
