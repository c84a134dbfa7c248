// Turns a VTK triangle surface (vtkPolyData or vtkUnstructuredGrid of linear or quadratic
// triangles) into the meshing core's closed-surface input, one per solid.
#ifndef afm_TriangleSurfaceInput_h
#define afm_TriangleSurfaceInput_h

#include "Tetrahedralizer.h"

#include "vtkType.h"

#include <map>
#include <string>
#include <utility>
#include <vector>

class vtkDataSet;

namespace afm
{
struct SolidSurface
{
  int solidId = 0;
  SurfaceTriangulation surface;    // core input: corner points of this solid only
  std::vector<vtkIdType> inputIds; // surface.points[i] is input point inputIds[i]
};

struct TriangleSurfaceInput
{
  bool ok = false;
  std::string error;
  bool quadratic = false; // every triangle is VTK_QUADRATIC_TRIANGLE
  std::vector<SolidSurface> solids;
  int skippedOpenTriangles = 0; // triangles with SolidId < 0: faces that bound no solid
  // Mid-node of each quadratic boundary edge: (min, max) input corner id -> input mid id.
  std::map<std::pair<vtkIdType, vtkIdType>, vtkIdType> edgeMidNodes;
};

// Reads the triangles of `input`, merging points with identical coordinates, and groups them by
// the cell array "SolidId" when present (triangles with a negative SolidId, faces of no solid,
// are skipped and counted). Other cell types than (quadratic) triangles, vertices
// and lines give an error.
TriangleSurfaceInput extractTriangleSurface(vtkDataSet* input);
}

#endif
