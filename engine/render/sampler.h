#pragma once
// Sample values for one pixel sample: Owen-scrambled Sobol points, padded dimension by dimension
// (Burley 2020, "Practical Hash-based Owen Scrambling", JCGT 9(4); the same construction as
// pbrt-v4's PaddedSobolSampler and Cycles). Every value is a pure function of
// (seed, pixel, sample index, dimension), so an image does not depend on thread count or on the
// order tiles run in, and progressive passes continue one sequence instead of restarting it.
//
// Each request (get1D or get2D) takes the next dimension slot d. Slot d uses Sobol dimensions 0
// and 1 of a shuffled sample index (nested uniform scrambling of the index keyed by d), then
// Owen-scrambles each coordinate. The shuffle decorrelates slots; within a slot the first 2^k
// samples of a pixel form a (0,k,2)-net, whatever power of two the pass size is.
#include <cstdint>
#include <variant>

#include "core/math.h"
#include "core/rng.h"

namespace glow {

class SobolSampler {
 public:
  SobolSampler(uint64_t pixelKey, uint32_t sampleIndex) : key_(pixelKey), index_(sampleIndex) {}

  double get1D();
  Vec2 get2D();

 private:
  uint64_t key_;
  uint32_t index_;
  uint32_t dimension_ = 0;
};

// Independent uniform numbers (PCG32 keyed by pixel, sample and dimension): the reference the
// Sobol sampler is compared against, and the convergence-rate test's plain Monte Carlo.
class IndependentSampler {
 public:
  IndependentSampler(uint64_t pixelKey, uint32_t sampleIndex)
      : rng_(hashKey(pixelKey, sampleIndex)) {}
  double get1D() { return rng_.nextDouble(); }
  Vec2 get2D() {
    const double x = rng_.nextDouble();
    return Vec2(x, rng_.nextDouble());
  }

 private:
  Pcg32 rng_;
};

enum class SamplerKind { Sobol, Independent };

// The sampler concept: one value type per kind (lajolla's layout), dispatched by std::visit.
class Sampler {
 public:
  Sampler(SamplerKind kind, uint64_t pixelKey, uint32_t sampleIndex);
  double get1D() {
    return std::visit([](auto& s) { return s.get1D(); }, kind_);
  }
  Vec2 get2D() {
    return std::visit([](auto& s) { return s.get2D(); }, kind_);
  }

 private:
  std::variant<SobolSampler, IndependentSampler> kind_;
};

// Building blocks, exposed for the tests.
namespace sobol {
// The first two dimensions of the Sobol sequence, unscrambled: van der Corput, and the
// dimension of primitive polynomial x + 1 (Joe and Kuo 2008 direction numbers).
uint32_t sample(uint32_t index, int dimension);
// Laine-Karras style hash permutation with Vegdahl's improved constants, applied to the
// bit-reversed value: a random nested uniform (Owen) scramble of base-2 digits.
uint32_t nestedUniformScramble(uint32_t x, uint32_t seed);
// What a slot computes, in one: nestedUniformScramble(sample(nestedUniformScramble(index,
// shuffle), k), s_k) for dimension 0 (and 1).
struct Vec2u {
  uint32_t x, y;
};
uint32_t scrambledDimension0(uint32_t index, uint32_t shuffle, uint32_t sx);
Vec2u scrambledDimensions01(uint32_t index, uint32_t shuffle, uint32_t sx, uint32_t sy);
}  // namespace sobol

}  // namespace glow
