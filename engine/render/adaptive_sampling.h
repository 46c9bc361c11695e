#pragma once
// Adaptive sampling (docs/renderer.md "Adaptive sampling"): samples are spent in rounds, and each
// round gives a pixel a share of the round's budget in proportion to its measured noise,
// as Cycles and pbrt-v4's adaptive samplers do. Unlike theirs, the estimate stays unbiased: the
// film averages the rounds' means with weights fixed by their planned sizes (render/film.h), each
// round's samples are freshly scrambled (Renderer::renderRound), and no pixel ever stops; the
// render stops after rounds fixed in advance by the sample budget, or at a time limit, neither of
// which reads the pixels' values.
//
// Weights by plan cost variance where a pixel's share departs from it (the first round is
// uniform), so shares stay within [1/4, 16] of the average: a pixel that settles at 16 times
// has 3.6x the variance weights by count would give at 16 spp, 1.2x at 256, and still 3.4x and
// 13x less than sampling uniformly (docs/renderer.md).
#include <cstdint>
#include <vector>

#include "render/film.h"

namespace glow {

// How many samples each pixel of a film takes in round `round` (0-based): row-major counts.
struct SampleRound {
  uint32_t round = 0;
  uint32_t averageSamples = 0;
  std::vector<uint32_t> samples;
  uint32_t samplesAt(int x, int y, int width) const { return samples[static_cast<size_t>(y) * width + x]; }
};

// The largest average a round may ask for.
inline constexpr uint32_t kMaxRoundAverageSamples = 4096;

// What "noise" the shares follow. Display is Glow's; the other two are for the benchmark that
// measures why (bench/render_bench.cpp, BM_ColumnOverFloor_TimeToRmse_*).
enum class NoiseMeasure {
  Display,   // sigma / sqrt(mu + eps): the error of sqrt(I), about what the display shows
  Linear,    // sigma: the linear image's error
  Relative,  // sigma / (mu + eps)
};

// The next round of a film whose pixels all have the same number of rounds (an interrupted round
// is finished by rendering the same plan again, Renderer::renderRound). The first round is uniform;
// later ones share averageSamples x pixels by each pixel's noise as a viewer sees it,
// sigma / sqrt(mu + eps) (sigma the per-sample standard deviation of the luminance, mu the pixel's
// estimate, eps a tenth of the image's mean), averaged over its 3x3 neighbourhood (one pixel's few
// samples may all miss a rare path), each share in [max(1, a/4), 16a], the shares' total the budget
// (assignShares in the .cpp says where it cannot be).
SampleRound planSampleRound(const Film& film, uint32_t averageSamples, NoiseMeasure measure = NoiseMeasure::Display);

}  // namespace glow
