/**
 * @class vtkSolverMeshWriter
 * @brief Base of the solver-format writers: takes port 0 of vtkAdvancingFrontTetrahedralize
 * (4- or 10-node tetrahedra, cell arrays SolidId and BoundaryFaceId), refuses anything else with
 * an error naming the file (no file written), and writes under a temporary name then renames.
 * Subclasses write one format (WriteMesh).
 */
#ifndef vtkSolverMeshWriter_h
#define vtkSolverMeshWriter_h

#include "afmIOSolverFormatsModule.h"

#include "vtkWriter.h"

#include <ostream>

class vtkUnstructuredGrid;
namespace afm
{
struct SolverMesh;
}

class AFMIOSOLVERFORMATS_EXPORT vtkSolverMeshWriter : public vtkWriter
{
public:
  vtkTypeMacro(vtkSolverMeshWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The file to write.
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);

  vtkUnstructuredGrid* GetInput();

protected:
  vtkSolverMeshWriter() = default;
  ~vtkSolverMeshWriter() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  void WriteData() override;
  /// Writes `mesh` in the subclass's format; false when the stream failed.
  virtual bool WriteMesh(std::ostream& out, const afm::SolverMesh& mesh) = 0;

  char* FileName = nullptr;

private:
  vtkSolverMeshWriter(const vtkSolverMeshWriter&) = delete;
  void operator=(const vtkSolverMeshWriter&) = delete;
};

#endif
