#include "IGESPrecheck.h"

#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <map>
#include <sstream>
#include <vector>

namespace afm
{
namespace
{
struct Line
{
  char section;
  long sequence;
  std::string data; // columns 1-72
};

std::vector<Line> fixedFormatLines(const std::string& text)
{
  std::vector<Line> lines;
  size_t start = 0;
  while (start < text.size())
  {
    size_t end = text.find('\n', start);
    if (end == std::string::npos)
      end = text.size();
    std::string l = text.substr(start, end - start);
    if (!l.empty() && l.back() == '\r')
      l.pop_back();
    if (l.size() >= 73)
    {
      const std::string seq = l.size() > 73 ? l.substr(73, 7) : std::string();
      lines.push_back({ l[72], std::strtol(seq.c_str(), nullptr, 10), l.substr(0, 72) });
    }
    start = end + 1;
  }
  return lines;
}

long field(const std::string& line, size_t index) // 8-column field, 0-based
{
  if (line.size() < 8 * index + 8)
    return 0;
  return std::strtol(line.substr(8 * index, 8).c_str(), nullptr, 10);
}

bool isInteger(const std::string& token, long long& value)
{
  size_t i = 0;
  while (i < token.size() && std::isspace(static_cast<unsigned char>(token[i])))
    ++i;
  const std::string t = token.substr(i);
  char* end = nullptr;
  value = std::strtoll(t.c_str(), &end, 10);
  if (end == t.c_str())
    return false;
  while (*end != '\0' && std::isspace(static_cast<unsigned char>(*end)))
    ++end;
  return *end == '\0';
}

bool isReal(std::string token)
{
  for (char& c : token)
  {
    if (c == 'D' || c == 'd')
      c = 'E'; // FORTRAN double exponent
  }
  size_t i = 0;
  while (i < token.size() && std::isspace(static_cast<unsigned char>(token[i])))
    ++i;
  const std::string t = token.substr(i);
  char* end = nullptr;
  std::strtod(t.c_str(), &end);
  if (end == t.c_str())
    return false;
  while (*end != '\0' && std::isspace(static_cast<unsigned char>(*end)))
    ++end;
  return *end == '\0';
}

// The parameter and record delimiters declared at the start of the Global section.
void delimiters(const std::string& global, char& parameter, char& record)
{
  parameter = ',';
  record = ';';
  size_t pos = 0;
  if (global.compare(0, 2, "1H") == 0 && global.size() > 2)
  {
    parameter = global[2];
    pos = 3;
  }
  if (pos < global.size() && global[pos] == parameter)
    ++pos;
  if (global.compare(pos, 2, "1H") == 0 && global.size() > pos + 2)
    record = global[pos + 2];
}

std::string describe(long type, const std::string& where, const std::string& what)
{
  return "the parameter record of entity " + std::to_string(type) +
         (type == 126 ? " (B-spline curve) " : " (B-spline surface) ") + where + " " + what;
}

// Checks one parameter record (up to its record delimiter) of a 126 or 128 entity.
std::string checkRecord(long type,
                        const std::string& where,
                        const std::string& record,
                        char parameterDelimiter)
{
  std::vector<std::string> tokens;
  std::stringstream split(record);
  for (std::string token; std::getline(split, token, parameterDelimiter);)
    tokens.push_back(token);
  if (!record.empty() && record.back() == parameterDelimiter)
    tokens.emplace_back();

  const size_t counts = type == 126 ? 2 : 4;
  std::vector<long long> n(counts, 0);
  for (size_t k = 0; k < counts; ++k)
  {
    if (tokens.size() <= k + 1 || !isInteger(tokens[k + 1], n[k]))
      return describe(type,
                      where,
                      "does not start with its " + std::to_string(counts) +
                        " counts (upper indices and degrees)");
    if (n[k] < 0 || n[k] > 1000000)
      return describe(type, where, "has a count out of range: " + tokens[k + 1]);
  }
  // 126: K, M, 4 flags, K+M+2 knots, K+1 weights, 3(K+1) poles, V0, V1.
  // 128: K1, K2, M1, M2, 5 flags, K1+M1+2 and K2+M2+2 knots, (K1+1)(K2+1) weights, three times
  // as many pole coordinates, U0, U1, V0, V1.
  long long first = 0, reals = 0;
  if (type == 126)
  {
    first = 1 + 2 + 4;
    reals = (n[0] + n[1] + 2) + 4 * (n[0] + 1) + 2;
  }
  else
  {
    first = 1 + 4 + 5;
    reals = (n[0] + n[2] + 2) + (n[1] + n[3] + 2) + 4 * (n[0] + 1) * (n[1] + 1) + 4;
  }
  const long long available = static_cast<long long>(tokens.size()) - first;
  if (available < reals)
  {
    std::ostringstream what;
    what << "has " << (available > 0 ? available : 0) << " numbers after its counts and flags, "
         << "its counts need " << reals;
    return describe(type, where, what.str());
  }
  for (long long k = first; k < first + reals; ++k)
  {
    if (!isReal(tokens[static_cast<size_t>(k)]))
      return describe(
        type, where, "has a value that is not a number: '" + tokens[static_cast<size_t>(k)] + "'");
  }
  return "";
}

// The record that starts at `begin` of the P lines: columns 1-64 up to the record delimiter.
bool recordFrom(const std::vector<const Line*>& pLines,
                size_t begin,
                char recordDelimiter,
                std::string& record)
{
  record.clear();
  for (size_t i = begin; i < pLines.size(); ++i)
  {
    const std::string data = pLines[i]->data.substr(0, 64);
    const size_t end = data.find(recordDelimiter);
    record += data.substr(0, end);
    if (end != std::string::npos)
      return true;
  }
  return false;
}

long leadingType(const std::string& data, char parameterDelimiter)
{
  long long type = 0;
  const size_t end = data.find(parameterDelimiter);
  return end != std::string::npos && isInteger(data.substr(0, end), type) ? static_cast<long>(type)
                                                                          : 0;
}
}

std::string precheckIGESText(const std::string& text)
{
  const std::vector<Line> lines = fixedFormatLines(text);
  std::string global;
  std::vector<const Line*> pLines, directory;
  for (const Line& l : lines)
  {
    if (l.section == 'G')
      global += l.data;
    else if (l.section == 'P')
      pLines.push_back(&l);
    else if (l.section == 'D')
      directory.push_back(&l);
  }
  if (pLines.empty())
    return "";
  char parameterDelimiter = ',', recordDelimiter = ';';
  delimiters(global, parameterDelimiter, recordDelimiter);

  // Whichever way a damaged file is paired up, every 126 or 128 record OCCT may parse must hold
  // what its counts say: records found by their leading type number in file order, ...
  std::string record;
  for (size_t i = 0; i < pLines.size(); ++i)
  {
    const long type = leadingType(pLines[i]->data, parameterDelimiter);
    if ((type == 126 || type == 128) && recordFrom(pLines, i, recordDelimiter, record))
    {
      const std::string error =
        checkRecord(type,
                    "at parameter line " + std::to_string(pLines[i]->sequence),
                    record,
                    parameterDelimiter);
      if (!error.empty())
        return error;
    }
  }
  // ... and records that a 126 or 128 directory entry points to (by sequence number).
  std::map<long, size_t> bySequence;
  for (size_t i = 0; i < pLines.size(); ++i)
    bySequence.emplace(pLines[i]->sequence, i);
  for (const Line* d : directory)
  {
    const long type = field(d->data, 0);
    const long pointer = field(d->data, 1);
    // The first line of an entry (odd sequence number) holds the parameter pointer.
    if ((type != 126 && type != 128) || pointer <= 0 || d->sequence % 2 != 1)
      continue;
    const std::string where = "at directory line " + std::to_string(d->sequence);
    const auto found = bySequence.find(pointer);
    if (found != bySequence.end() && recordFrom(pLines, found->second, recordDelimiter, record))
    {
      const std::string error = checkRecord(type, where, record, parameterDelimiter);
      if (!error.empty())
        return error;
    }
  }
  return "";
}
}
