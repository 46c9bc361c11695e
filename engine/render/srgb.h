#pragma once
// The sRGB transfer function (IEC 61966-2-1), for data buffers shown as pictures (the viewport's
// albedo view). Scene colour goes to a display through OpenColorIO instead (render/colour_config.h).
#include <algorithm>
#include <cmath>

namespace glow {

inline double srgbEncode(double linear) {
  const double v = std::clamp(linear, 0.0, 1.0);
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

}  // namespace glow
