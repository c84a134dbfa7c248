#include "ShapeText.h"

#include "OCCTGuard.h"

#include <BRepTools.hxx>
#include <BRep_Builder.hxx>

#include <sstream>
#include <stdexcept>

namespace afm
{
bool shapeToText(const TopoDS_Shape& shape, std::string& text, std::string& error)
{
  try
  {
    runOCCTStage("writing the shape as BRep text",
                 [&]
                 {
                   std::ostringstream out;
                   BRepTools::Write(
                     shape, out, Standard_False, Standard_False, TopTools_FormatVersion_CURRENT);
                   if (!out)
                   {
                     throw std::runtime_error("the stream failed");
                   }
                   text = out.str();
                 });
  }
  catch (const OCCTStageError& e)
  {
    text.clear();
    error = e.what();
    return false;
  }
  return true;
}

std::string shapeToText(const TopoDS_Shape& shape)
{
  std::string text, error;
  shapeToText(shape, text, error);
  return text;
}

bool shapeFromText(const std::string& text, TopoDS_Shape& shape, std::string& error)
{
  try
  {
    runOCCTStage("parsing the BRep text",
                 [&]
                 {
                   std::istringstream in(text);
                   BRep_Builder builder;
                   BRepTools::Read(shape, in, builder);
                 });
  }
  catch (const OCCTStageError& e)
  {
    shape.Nullify();
    error = std::string("the BRep text could not be parsed: ") + e.what();
    return false;
  }
  if (shape.IsNull())
  {
    error = "the BRep text holds no shape";
    return false;
  }
  return true;
}
}
