#include "CADFileReaders.h"

#include "LengthUnits.h"
#include "TextUtilities.h"

#include <BRepTools.hxx>
#include <BRep_Builder.hxx>
#include <IGESControl_Reader.hxx>
#include <IGESData_GlobalSection.hxx>
#include <IGESData_IGESModel.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Reader.hxx>
#include <TColStd_SequenceOfAsciiString.hxx>

namespace afm
{
namespace
{
// Parses the file into the reader's model; what IGES and STEP share.
bool parseFile(XSControl_Reader& reader, const std::string& fileName)
{
  IFSelect_ReturnStatus status = IFSelect_RetVoid;
  runOCCTStage("reading", [&] { status = reader.ReadFile(fileName.c_str()); });
  return status == IFSelect_RetDone;
}

// Transfers the reader's roots (`roots` of them) to one shape; what IGES and STEP share.
bool transferRoots(XSControl_Reader& reader,
                   int roots,
                   const char* formatName,
                   TopoDS_Shape& shape,
                   std::string& error,
                   OCCTDeadline& deadline)
{
  if (roots == 0)
  {
    error =
      std::string("the ") + formatName + " file has no entity that can be transferred to a shape";
    return false;
  }
  runOCCTStage("transferring the entities to shapes",
               [&]
               {
                 reader.TransferRoots(deadline.range());
                 deadline.check("transferring the entities to shapes");
                 shape = reader.OneShape();
               });
  return true;
}

bool readIGES(const std::string& fileName,
              TopoDS_Shape& shape,
              std::string& fileUnit,
              std::string& error,
              OCCTDeadline& deadline)
{
  IGESControl_Reader reader;
  if (!parseFile(reader, fileName))
  {
    error = "not a readable IGES file (the Start/Global/Directory/Parameter sections could not "
            "be parsed)";
    return false;
  }
  const Handle(IGESData_IGESModel) model = reader.IGESModel();
  if (model.IsNull() || model->NbEntities() == 0)
  {
    error = "the IGES file holds no entities";
    return false;
  }
  const IGESData_GlobalSection& global = model->GlobalSection();
  fileUnit =
    global.UnitName().IsNull() ? std::string() : trimSpaces(global.UnitName()->ToCString());
  if (millimetresPerUnit(fileUnit) == 0)
  {
    fileUnit = igesUnitFlagName(global.UnitFlag());
  }
  reader.SetReadVisible(Standard_False);
  int roots = 0;
  runOCCTStage("listing the entities to transfer", [&] { roots = reader.NbRootsForTransfer(); });
  return transferRoots(reader, roots, "IGES", shape, error, deadline);
}

bool readSTEP(const std::string& fileName,
              TopoDS_Shape& shape,
              std::string& fileUnit,
              std::string& error,
              OCCTDeadline& deadline)
{
  STEPControl_Reader reader;
  if (!parseFile(reader, fileName))
  {
    error = "not a readable STEP file";
    return false;
  }
  int roots = 0;
  runOCCTStage("listing the entities to transfer",
               [&]
               {
                 TColStd_SequenceOfAsciiString lengthUnits, angleUnits, solidAngleUnits;
                 reader.FileUnits(lengthUnits, angleUnits, solidAngleUnits);
                 fileUnit =
                   lengthUnits.IsEmpty() ? "MM" : stepUnitName(lengthUnits.First().ToCString());
                 roots = reader.NbRootsForTransfer();
               });
  return transferRoots(reader, roots, "STEP", shape, error, deadline);
}

bool readBRep(const std::string& fileName,
              TopoDS_Shape& shape,
              std::string& fileUnit,
              std::string& error)
{
  BRep_Builder builder;
  bool read = false;
  runOCCTStage("reading", [&] { read = BRepTools::Read(shape, fileName.c_str(), builder); });
  if (!read || shape.IsNull())
  {
    error = "not a readable OCCT BRep file";
    return false;
  }
  fileUnit = "MM"; // BRep files carry no unit; OCCT's convention is millimetres.
  return true;
}
}

CADFormat formatFromExtension(const std::string& fileName)
{
  const auto dot = fileName.find_last_of('.');
  if (dot == std::string::npos)
  {
    return CADFormat::Auto;
  }
  const std::string ext = upperCase(fileName.substr(dot + 1));
  if (ext == "IGS" || ext == "IGES")
    return CADFormat::IGES;
  if (ext == "STP" || ext == "STEP")
    return CADFormat::STEP;
  if (ext == "BREP" || ext == "BRP")
    return CADFormat::BRep;
  return CADFormat::Auto;
}

bool readCADFile(const std::string& fileName,
                 CADFormat format,
                 TopoDS_Shape& shape,
                 std::string& fileUnit,
                 std::string& error,
                 OCCTDeadline& deadline)
{
  if (format == CADFormat::Auto)
    format = formatFromExtension(fileName);
  // Geometry in millimetres whatever the file's unit (set before a reader exists); the loader
  // converts to the output unit.
  Interface_Static::SetCVal("xstep.cascade.unit", "MM");
  switch (format)
  {
    case CADFormat::STEP:
      return readSTEP(fileName, shape, fileUnit, error, deadline);
    case CADFormat::BRep:
      return readBRep(fileName, shape, fileUnit, error);
    default:
      return readIGES(fileName, shape, fileUnit, error, deadline);
  }
}
}
