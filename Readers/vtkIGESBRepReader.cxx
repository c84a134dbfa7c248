#include "vtkIGESBRepReader.h"

#include "BRepToPolyData.h"
#include "OCCT/BRepModel.h"

#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <sys/stat.h>

#include <sstream>

vtkStandardNewMacro(vtkIGESBRepReader);

vtkIGESBRepReader::vtkIGESBRepReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkIGESBRepReader::~vtkIGESBRepReader()
{
  this->SetFileName(nullptr);
  this->SetOutputUnit(nullptr);
}

int vtkIGESBRepReader::CanReadFile(const char* fileName)
{
  return fileName && afm::formatFromExtension(fileName) != afm::CADFormat::Auto ? 1 : 0;
}

std::string vtkIGESBRepReader::CacheKey() const
{
  std::ostringstream key;
  key.precision(17);
  key << (this->FileName ? this->FileName : "") << '|' << this->FileFormat << '|'
      << this->SewingTolerance << '|' << this->Heal << '|'
      << (this->OutputUnit ? this->OutputUnit : "") << '|' << this->DisplayDeflection;
  struct stat info;
  if (this->FileName && stat(this->FileName, &info) == 0)
  {
    key << '|' << info.st_size << '|' << info.st_mtime;
  }
  return key.str();
}

int vtkIGESBRepReader::RequestData(vtkInformation*,
                                   vtkInformationVector**,
                                   vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outInfo);
  const int piece = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());

  const std::string key = this->CacheKey();
  if (!this->Cached || key != this->CachedKey)
  {
    this->Cached = nullptr;
    this->CachedKey.clear();
    const std::string fileName = this->FileName ? this->FileName : "";

    afm::BRepLoadOptions options;
    options.format = static_cast<afm::CADFormat>(this->FileFormat);
    options.sewingTolerance = this->SewingTolerance;
    options.heal = this->Heal;
    options.outputUnit = this->OutputUnit ? this->OutputUnit : "";
    options.progress = [this](double f) { this->UpdateProgress(0.7 * f); };
    const afm::BRepLoadResult loaded = afm::loadBRepFile(fileName, options);
    ++this->NumberOfFileReads;
    if (!loaded.ok)
    {
      vtkErrorMacro(<< "Cannot read " << loaded.error); // the error starts with the file name
      return 0;
    }
    for (const std::string& warning : loaded.warnings)
    {
      vtkWarningMacro(<< "'" << fileName << "': " << warning);
    }
    if (this->CheckAbort())
    {
      return 1;
    }

    auto blocks = vtkSmartPointer<vtkMultiBlockDataSet>::New();
    afm::buildDisplayBlocks(loaded.shape,
                            this->DisplayDeflection,
                            blocks,
                            [this](double f) { this->UpdateProgress(0.7 + 0.3 * f); });
    if (this->CheckAbort())
    {
      return 1; // nothing cached: the next update reads the file again
    }
    afm::addShapeFieldData(loaded.shapeText, loaded.summary, fileName, blocks->GetFieldData());
    this->Cached = blocks;
    this->CachedKey = key;
  }

  if (piece == 0)
  {
    output->ShallowCopy(this->Cached);
  }
  else
  {
    // Other pieces carry the same hierarchy and the exact shape, without display geometry,
    // so downstream filters can share solids between ranks without duplicating output.
    output->CopyStructure(this->Cached);
    output->GetFieldData()->ShallowCopy(this->Cached->GetFieldData());
  }
  this->UpdateProgress(1.0);
  return 1;
}

void vtkIGESBRepReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "FileFormat: " << this->FileFormat << "\n";
  os << indent << "SewingTolerance: " << this->SewingTolerance << "\n";
  os << indent << "Heal: " << this->Heal << "\n";
  os << indent << "OutputUnit: " << (this->OutputUnit ? this->OutputUnit : "(file unit)") << "\n";
  os << indent << "DisplayDeflection: " << this->DisplayDeflection << "\n";
}
