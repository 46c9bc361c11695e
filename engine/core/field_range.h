#pragma once
// The allowed interval of a numeric setting, shared by the preset reader and the editor.
#include <string>

#include "core/math.h"

namespace glow {

struct Range {
  double lo = -kInfinity;
  double hi = kInfinity;
  bool contains(double x) const { return x >= lo && x <= hi; }
  std::string describe() const;
};

}  // namespace glow
