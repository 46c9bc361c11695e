#pragma once
// Adaptive sampling (docs/renderer.md "Adaptive sampling"): samples are spent in rounds, and each
// round gives a pixel a share of the round's budget in proportion to its measured relative noise,
// as Cycles and pbrt-v4's adaptive samplers do. Unlike theirs, the estimate stays unbiased: the
// film averages the rounds' means with equal weights (render/film.h), each round's samples are
// freshly scrambled (Renderer::renderRound), and no pixel ever stops; the render stops after a
// number of rounds fixed in advance by the sample budget, or at a time limit, neither of which
// reads the pixels' values.
//
// Equal weights cost variance where a pixel's share changes from round to round, so shares are
// kept within [1/4, 4] of the average (at worst 25% more variance than weighting by count, for
// the first round's pixel; docs/renderer.md works it out).
#include <cstdint>
#include <vector>

#include "render/film.h"

namespace glow {

// How many samples each pixel of a film takes in round `round` (0-based): row-major counts.
struct SampleRound {
  uint32_t round = 0;
  uint32_t averageSamples = 0;
  std::vector<uint16_t> samples;
  uint32_t samplesAt(int x, int y, int width) const { return samples[static_cast<size_t>(y) * width + x]; }
};

// The largest average a round may ask for (its shares must fit 16 bits).
inline constexpr uint32_t kMaxRoundAverageSamples = 4096;

// The next round of a film whose pixels all have the same number of rounds (an interrupted round
// is finished by rendering the same plan again, Renderer::renderRound). The first round is uniform; later ones share averageSamples x pixels
// by each pixel's relative noise sigma / (mu + eps) (sigma the per-sample standard deviation of
// the luminance, mu the pixel's estimate, eps a tenth of the image's mean: a black pixel is not
// infinitely noisy), averaged over its 3x3 neighbourhood (one pixel's few samples may all miss a
// rare path), each share in [max(1, a/4), 4a].
SampleRound planSampleRound(const Film& film, uint32_t averageSamples);

}  // namespace glow
