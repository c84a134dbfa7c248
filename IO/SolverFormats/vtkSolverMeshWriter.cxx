#include "vtkSolverMeshWriter.h"

#include "SolverMesh.h"

#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkUnstructuredGrid.h"

#include <string>

vtkSolverMeshWriter::~vtkSolverMeshWriter()
{
  this->SetFileName(nullptr);
}

vtkUnstructuredGrid* vtkSolverMeshWriter::GetInput()
{
  return vtkUnstructuredGrid::SafeDownCast(this->Superclass::GetInput());
}

int vtkSolverMeshWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkUnstructuredGrid");
  return 1;
}

void vtkSolverMeshWriter::WriteData()
{
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("No FileName: set the file to write.");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return;
  }
  afm::SolverMesh mesh;
  const std::string why = afm::extractSolverMesh(this->GetInput(), mesh);
  if (!why.empty())
  {
    vtkErrorMacro("Cannot write " << this->FileName << ": " << why);
    this->SetErrorCode(vtkErrorCode::UserError);
    return;
  }
  std::string error;
  if (!afm::writeFileAtomically(
        this->FileName,
        [&](std::ostream& out, std::string&) { return this->WriteMesh(out, mesh); },
        error))
  {
    vtkErrorMacro("Cannot write " << this->FileName << ": " << error);
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  }
}

void vtkSolverMeshWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
