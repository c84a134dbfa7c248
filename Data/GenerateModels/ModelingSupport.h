// Checked wrappers around OCCT modelling operations: every model step either succeeds with a valid
// shape or throws with a message that names the step, so a bad model never reaches the IGES files.
#pragma once

#include <BRepAlgoAPI_BuilderAlgo.hxx>
#include <BRepBuilderAPI_MakeShape.hxx>
#include <TopoDS_Shape.hxx>

namespace afm::data
{
// The result of a built Boolean/general-fuse operation; throws if it failed or is invalid.
TopoDS_Shape CheckedBoolean(BRepAlgoAPI_BuilderAlgo& operation, const char* step);

// The result of a built fillet/chamfer/draft/sweep operation; throws if it failed or is invalid.
TopoDS_Shape CheckedResult(BRepBuilderAPI_MakeShape& operation, const char* step);

// Merges coplanar/co-cylindrical faces left by Booleans into single faces.
TopoDS_Shape UnifyFaces(const TopoDS_Shape& shape, const char* step);

// Throws unless BRepCheck_Analyzer accepts the shape.
void RequireValid(const TopoDS_Shape& shape, const char* step);
} // namespace afm::data
