#include "IgesExport.h"

#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Writer.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESModel.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <STEPControl_Writer.hxx>
#include <TCollection_HAsciiString.hxx>

#include <stdexcept>

namespace afm::data
{
namespace
{
// IGES B-Rep mode flag of IGESControl_Writer's constructor ("write.iges.brep.mode").
constexpr int kFacesMode = 0;
constexpr int kBRepMode = 1;

void WriteIges(const TopoDS_Shape& shape, const std::filesystem::path& file, int mode)
{
  IGESControl_Controller::Init();
  IGESControl_Writer writer("MM", mode);
  // OCCT fills the author from the login name and the file name with a placeholder; name the
  // generator and the file instead. The date stays (it cannot be turned off), which is why the
  // check compares entity counts and volumes, not bytes.
  IGESData_GlobalSection header = writer.Model()->GlobalSection();
  header.SetFileName(new TCollection_HAsciiString(file.filename().string().c_str()));
  header.SetAuthorName(new TCollection_HAsciiString("afm_generate_models"));
  header.SetCompanyName(new TCollection_HAsciiString("AFM mesher project"));
  writer.Model()->SetGlobalSection(header);
  if (!writer.AddShape(shape))
  {
    throw std::runtime_error("IGES writer rejected the shape for " + file.string());
  }
  writer.ComputeModel();
  if (!writer.Write(file.string().c_str()))
  {
    throw std::runtime_error("cannot write " + file.string());
  }
}
} // namespace

void SilenceOcctMessages()
{
  Message::DefaultMessenger()->ChangePrinters().Clear();
}

void WriteIgesBRep(const TopoDS_Shape& shape, const std::filesystem::path& file)
{
  BRepBuilderAPI_NurbsConvert converter(shape, /*Copy=*/true);
  if (!converter.IsDone())
  {
    throw std::runtime_error("NURBS conversion failed for " + file.string());
  }
  WriteIges(converter.Shape(), file, kBRepMode);
}

void WriteIgesTrimmed(const TopoDS_Shape& shape, const std::filesystem::path& file)
{
  WriteIges(shape, file, kFacesMode);
}

void WriteStep(const TopoDS_Shape& shape, const std::filesystem::path& file)
{
  STEPControl_Writer writer;
  if (writer.Transfer(shape, STEPControl_AsIs) != IFSelect_RetDone ||
      writer.Write(file.string().c_str()) != IFSelect_RetDone)
  {
    throw std::runtime_error("cannot write " + file.string());
  }
}
} // namespace afm::data
