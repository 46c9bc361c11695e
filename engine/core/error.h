#pragma once
// One exception type for user-facing failures. The message always says what went wrong and
// where (file and line, or JSON path) and, for ranges, what is allowed (the brief's standard).
#include <stdexcept>
#include <string>

namespace glow {

class GlowError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace glow
