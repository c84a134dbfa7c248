#include "ModelingSupport.h"

#include <BRepCheck_Analyzer.hxx>
#include <ShapeUpgrade_UnifySameDomain.hxx>
#include <Standard_Failure.hxx>

#include <stdexcept>
#include <string>

namespace afm::data
{
void RequireValid(const TopoDS_Shape& shape, const char* step)
{
  if (shape.IsNull())
  {
    throw std::runtime_error(std::string(step) + ": empty result");
  }
  if (!BRepCheck_Analyzer(shape).IsValid())
  {
    throw std::runtime_error(std::string(step) + ": BRepCheck_Analyzer rejects the result");
  }
}

TopoDS_Shape CheckedBoolean(BRepAlgoAPI_BuilderAlgo& operation, const char* step)
{
  if (!operation.IsDone() || operation.HasErrors())
  {
    throw std::runtime_error(std::string(step) + ": Boolean operation failed");
  }
  const TopoDS_Shape result = operation.Shape();
  RequireValid(result, step);
  return result;
}

TopoDS_Shape CheckedResult(BRepBuilderAPI_MakeShape& operation, const char* step)
{
  try
  {
    operation.Build();
    if (!operation.IsDone())
    {
      throw std::runtime_error(std::string(step) + ": operation failed");
    }
    const TopoDS_Shape result = operation.Shape();
    RequireValid(result, step);
    return result;
  }
  catch (const Standard_Failure& failure)
  {
    throw std::runtime_error(std::string(step) + ": " + failure.GetMessageString());
  }
}

TopoDS_Shape UnifyFaces(const TopoDS_Shape& shape, const char* step)
{
  ShapeUpgrade_UnifySameDomain unify(shape,
                                     /*UnifyEdges=*/true,
                                     /*UnifyFaces=*/true,
                                     /*ConcatBSplines=*/false);
  unify.Build();
  const TopoDS_Shape result = unify.Shape();
  RequireValid(result, step);
  return result;
}
} // namespace afm::data
