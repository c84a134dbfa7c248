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

#include <array>
#include <cmath>
#include <sstream>

vtkStandardNewMacro(vtkIGESBRepReader);

struct vtkIGESBRepReader::LoadedShape
{
  afm::BRepLoadResult result;
};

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

std::string vtkIGESBRepReader::LoadKey() const
{
  std::ostringstream key;
  key.precision(17);
  key << (this->FileName ? this->FileName : "") << '|' << this->FileFormat << '|'
      << this->SewingTolerance << '|' << this->Heal << '|'
      << (this->OutputUnit ? this->OutputUnit : "");
  struct stat info;
  if (this->FileName && stat(this->FileName, &info) == 0)
  {
    key << '|' << info.st_size << '|' << info.st_mtime;
  }
  return key.str();
}

std::string vtkIGESBRepReader::DisplayKey() const
{
  std::ostringstream key;
  key.precision(17);
  key << this->DisplayTessellation << '|' << this->DisplayDeflection;
  return key.str();
}

int vtkIGESBRepReader::RequestData(vtkInformation*,
                                   vtkInformationVector**,
                                   vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkMultiBlockDataSet* output = vtkMultiBlockDataSet::GetData(outInfo);
  const int piece = outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
  const std::string fileName = this->FileName ? this->FileName : "";

  const std::string loadKey = this->LoadKey();
  if (!this->Loaded || loadKey != this->LoadedKey)
  {
    this->Loaded.reset();
    this->LoadedKey.clear();
    this->Cached = nullptr;
    this->CachedKey.clear();

    afm::BRepLoadOptions options;
    options.format = static_cast<afm::CADFormat>(this->FileFormat);
    options.sewingTolerance = this->SewingTolerance;
    options.heal = this->Heal;
    options.outputUnit = this->OutputUnit ? this->OutputUnit : "";
    options.progress = [this](double f) { this->UpdateProgress(0.7 * f); };
    auto loaded = std::make_unique<LoadedShape>();
    loaded->result = afm::loadBRepFile(fileName, options);
    ++this->NumberOfFileReads;
    if (!loaded->result.ok)
    {
      vtkErrorMacro(<< "Cannot read " << loaded->result.error); // it starts with the file name
      return 0;
    }
    for (const std::string& warning : loaded->result.warnings)
    {
      vtkWarningMacro(<< "'" << fileName << "': " << warning);
    }
    this->Loaded = std::move(loaded);
    this->LoadedKey = loadKey;
    if (this->CheckAbort())
    {
      return 1;
    }
  }

  const std::string cacheKey = loadKey + '|' + this->DisplayKey();
  if (!this->Cached || cacheKey != this->CachedKey)
  {
    const afm::BRepLoadResult& loaded = this->Loaded->result;
    const std::array<double, 6>& b = loaded.summary.bounds;
    const double diagonal =
      std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
                (b[5] - b[4]) * (b[5] - b[4]));
    afm::DisplayBlocksOptions display;
    display.tessellate = this->DisplayTessellation;
    display.deflection = this->DisplayDeflection * (diagonal > 0 ? diagonal : 1.0);
    display.progress = [this](double f) { this->UpdateProgress(0.7 + 0.3 * f); };
    display.abortRequested = [this] { return this->CheckAbort(); };
    auto blocks = vtkSmartPointer<vtkMultiBlockDataSet>::New();
    const afm::DisplayBlocksResult built = afm::buildDisplayBlocks(loaded.shape, display, blocks);
    if (built.aborted || this->CheckAbort())
    {
      return 1; // nothing cached: the next update builds the display again
    }
    for (const std::string& warning : built.warnings)
    {
      vtkWarningMacro(<< "'" << fileName << "': " << warning);
    }
    afm::addShapeFieldData(loaded.shapeText, loaded.summary, fileName, blocks->GetFieldData());
    this->Cached = blocks;
    this->CachedKey = cacheKey;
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
  os << indent << "DisplayTessellation: " << this->DisplayTessellation << "\n";
}
