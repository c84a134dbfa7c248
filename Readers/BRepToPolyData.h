// Builds the reader's composite output (display tessellation of faces and edges, with the
// exact shape and its summary in field data) from an OCCT shape. Private to the reader.
#ifndef afm_BRepToPolyData_h
#define afm_BRepToPolyData_h

#include "OCCT/BRepModel.h"
#include "OCCT/DisplayTessellation.h"

#include <functional>
#include <string>
#include <vector>

class vtkFieldData;
class vtkMultiBlockDataSet;

namespace afm
{
struct DisplayBlocksOptions
{
  bool tessellate = true; // false: the same blocks, without triangles or lines
  double deflection = 0;  // absolute chordal deflection
  bool isolate = true;    // tessellate in a worker process (DisplayTessellation.h)
  std::function<void(double)> progress;
  std::function<bool()> abortRequested;
};

struct DisplayBlocksResult
{
  bool aborted = false;
  std::vector<std::string> warnings; // faces or edges drawn coarser or not at all, and why
};

// Fills `output` with "Solids" > "Solid i" > "Face k", "Open Faces" and "Edges" blocks; every
// face block carries FaceId and SolidId even when it has no triangles.
DisplayBlocksResult buildDisplayBlocks(const TopoDS_Shape& shape,
                                       const DisplayBlocksOptions& options,
                                       vtkMultiBlockDataSet* output);

// Adds the exact shape ("BRep", given as its BRepTools text) and its summary arrays to field data.
void addShapeFieldData(const std::string& shapeText,
                       const BRepSummary& summary,
                       const std::string& fileName,
                       vtkFieldData* fieldData);
}

#endif
