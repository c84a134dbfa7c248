/**
 * @class vtkIGESBRepReader
 * @brief Reads IGES (also STEP and OCCT .brep) CAD models into an exact B-Rep plus a display
 * tessellation.
 *
 * Solids (IGES 186) are taken as they are; loose and trimmed faces (IGES 144/143, 510 outside a
 * solid) are sewn with a tolerance relative to the model size, and every shell that closes
 * becomes a solid. Shapes that fail OCCT's validity check are healed.
 *
 * Output: a vtkMultiBlockDataSet
 *   - "Solids": one block per solid, holding one vtkPolyData per face (cell arrays FaceId, SolidId)
 *   - "Open Faces": faces that belong to no closed solid
 *   - "Edges": all B-Rep edges as polylines (cell array EdgeId)
 * and field data: the exact shape as BRepTools text in the vtkStringArray "BRep", the counts
 * NumberOfSolids/Shells/ClosedShells/Faces/Edges/FreeEdges, Volume, Bounds, LengthUnit,
 * FileLengthUnit, SewingToleranceUsed, FileName.
 *
 * The file is read once per change of its name, modification time or reading options.
 */
#ifndef vtkIGESBRepReader_h
#define vtkIGESBRepReader_h

#include "afmIOBRepModule.h"

#include "vtkMultiBlockDataSetAlgorithm.h"
#include "vtkSmartPointer.h"

#include <memory>
#include <string>

class AFMIOBREP_EXPORT vtkIGESBRepReader : public vtkMultiBlockDataSetAlgorithm
{
public:
  static vtkIGESBRepReader* New();
  vtkTypeMacro(vtkIGESBRepReader, vtkMultiBlockDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum FileFormats
  {
    FORMAT_FROM_EXTENSION = 0,
    FORMAT_IGES = 1,
    FORMAT_STEP = 2,
    FORMAT_BREP = 3
  };

  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

  /// How to interpret the file: from its extension (default), IGES, STEP or BRep.
  vtkSetClampMacro(FileFormat, int, FORMAT_FROM_EXTENSION, FORMAT_BREP);
  vtkGetMacro(FileFormat, int);

  /// Largest sewing tolerance for loose faces, relative to the bounding-box diagonal.
  vtkSetClampMacro(SewingTolerance, double, 1e-9, 0.1);
  vtkGetMacro(SewingTolerance, double);

  /// Heal shapes that fail OCCT's B-Rep check (ShapeFix). On by default.
  vtkSetMacro(Heal, bool);
  vtkGetMacro(Heal, bool);
  vtkBooleanMacro(Heal, bool);

  /// Output length unit ("MM", "CM", "M", "IN", "FT", ...); empty keeps the file's unit.
  vtkSetStringMacro(OutputUnit);
  vtkGetStringMacro(OutputUnit);

  /// Display tessellation deflection, relative to the bounding-box diagonal.
  vtkSetClampMacro(DisplayDeflection, double, 1e-5, 0.1);
  vtkGetMacro(DisplayDeflection, double);

  /// Tessellate faces and edges for display (on by default). Off, the output has the same
  /// blocks without triangles or lines, and the exact shape in field data: for scripts that only
  /// mesh or summarize the model. Changing it does not read the file again.
  vtkSetMacro(DisplayTessellation, bool);
  vtkGetMacro(DisplayTessellation, bool);
  vtkBooleanMacro(DisplayTessellation, bool);

  /// How many times the file has been read (parsed, sewn, healed) by this reader; updates that
  /// change nothing that matters reuse the previous read.
  vtkGetMacro(NumberOfFileReads, int);

  /// Whether the file name has an extension this reader understands (.igs .iges .stp .step .brep).
  static int CanReadFile(const char* fileName);

protected:
  vtkIGESBRepReader();
  ~vtkIGESBRepReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  vtkIGESBRepReader(const vtkIGESBRepReader&) = delete;
  void operator=(const vtkIGESBRepReader&) = delete;

  // Everything that decides what a read produces; equal keys mean the loaded shape is valid.
  std::string LoadKey() const;
  // The same for the display blocks built from the loaded shape.
  std::string DisplayKey() const;

  char* FileName = nullptr;
  int FileFormat = FORMAT_FROM_EXTENSION;
  double SewingTolerance = 1e-3;
  bool Heal = true;
  char* OutputUnit = nullptr;
  double DisplayDeflection = 1e-3;
  bool DisplayTessellation = true;

  int NumberOfFileReads = 0;
  struct LoadedShape; // the last read's exact shape (OCCT types stay in the .cxx)
  std::unique_ptr<LoadedShape> Loaded;
  std::string LoadedKey;
  std::string CachedKey; // LoadedKey + DisplayKey of Cached
  vtkSmartPointer<vtkMultiBlockDataSet> Cached;
};

#endif
