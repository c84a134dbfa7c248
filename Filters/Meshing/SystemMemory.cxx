#include "SystemMemory.h"

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <string>

namespace afm
{
namespace
{
double meminfo(const std::string& key)
{
  std::ifstream in("/proc/meminfo");
  std::string name, unit;
  double kilobytes = 0;
  while (in >> name >> kilobytes)
  {
    std::getline(in, unit);
    if (name == key + ":")
    {
      return kilobytes * 1024.0;
    }
  }
  return -1;
}
}

double totalMemoryBytes()
{
  return meminfo("MemTotal");
}

double availableMemoryBytes()
{
  return meminfo("MemAvailable");
}

double reservedMemoryBytes(double total)
{
  const char* mb = std::getenv("AFM_MEMORY_RESERVE_MB");
  if (mb && *mb)
  {
    return std::atof(mb) * 1024 * 1024;
  }
  return std::max(256.0 * 1024 * 1024, 0.03 * total);
}
}
