#pragma once
// Seeded, reproducible random numbers (DESIGN.md "Threading"). Every stream is keyed by
// integers (seed, item, dimension ...) through a hash, so results do not depend on the order in
// which threads draw them.
#include <cstdint>

namespace glow {

// 64-bit finaliser of SplitMix64 / MurmurHash3: a bijective avalanche mix.
constexpr uint64_t mix64(uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ull;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebull;
  x ^= x >> 31;
  return x;
}

constexpr uint64_t hashKey(uint64_t a) { return mix64(a + 0x9e3779b97f4a7c15ull); }
template <typename... Rest>
constexpr uint64_t hashKey(uint64_t a, Rest... rest) {
  return mix64(hashKey(a) ^ hashKey(static_cast<uint64_t>(rest)...) * 0x9e3779b97f4a7c15ull);
}

// PCG32 (O'Neill 2014, pcg32 XSH-RR): small state, good statistics, cheap to seed per item.
class Pcg32 {
 public:
  explicit Pcg32(uint64_t seed, uint64_t stream = 0x14057b7ef767814full) {
    inc_ = (stream << 1u) | 1u;
    state_ = 0;
    nextUint();
    state_ += seed;
    nextUint();
  }
  uint32_t nextUint() {
    uint64_t old = state_;
    state_ = old * 6364136223846793005ull + inc_;
    uint32_t xorshifted = static_cast<uint32_t>(((old >> 18u) ^ old) >> 27u);
    uint32_t rot = static_cast<uint32_t>(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((-rot) & 31u));
  }
  // Uniform in [0, 1): 53 bits would need two draws; 32 bits spaced by 2^-32 never reach 1.
  double nextDouble() { return nextUint() * (1.0 / 4294967296.0); }
  // Uniform in [-1, 1).
  double nextSigned() { return 2.0 * nextDouble() - 1.0; }

 private:
  uint64_t state_ = 0;
  uint64_t inc_ = 0;
};

}  // namespace glow
