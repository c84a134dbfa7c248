#include "IgesDirectory.h"

#include <fstream>
#include <stdexcept>
#include <string>

namespace afm::data
{
std::map<int, int> CountEntityTypes(const std::filesystem::path& file)
{
  std::ifstream in(file);
  if (!in)
  {
    throw std::runtime_error("cannot open " + file.string());
  }
  std::map<int, int> counts;
  std::string line;
  int lineNumber = 0;
  while (std::getline(in, line))
  {
    ++lineNumber;
    if (!line.empty() && line.back() == '\r')
    {
      line.pop_back();
    }
    // Fixed format: column 73 holds the section letter, columns 74-80 the sequence number.
    if (line.size() < 80 || line[72] != 'D')
    {
      continue;
    }
    try
    {
      const int sequence = std::stoi(line.substr(73, 7));
      if (sequence % 2 == 1)
      {
        ++counts[std::stoi(line.substr(0, 8))];
      }
    }
    catch (const std::exception&)
    {
      throw std::runtime_error(file.string() + ":" + std::to_string(lineNumber) +
                               ": malformed Directory Entry line");
    }
  }
  if (counts.empty())
  {
    throw std::runtime_error(file.string() + ": no Directory Entry section");
  }
  return counts;
}
} // namespace afm::data
