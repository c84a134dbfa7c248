// OCCT prints progress and chatter to stdout. This routes its messages away from the
// console: warnings and failures are collected for the caller, the rest is dropped.
#ifndef afm_OCCTMessages_h
#define afm_OCCTMessages_h

#include <string>
#include <vector>

namespace afm
{
// While alive, OCCT's default messenger prints nothing to the console and its
// warning/failure messages are appended to the given list.
class ScopedOCCTMessageCapture
{
public:
  explicit ScopedOCCTMessageCapture(std::vector<std::string>& sink);
  ~ScopedOCCTMessageCapture();
  ScopedOCCTMessageCapture(const ScopedOCCTMessageCapture&) = delete;
  ScopedOCCTMessageCapture& operator=(const ScopedOCCTMessageCapture&) = delete;
};
}

#endif
