#pragma once
// Display transforms for the quick-look PNG and the editor's viewport: exposure, a tone curve,
// then the sRGB transfer function (IEC 61966-2-1).
#include <algorithm>
#include <cmath>

#include "render/rgb.h"

namespace glow {

enum class ToneCurve {
  Linear,      // clip at 1: for checking values, not for looking at glow
  AcesFitted,  // Stephen Hill's fit of the ACES RRT + sRGB ODT (MJP's BakingLab, 2016)
};

// ACES fitted: sRGB -> ACES AP1-ish input matrix, the RRT+ODT rational fit, and back to sRGB.
// The matrices and coefficients are Hill's, which fold the RRT's saturation into the matrices.
inline Rgb acesFitted(const Rgb& c) {
  const Rgb a(0.59719 * c.x + 0.35458 * c.y + 0.04823 * c.z,
              0.07600 * c.x + 0.90834 * c.y + 0.01566 * c.z,
              0.02840 * c.x + 0.13383 * c.y + 0.83777 * c.z);
  auto rrtOdt = [](double v) {
    const double num = v * (v + 0.0245786) - 0.000090537;
    const double den = v * (0.983729 * v + 0.4329510) + 0.238081;
    return num / den;
  };
  const Rgb b(rrtOdt(a.x), rrtOdt(a.y), rrtOdt(a.z));
  return Rgb(1.60475 * b.x - 0.53108 * b.y - 0.07367 * b.z,
             -0.10208 * b.x + 1.10813 * b.y - 0.00605 * b.z,
             -0.00327 * b.x - 0.07276 * b.y + 1.07602 * b.z);
}

inline double srgbEncode(double linear) {
  const double v = std::clamp(linear, 0.0, 1.0);
  return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055;
}

// Scene radiance (already scaled by exposure) to display-referred sRGB in [0, 1].
inline Rgb toneMap(const Rgb& radiance, ToneCurve curve) {
  Rgb c = glm::max(radiance, Rgb(0.0));
  if (curve == ToneCurve::AcesFitted) c = acesFitted(c);
  return Rgb(srgbEncode(c.x), srgbEncode(c.y), srgbEncode(c.z));
}

}  // namespace glow
