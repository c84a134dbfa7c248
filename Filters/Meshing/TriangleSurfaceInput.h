// Turns a VTK triangle surface (vtkPolyData or vtkUnstructuredGrid of linear or quadratic
// triangles) into the meshing core's closed-surface input, one per solid.
#ifndef afm_TriangleSurfaceInput_h
#define afm_TriangleSurfaceInput_h

#include "VolumePipeline.h"

#include "vtkType.h"

#include <string>
#include <vector>

class vtkDataSet;

namespace afm
{
struct TriangleSurfaceInput
{
  bool ok = false;
  std::string error;
  bool quadratic = false;    // every triangle is VTK_QUADRATIC_TRIANGLE
  VolumeMeshingInput volume; // one closed surface per solid; curved edge mid-nodes
  // The triangles with SolidId < 0 (faces that bound no solid, left out) by FaceId, with the
  // mesh edges along which they are open and where the first is: "faces 2, 5 and 6, open along
  // 16 mesh edges (one near (x, y, z))"; empty without them.
  std::string openFaces;
  // Solids meeting at nodes without a face they share there, and solids overlapping (the same
  // boundary triangle on the same side of both): one message each.
  std::vector<std::string> warnings;
};

// Reads the triangles of `input`, merging points with identical coordinates, and groups them by
// the cell array "SolidId" when present (each keeps its cell array "FaceId", else face 0)
// (triangles with a negative SolidId, faces of no solid, are skipped and described in
// openFaces). Other cell types than (quadratic) triangles, vertices and lines give an error. Two
// solids share a node only through a face they both bound from opposite sides (a glued interface):
// solids that touch along an edge or at a point only, or that overlap, get separate copies of the
// node, so that each solid's tetrahedra have an edge-manifold boundary and no face is used by tets
// on its same side twice.
TriangleSurfaceInput extractTriangleSurface(vtkDataSet* input);
}

#endif
