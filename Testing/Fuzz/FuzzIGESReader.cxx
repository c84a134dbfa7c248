// libFuzzer target: arbitrary bytes through the IGES read path (see FuzzEntry.h).
//
// OCCT is not instrumented (it comes from the distribution), so libFuzzer's own coverage only
// sees our code. To give it something to climb, each run also sets "extra counters" from what
// the input and the reader did: the entity types and forms in the Directory Entry section, the
// error kind and the size of the result.
#include "FuzzEntry.h"

#include <cctype>
#include <cstdlib>
#include <functional>
#include <string>

namespace
{
constexpr size_t CounterCount = 1 << 14;
__attribute__((section("__libfuzzer_extra_counters"))) uint8_t Counters[CounterCount];

void feature(size_t key)
{
  uint8_t& c = Counters[key % CounterCount];
  if (c < 255)
  {
    ++c;
  }
}

size_t mix(size_t a, size_t b)
{
  return a * 1000003u ^ (b + 0x9e3779b97f4a7c15ull + (a << 6) + (a >> 2));
}

// Entity type and form of every Directory Entry pair (fixed columns, letter 'D' in column 73).
void directoryFeatures(const uint8_t* data, size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  size_t start = 0;
  int line = 0;
  long type = 0;
  while (start < text.size())
  {
    size_t end = text.find('\n', start);
    if (end == std::string::npos)
      end = text.size();
    const std::string l = text.substr(start, end - start);
    if (l.size() >= 73 && l[72] == 'D')
    {
      if (line % 2 == 0)
      {
        type = std::strtol(l.substr(0, 8).c_str(), nullptr, 10);
      }
      else
      {
        const long form = std::strtol(l.substr(32, 8).c_str(), nullptr, 10);
        feature(mix(1, mix(static_cast<size_t>(type), static_cast<size_t>(form))));
      }
      ++line;
    }
    else if (l.size() >= 73)
    {
      feature(mix(2, static_cast<unsigned char>(l[72])));
    }
    start = end + 1;
  }
  feature(mix(3, static_cast<size_t>(line > 64 ? 64 : line)));
}

size_t bucket(int n)
{
  size_t b = 0;
  while (n > 0 && b < 12)
  {
    n /= 2;
    ++b;
  }
  return b;
}
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size)
{
  directoryFeatures(data, size);
  const afm::FuzzOutcome outcome = afm::runReadPath(data, size);
  std::string errorKind;
  for (const char c : outcome.error)
  {
    if (!std::isdigit(static_cast<unsigned char>(c)))
      errorKind += c;
  }
  feature(mix(4, std::hash<std::string>()(errorKind)));
  feature(mix(5, outcome.ok));
  feature(mix(6, bucket(outcome.faces)));
  feature(mix(7, bucket(outcome.solids)));
  feature(mix(8, bucket(outcome.shells)));
  feature(mix(9, bucket(outcome.freeEdges)));
  feature(mix(10, bucket(outcome.warnings)));
  feature(mix(11, outcome.textRoundTrip));
  return 0;
}
