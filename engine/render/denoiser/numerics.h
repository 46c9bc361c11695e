#pragma once
// Float helpers of the denoiser: which input values it trusts, and an exp() the compiler can
// vectorise (the a-trous row loops evaluate one per tap, 65 million per 960x540 image).
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace glow::denoiser {

// Values beyond this magnitude are treated like non-finite ones: squared (variance) and summed
// over 25 taps they could overflow float. One comparison also rejects NaN and +-inf.
inline constexpr float kMaxUsableValue = 1e18f;
inline bool isUsable(float x) { return std::abs(x) <= kMaxUsableValue; }

// `value` where `keep`, else +0. Bit operations rather than ?: because GCC, under the default
// -ftrapping-math, does not turn a float ?: into a select, and the loop would not vectorise.
inline float keepIf(bool keep, float value) {
  return std::bit_cast<float>(std::bit_cast<uint32_t>(value) & (0u - static_cast<uint32_t>(keep)));
}

// Edge-stopping exponents above this give weights below 4e-11, under float resolution of the
// centre tap's weight; they are cut to exactly zero, which also keeps the squared weights of
// SVGF's variance sums out of the slow subnormal range.
inline constexpr float kExpCutoff = 24.0f;

// e^-x for x >= 0 (0 for x >= kExpCutoff, NaN or negative x) in plain arithmetic, no libm call,
// so loops that use it vectorise. Range reduction e^-x = 2^-n e^-r with n = round(x / ln 2) and
// r = x - n ln 2 in two parts (Cody and Waite 1980), |r| <= ln 2 / 2; then e^-r by its degree-6
// Taylor polynomial. Relative error below 3e-7 (tests/render/denoiser_test.cpp).
inline float expNegative(float x) {
  // Non-negative floats are ordered like their bit patterns, so an integer min clamps x to the
  // cutoff (and NaN and negative x, whose patterns are larger, with it) without a float select.
  constexpr uint32_t kCutoffBits = std::bit_cast<uint32_t>(kExpCutoff);
  const uint32_t clampedBits = std::min(std::bit_cast<uint32_t>(x), kCutoffBits);
  const float clamped = std::bit_cast<float>(clampedBits);
  const int32_t n = static_cast<int32_t>(clamped * 1.44269504f + 0.5f);  // >= 0: truncation rounds
  const float nf = static_cast<float>(n);
  const float u = nf * 0.693359375f - clamped - nf * 2.12194440e-4f;  // -r; ln 2 = hi - lo
  float p = 1.0f / 720.0f;
  p = p * u + 1.0f / 120.0f;
  p = p * u + 1.0f / 24.0f;
  p = p * u + 1.0f / 6.0f;
  p = p * u + 0.5f;
  p = p * u + 1.0f;
  p = p * u + 1.0f;
  const float value = p * std::bit_cast<float>((127 - n) << 23);  // times 2^-n
  return keepIf(clampedBits < kCutoffBits, value);
}

}  // namespace glow::denoiser
