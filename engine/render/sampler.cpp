#include "render/sampler.h"

#include <array>

namespace glow {

namespace sobol {

namespace {

constexpr uint32_t reverseBits(uint32_t x) {
  x = ((x >> 1) & 0x55555555u) | ((x & 0x55555555u) << 1);
  x = ((x >> 2) & 0x33333333u) | ((x & 0x33333333u) << 2);
  x = ((x >> 4) & 0x0f0f0f0fu) | ((x & 0x0f0f0f0fu) << 4);
  x = ((x >> 8) & 0x00ff00ffu) | ((x & 0x00ff00ffu) << 8);
  return (x >> 16) | (x << 16);
}

// Direction numbers v_k = m_k 2^(32-k-1). Dimension 0: m_k = 1 (v_k a single bit), so the
// dimension is the bit reversal of the index (van der Corput). Dimension 1: primitive polynomial
// x + 1 (degree s = 1, a = 0), m_1 = 1, recurrence m_k = 2 m_{k-1} xor m_{k-1} (Bratley and Fox
// 1988; the first row of Joe and Kuo 2008's table).
constexpr std::array<uint32_t, 32> makeDimension1() {
  std::array<uint32_t, 32> v{};
  uint32_t m = 1;
  for (int k = 0; k < 32; ++k) {
    if (k > 0) m = (m << 1) ^ m;
    v[k] = m << (31 - k);
  }
  return v;
}

// The generator-matrix product x = sum over set bits k of the index of v_k, one byte at a time:
// table[b][byte] is the XOR of the direction numbers of the set bits of `byte` at byte b.
constexpr std::array<std::array<uint32_t, 256>, 4> makeByteTables() {
  const auto v = makeDimension1();
  std::array<std::array<uint32_t, 256>, 4> t{};
  for (int b = 0; b < 4; ++b)
    for (int byte = 0; byte < 256; ++byte) {
      uint32_t x = 0;
      for (int bit = 0; bit < 8; ++bit)
        if (byte & (1 << bit)) x ^= v[8 * b + bit];
      t[b][byte] = x;
    }
  return t;
}
constexpr auto kDimension1Tables = makeByteTables();

// The same tables with every entry bit-reversed: reversal is linear under XOR, so they give the
// reversed dimension-1 value directly, which the Owen scramble wants.
constexpr std::array<std::array<uint32_t, 256>, 4> reversedTables() {
  auto t = kDimension1Tables;
  for (auto& row : t)
    for (uint32_t& x : row) x = reverseBits(x);
  return t;
}
constexpr auto kReversedDimension1Tables = reversedTables();

// The hash of an Owen scramble on bit-reversed digits (below); nestedUniformScramble reverses
// around it.
uint32_t laineKarras(uint32_t x, uint32_t seed) {
  // Each step only propagates lower (reversed) bits upwards, so digit i of the result depends on
  // digits above it in the original: exactly the structure of an Owen scramble.
  x ^= x * 0x3d20adeau;
  x += seed;
  x *= (seed >> 16) | 1u;
  x ^= x * 0x05526c56u;
  x ^= x * 0x53a22864u;
  return x;
}

}  // namespace

uint32_t sample(uint32_t index, int dimension) {
  if (dimension == 0) return reverseBits(index);
  const auto& t = kDimension1Tables;
  return t[0][index & 0xffu] ^ t[1][(index >> 8) & 0xffu] ^ t[2][(index >> 16) & 0xffu] ^ t[3][index >> 24];
}

uint32_t nestedUniformScramble(uint32_t x, uint32_t seed) { return reverseBits(laineKarras(reverseBits(x), seed)); }

// Owen-scrambled dimensions 0 and 1 of the sample at `index` shuffled by `shuffle`:
//   index' = rev(LK(rev(index), shuffle)),  x = rev(LK(rev(sample(index', 0)), sx)),
//   y = rev(LK(rev(sample(index', 1)), sy)),
// with the reversals that cancel taken out (sample(i, 0) is rev(i)) and dimension 1 read from
// reversed tables: four bit reversals where the composition has seven (dimension 0 alone: three
// where it has five), the same bits.
uint32_t scrambledDimension0(uint32_t index, uint32_t shuffle, uint32_t sx) {
  const uint32_t shuffled = reverseBits(laineKarras(reverseBits(index), shuffle));
  return reverseBits(laineKarras(shuffled, sx));  // rev(sample(index', 0)) is index'
}
Vec2u scrambledDimensions01(uint32_t index, uint32_t shuffle, uint32_t sx, uint32_t sy) {
  const uint32_t shuffled = reverseBits(laineKarras(reverseBits(index), shuffle));
  const auto& t = kReversedDimension1Tables;
  const uint32_t reversedY =
      t[0][shuffled & 0xffu] ^ t[1][(shuffled >> 8) & 0xffu] ^ t[2][(shuffled >> 16) & 0xffu] ^ t[3][shuffled >> 24];
  return {reverseBits(laineKarras(shuffled, sx)), reverseBits(laineKarras(reversedY, sy))};
}

}  // namespace sobol

namespace {

constexpr double kToUnit = 1.0 / 4294967296.0;  // 2^-32: [0, 2^32) -> [0, 1)

}  // namespace

// Slot d: the index shuffled by the low half of hashKey(key, d), dimension 0 (and 1) scrambled by
// the high half (get2D: both halves of its hash).
double SobolSampler::get1D() {
  const uint64_t slot = hashKey(key_, dimension_++);
  return sobol::scrambledDimension0(index_, static_cast<uint32_t>(slot), static_cast<uint32_t>(slot >> 32)) * kToUnit;
}

Vec2 SobolSampler::get2D() {
  const uint64_t slot = hashKey(key_, dimension_++);
  const uint64_t scramble = hashKey(slot);
  const auto [x, y] = sobol::scrambledDimensions01(index_, static_cast<uint32_t>(slot), static_cast<uint32_t>(scramble),
                                                   static_cast<uint32_t>(scramble >> 32));
  return Vec2(x * kToUnit, y * kToUnit);
}

Sampler::Sampler(SamplerKind kind, uint64_t pixelKey, uint32_t sampleIndex)
    : kind_(kind == SamplerKind::Sobol
                ? std::variant<SobolSampler, IndependentSampler>(SobolSampler(pixelKey, sampleIndex))
                : std::variant<SobolSampler, IndependentSampler>(IndependentSampler(pixelKey, sampleIndex))) {}

}  // namespace glow
