// afm_generate_models: writes the project's shipped CAD models, or checks the committed ones.
//   afm_generate_models --out DIR              write <name>.igs, <name>_trimmed.igs, models.json
//   afm_generate_models --check DIR [--work W] regenerate into W and compare with DIR
//   afm_generate_models --step DIR             write <name>.step copies for peer benchmarks
#include "Check.h"
#include "Generate.h"

#include <Standard_Failure.hxx>

#include <filesystem>
#include <iostream>
#include <optional>
#include <string>

namespace
{
void PrintUsage(std::ostream& out)
{
  out << "usage: afm_generate_models [--out DIR] [--check DIR [--work DIR]] [--step DIR]\n"
         "  --out DIR    write every model as DIR/<name>.igs (Manifold Solid B-Rep, NURBS) and\n"
         "               DIR/<name>_trimmed.igs (trimmed surfaces), plus DIR/models.json\n"
         "  --check DIR  regenerate into the work folder and compare with the files in DIR;\n"
         "               exit status 1 if anything differs\n"
         "  --work DIR   work folder for --check (default: a folder under the system temp dir)\n"
         "  --step DIR   write DIR/<name>.step copies (not committed; for peer meshers)\n";
}
} // namespace

int main(int argc, char* argv[])
{
  std::optional<std::filesystem::path> outFolder, checkFolder, workFolder, stepFolder;
  for (int i = 1; i < argc; ++i)
  {
    const std::string option = argv[i];
    if (option == "--help" || option == "-h")
    {
      PrintUsage(std::cout);
      return 0;
    }
    if (i + 1 >= argc)
    {
      std::cerr << "afm_generate_models: " << option << " needs a folder\n";
      PrintUsage(std::cerr);
      return 2;
    }
    const std::filesystem::path value = argv[++i];
    if (option == "--out")
      outFolder = value;
    else if (option == "--check")
      checkFolder = value;
    else if (option == "--work")
      workFolder = value;
    else if (option == "--step")
      stepFolder = value;
    else
    {
      std::cerr << "afm_generate_models: unknown option " << option << "\n";
      PrintUsage(std::cerr);
      return 2;
    }
  }
  if (!outFolder && !checkFolder && !stepFolder)
  {
    PrintUsage(std::cerr);
    return 2;
  }

  try
  {
    int status = 0;
    if (outFolder)
    {
      afm::data::GenerateAll(*outFolder, std::cout);
      std::cout << "wrote models to " << outFolder->string() << "\n";
    }
    if (stepFolder)
    {
      afm::data::WriteStepCopies(*stepFolder, std::cout);
    }
    if (checkFolder)
    {
      const std::filesystem::path work =
        workFolder.value_or(std::filesystem::temp_directory_path() / "afm_generate_models_check");
      status = afm::data::CheckAgainst(*checkFolder, work, std::cout) == 0 ? 0 : 1;
    }
    return status;
  }
  catch (const Standard_Failure& failure)
  {
    std::cerr << "afm_generate_models: OCCT error: " << failure.GetMessageString() << "\n";
  }
  catch (const std::exception& error)
  {
    std::cerr << "afm_generate_models: " << error.what() << "\n";
  }
  return 1;
}
