// Small string helpers shared by the reader's modules (unit names, file extensions, messages).
#ifndef afm_TextUtilities_h
#define afm_TextUtilities_h

#include <algorithm>
#include <cctype>
#include <string>

namespace afm
{
inline std::string upperCase(std::string s)
{
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::toupper(c); });
  return s;
}

inline std::string trimSpaces(const std::string& s)
{
  const auto first = s.find_first_not_of(" \t\r\n");
  if (first == std::string::npos)
    return std::string();
  return s.substr(first, s.find_last_not_of(" \t\r\n") - first + 1);
}
}

#endif
