#pragma once
// Where a strand's table nodes lie. Uniform in the field coordinate u = ln(1 + s/l) of the tip
// field g = (l / (l + s))^2 (MODEL.md section 2): every interval sees the same drift-speed ratio
// v(s_n) / v(s_{n+1}), so nodes crowd near the tip where the coefficients change and the solver
// rarely has to sub-step. Uniform in s for the uniform column (l = infinity). Lookups stay O(1).
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "discharge/phi_functions.h"

namespace glow {

class NodeGrid {
 public:
  NodeGrid() = default;
  NodeGrid(double length, double falloffLength, int64_t intervals)
      : length_(length), falloff_(falloffLength), intervals_(std::max<int64_t>(1, intervals)),
        uniform_(!std::isfinite(falloffLength) || length / falloffLength < 1e-6),
        uEnd_(uniform_ ? length : std::log1p(length / falloffLength)) {}

  double length() const { return length_; }
  int64_t intervals() const { return intervals_; }

  // s_n, with s_0 = 0 and s_N = L exactly.
  double position(int64_t n) const {
    if (n >= intervals_) return length_;
    const double u = uEnd_ * static_cast<double>(n) / static_cast<double>(intervals_);
    return uniform_ ? u : std::min(length_, falloff_ * exponentialMinusOne(u));
  }

  // The interval n with s in [s_n, s_{n+1}] (clamped to the strand).
  int64_t interval(double s) const {
    const double x = fieldCoordinate(std::clamp(s, 0.0, length_)) / uEnd_ * static_cast<double>(intervals_);
    return std::clamp<int64_t>(static_cast<int64_t>(x), 0, intervals_ - 1);
  }

 private:
  double fieldCoordinate(double s) const { return uniform_ ? s : std::log1p(s / falloff_); }

  double length_ = 0.0;
  double falloff_ = 0.0;
  int64_t intervals_ = 1;
  bool uniform_ = true;
  double uEnd_ = 0.0;
};

}  // namespace glow
