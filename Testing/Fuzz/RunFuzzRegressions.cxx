// Runs every file given (or every file in the directories given) through the same read path
// as the libFuzzer target, without libFuzzer: the regression test of the fuzzer's findings.
// A crash, hang or broken reader contract fails the test (the process dies or aborts); each
// file's outcome and time are printed.
#include "FuzzEntry.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

int main(int argc, char** argv)
{
  namespace fs = std::filesystem;
  std::vector<fs::path> files;
  for (int i = 1; i < argc; ++i)
  {
    const fs::path arg(argv[i]);
    if (fs::is_directory(arg))
    {
      for (const auto& entry : fs::directory_iterator(arg))
      {
        const std::string name = entry.path().filename().string();
        if (entry.is_regular_file() && name[0] != '.' && entry.path().extension() != ".md")
          files.push_back(entry.path());
      }
    }
    else if (fs::is_regular_file(arg))
    {
      files.push_back(arg);
    }
    else
    {
      std::fprintf(stderr, "no such file or directory: %s\n", argv[i]);
      return 2;
    }
  }
  std::sort(files.begin(), files.end());
  if (files.empty())
  {
    std::fprintf(stderr, "usage: %s <file or directory>...  (no input files found)\n", argv[0]);
    return 2;
  }
  int ok = 0, failed = 0;
  for (const auto& file : files)
  {
    std::ifstream in(file, std::ios::binary);
    const std::vector<char> bytes((std::istreambuf_iterator<char>(in)),
                                  std::istreambuf_iterator<char>());
    const auto start = std::chrono::steady_clock::now();
    const afm::FuzzOutcome outcome =
      afm::runReadPath(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    (outcome.ok ? ok : failed)++;
    const std::string what =
      outcome.ok ? "ok, " + std::to_string(outcome.faces) + " faces" : "error" + outcome.error;
    std::printf("%-40s %6.2f s  %s\n", file.filename().string().c_str(), seconds, what.c_str());
  }
  std::printf("%d file(s): %d loaded, %d rejected with an error, none crashed\n",
              static_cast<int>(files.size()),
              ok,
              failed);
  return 0;
}
