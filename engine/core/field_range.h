#pragma once
// The allowed interval of a numeric setting, shared by the preset reader and the editor.
#include <string>

#include "core/math.h"

namespace glow {

struct Range {
  double lo = -kInfinity;
  double hi = kInfinity;
  bool contains(double x) const { return x >= lo && x <= hi; }
  std::string describe() const;  // "[lo, hi]" in formatNumber's form
};

// A number as messages print it: whole numbers in full, others in the shortest form that reads
// back as the same double (so 0.001 (1 - 1e-12) never prints as 0.001); "inf" and "-inf".
std::string formatNumber(double x);

}  // namespace glow
