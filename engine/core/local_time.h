#pragma once
// The wall-clock time as text, for the files that record when they were written (an EXR's
// capDate, the editor's recovery record).
#include <ctime>
#include <string>

namespace glow {

// Now in local time through strftime's `format` ("%Y-%m-%d %H:%M:%S").
inline std::string localTimeText(const char* format) {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char text[64];
  return std::strftime(text, sizeof text, format, &local) ? std::string(text) : std::string();
}

}  // namespace glow
