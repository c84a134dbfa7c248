// Builds the reader's composite output (display tessellation of faces and edges, with the
// exact shape and its summary in field data) from an OCCT shape. Private to the reader.
#ifndef afm_BRepToPolyData_h
#define afm_BRepToPolyData_h

#include "OCCT/BRepModel.h"

#include <functional>

class vtkFieldData;
class vtkMultiBlockDataSet;

namespace afm
{
// Fills `output` with "Solids" > "Solid i" > "Face k", "Open Faces" and "Edges" blocks.
// `relativeDeflection` is the tessellation deflection relative to the bounding-box diagonal.
void buildDisplayBlocks(const TopoDS_Shape& shape,
                        double relativeDeflection,
                        vtkMultiBlockDataSet* output,
                        const std::function<void(double)>& progress);

// Adds the exact shape ("BRep", given as its BRepTools text) and its summary arrays to field data.
void addShapeFieldData(const std::string& shapeText,
                       const BRepSummary& summary,
                       const std::string& fileName,
                       vtkFieldData* fieldData);
}

#endif
