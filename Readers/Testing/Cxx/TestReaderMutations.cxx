// Mutations of the project's IGES models through loadBRepFile: truncations, random single-byte
// changes (fixed seed), a wrong Terminate section, a missing Parameter section, CRLF line ends
// and no final newline. Every load must end in a shape that summarizes and serializes, or in a
// clear error that names the file: never a crash or a hang. Prints a tally per mutation kind.
//
// AFM_MUTATION_MODELS (environment, optional): comma-separated model names to restrict to;
// AFM_MUTATION_FULL=1: 50 byte changes for the _trimmed models too (10 by default).
#include "OCCT/BRepModel.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace
{
namespace fs = std::filesystem;

struct Tally
{
  int ok = 0;
  int error = 0;
  int crashCaught = 0; // errors that say OCCT crashed (and the reader survived)
  int timedOut = 0;
  double seconds = 0;
};

std::string readFile(const fs::path& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::vector<std::string> splitLines(const std::string& text)
{
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    lines.push_back(line);
  return lines;
}

std::string joinLines(const std::vector<std::string>& lines)
{
  std::string out;
  for (const auto& l : lines)
    out += l + "\n";
  return out;
}

char sectionOf(const std::string& line)
{
  return line.size() >= 73 ? line[72] : ' ';
}

// The Terminate line with every count off: S doubled, G + 3, D - 2, P halved.
std::string wrongTerminate(const std::string& text)
{
  std::vector<std::string> lines = splitLines(text);
  for (auto& l : lines)
  {
    if (sectionOf(l) == 'T' && l.size() >= 32)
    {
      auto field = [&](size_t at, int (*change)(int))
      {
        const int n = std::atoi(l.substr(at + 1, 7).c_str());
        char buffer[16];
        std::snprintf(buffer, sizeof buffer, "%7d", change(n) % 10000000);
        l.replace(at + 1, 7, buffer);
      };
      field(0, [](int n) { return 2 * n; });
      field(8, [](int n) { return n + 3; });
      field(16, [](int n) { return n > 2 ? n - 2 : n + 2; });
      field(24, [](int n) { return n / 2; });
    }
  }
  return joinLines(lines);
}

std::string withoutParameterSection(const std::string& text)
{
  std::vector<std::string> kept;
  for (const auto& l : splitLines(text))
  {
    if (sectionOf(l) != 'P')
      kept.push_back(l);
  }
  return joinLines(kept);
}

std::string withCRLF(const std::string& text)
{
  std::string out;
  for (const char c : text)
  {
    if (c == '\n')
      out += '\r';
    out += c;
  }
  return out;
}

std::string withoutFinalNewline(std::string text)
{
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r'))
    text.pop_back();
  return text;
}

std::vector<std::string> selectedModels()
{
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(AFM_DATA_DIR))
  {
    if (entry.path().extension() == ".igs")
      names.push_back(entry.path().stem().string());
  }
  std::sort(names.begin(), names.end());
  if (const char* only = std::getenv("AFM_MUTATION_MODELS"))
  {
    std::vector<std::string> wanted;
    std::stringstream list(only);
    for (std::string name; std::getline(list, name, ',');)
      wanted.push_back(name);
    names.erase(std::remove_if(names.begin(),
                               names.end(),
                               [&](const std::string& n) {
                                 return std::find(wanted.begin(), wanted.end(), n) == wanted.end();
                               }),
                names.end());
  }
  return names;
}

class Mutations
{
public:
  // Loads `bytes` as <model>_<label>.igs and checks the reader's contract.
  void check(const std::string& kind,
             const std::string& model,
             const std::string& label,
             const std::string& bytes)
  {
    const fs::path path = fs::temp_directory_path() / ("afm_mut_" + model + "_" + label + ".igs");
    std::ofstream(path, std::ios::binary) << bytes;
    afm::BRepLoadOptions options;
    options.timeBudgetSeconds = 60;
    const auto start = std::chrono::steady_clock::now();
    const afm::BRepLoadResult r = afm::loadBRepFile(path.string(), options);
    Tally& t = Tallies[kind];
    t.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const std::string where = model + " " + label;
    if (r.ok)
    {
      ++t.ok;
      EXPECT_FALSE(r.shape.IsNull()) << where;
      try
      {
        const afm::BRepSummary s = afm::summarizeShape(r.shape);
        EXPECT_EQ(s.faces, r.summary.faces) << where;
      }
      catch (const std::exception& e)
      {
        ADD_FAILURE() << where << ": summarizeShape threw: " << e.what();
      }
      std::string text, error;
      EXPECT_TRUE(afm::shapeToText(r.shape, text, error)) << where << ": " << error;
      EXPECT_FALSE(text.empty()) << where;
    }
    else
    {
      ++t.error;
      EXPECT_FALSE(r.error.empty()) << where;
      EXPECT_NE(r.error.find(path.string()), std::string::npos)
        << where << ": the error does not name the file: " << r.error;
      if (r.error.find("crashed") != std::string::npos)
      {
        ++t.crashCaught;
        std::printf("  caught: %s: %s\n", where.c_str(), r.error.c_str());
      }
      if (r.error.find("timed out") != std::string::npos)
      {
        ++t.timedOut;
        std::printf("  timed out: %s: %s\n", where.c_str(), r.error.c_str());
      }
    }
    fs::remove(path);
  }

  void print() const
  {
    std::printf("\n%-22s %6s %6s %14s %9s %9s\n",
                "mutation",
                "ok",
                "error",
                "crash caught",
                "timed out",
                "seconds");
    Tally all;
    for (const auto& [kind, t] : Tallies)
    {
      std::printf("%-22s %6d %6d %14d %9d %9.1f\n",
                  kind.c_str(),
                  t.ok,
                  t.error,
                  t.crashCaught,
                  t.timedOut,
                  t.seconds);
      all.ok += t.ok;
      all.error += t.error;
      all.crashCaught += t.crashCaught;
      all.timedOut += t.timedOut;
      all.seconds += t.seconds;
    }
    std::printf("%-22s %6d %6d %14d %9d %9.1f\n",
                "all",
                all.ok,
                all.error,
                all.crashCaught,
                all.timedOut,
                all.seconds);
  }

private:
  std::map<std::string, Tally> Tallies;
};
}

