#include "IgesImport.h"

#include <BRepBuilderAPI_MakeSolid.hxx>
#include <BRepBuilderAPI_Sewing.hxx>
#include <BRepLib.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <IGESControl_Reader.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Compound.hxx>
#include <TopoDS_Shell.hxx>
#include <TopoDS_Solid.hxx>

#include <stdexcept>

namespace afm::data
{
namespace
{
// The generator writes exact geometry, so edges of neighbouring faces meet to within OCCT's
// precision; a small sewing tolerance avoids merging distinct features.
constexpr double kSewingTolerance = 1e-4;

TopoDS_Shape SewIntoSolids(const TopoDS_Shape& faces)
{
  BRepBuilderAPI_Sewing sewing(kSewingTolerance);
  sewing.Add(faces);
  sewing.Perform();
  const TopoDS_Shape sewn = sewing.SewedShape();

  TopoDS_Compound result;
  BRep_Builder builder;
  builder.MakeCompound(result);
  auto addShell = [&](const TopoDS_Shell& shell)
  {
    if (!BRep_Tool::IsClosed(shell))
    {
      builder.Add(result, shell);
      return;
    }
    TopoDS_Solid solid = BRepBuilderAPI_MakeSolid(shell).Solid();
    BRepLib::OrientClosedSolid(solid);
    builder.Add(result, solid);
  };
  for (TopExp_Explorer it(sewn, TopAbs_SHELL); it.More(); it.Next())
  {
    addShell(TopoDS::Shell(it.Current()));
  }
  // A face the sewing left on its own may still be closed by itself (a sphere, a torus).
  for (TopExp_Explorer it(sewn, TopAbs_FACE, TopAbs_SHELL); it.More(); it.Next())
  {
    TopoDS_Shell shell;
    builder.MakeShell(shell);
    builder.Add(shell, it.Current());
    addShell(shell);
  }
  return result;
}
} // namespace

TopoDS_Shape ReadIgesAsSolids(const std::filesystem::path& file)
{
  IGESControl_Reader reader;
  if (reader.ReadFile(file.string().c_str()) != IFSelect_RetDone)
  {
    throw std::runtime_error("cannot read " + file.string());
  }
  reader.TransferRoots();
  const TopoDS_Shape shape = reader.OneShape();
  if (shape.IsNull())
  {
    throw std::runtime_error(file.string() + " transfers to an empty shape");
  }
  if (TopExp_Explorer(shape, TopAbs_SOLID).More())
  {
    return shape;
  }
  return SewIntoSolids(shape);
}
} // namespace afm::data
