#pragma once
// Float helpers of the denoiser: which input values it trusts, an exp() the compiler can
// vectorise (the a-trous row loops evaluate one per tap, 65 million per 960x540 image), and the
// instruction sets those loops are compiled for.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

// Marks a function whose loops are compiled for AVX-512, AVX2 and baseline x86-64, the widest
// the CPU has being picked at load time (GCC/Clang function multi-versioning). Every variant
// runs the same float operations per pixel in the same order; on one machine the result does not
// depend on the thread count. Elsewhere, one baseline version; and under ThreadSanitizer, whose
// instrumented ifunc resolvers run during relocation, before its runtime exists (a SIGSEGV at
// load, docs/testing.md "ThreadSanitizer").
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__SANITIZE_THREAD__)
#define GLOW_DENOISER_HOT_LOOP \
  __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define GLOW_DENOISER_HOT_LOOP
#endif

// Before a loop whose iterations neither read what another writes nor alias: vectorise it
// without run-time alias checks (GCC's ivdep; Clang's assume_safety, as Clang ignores ivdep).
#if defined(__clang__)
#define GLOW_INDEPENDENT_ITERATIONS _Pragma("clang loop vectorize(assume_safety)")
#else
#define GLOW_INDEPENDENT_ITERATIONS _Pragma("GCC ivdep")
#endif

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

// Two floats in one 32-bit word as bfloat16, a float's upper 16 bits (rounded to nearest): 8
// mantissa bits, a relative resolution of 0.4%, for half the bytes. Unpacking is a shift or a
// mask, which vectorises on every instruction set.
inline uint32_t packBfloat16Pair(float low, float high) {
  const auto rounded = [](float x) { return std::bit_cast<uint32_t>(x) + 0x8000u; };
  return (rounded(low) >> 16) | (rounded(high) & 0xffff0000u);
}
inline float lowBfloat16(uint32_t pair) { return std::bit_cast<float>(pair << 16); }
inline float highBfloat16(uint32_t pair) { return std::bit_cast<float>(pair & 0xffff0000u); }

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