TEST(ReaderMutations, EveryMutationLoadsOrFailsCleanly)
{
  const std::vector<std::string> models = selectedModels();
  ASSERT_FALSE(models.empty()) << "no models in " << AFM_DATA_DIR;
  Mutations mutations;
  std::mt19937 random(20261213);
  for (const auto& model : models)
  {
    const std::string original = readFile(fs::path(AFM_DATA_DIR) / (model + ".igs"));
    ASSERT_GT(original.size(), 100u) << model;
    for (int k = 1; k <= 20; ++k)
    {
      const size_t at = original.size() * static_cast<size_t>(k) / 21;
      mutations.check("truncated", model, "cut" + std::to_string(at), original.substr(0, at));
    }
    std::uniform_int_distribution<size_t> position(0, original.size() - 1);
    std::uniform_int_distribution<int> byteValue(0, 255);
    // The _trimmed variants hold the same geometry as trimmed surfaces: fewer byte changes keep
    // the test within a few minutes on one core (all 50 with AFM_MUTATION_FULL=1).
    const bool trimmed = model.size() > 8 && model.substr(model.size() - 8) == "_trimmed";
    const int byteChanges = trimmed && std::getenv("AFM_MUTATION_FULL") == nullptr ? 10 : 50;
    for (int i = 0; i < byteChanges; ++i)
    {
      std::string changed = original;
      const size_t at = position(random);
      char value = static_cast<char>(byteValue(random));
      if (value == changed[at])
        value = static_cast<char>(value ^ 0x20);
      changed[at] = value;
      mutations.check("byte changed", model, "byte" + std::to_string(at), changed);
    }
    mutations.check("wrong Terminate", model, "terminate", wrongTerminate(original));
    mutations.check("no Parameter section", model, "noP", withoutParameterSection(original));
    mutations.check("CRLF line ends", model, "crlf", withCRLF(original));
    mutations.check("no final newline", model, "nonl", withoutFinalNewline(original));
  }
  mutations.print();
}
