#pragma once
// The message of the GlowError that `f` throws, or "" when it throws none: for tests that assert
// what an error says (the path, the JSON pointer, the limit).
#include <functional>
#include <string>

#include "core/error.h"

namespace glow::test {

inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
    return "";
  } catch (const GlowError& e) {
    return e.what();
  }
}

}  // namespace glow::test
