#pragma once
// Adaptive sampling (docs/renderer.md "Adaptive sampling"): a pilot of a few samples per pixel,
// drawn from a scramble of their own, measures each pixel's noise; the plan then gives each pixel
// a count N_p of its main sequence (the one a uniform render draws) in proportion to that noise,
// as Cycles' and pbrt-v4's adaptive samplers spend samples where the noise is, and the renderer
// brings every pixel to a fraction F of its N_p fixed in advance, round by round
// (Renderer::renderPlanTo).
//
// Unbiased where theirs are not (they stop a pixel by its own noise): a pixel's estimate is
// c m_pilot + (1 - c) m_main (render/film.h): the main sequence's count is chosen by the pilot,
// never by the main samples it counts, and the pilot's weight c = P / (P + N^_p F) by N^_p, a
// count from the pixel's 8 neighbours' noise on the scale of one pixel in 64 (whose own pilots
// then weigh nothing), never by the pilot it weighs.
//
// Why a pilot and one main sequence, not rounds re-planned from all that came before (Glow's first
// design): a round with a scramble of its own is a net of its own, and a smooth pixel's error falls
// faster than 1/sqrt(n) within a net; the first round's four samples, weighted by plan, then set
// the error of a pixel that took five times the average (the race's column, docs/performance.md).
// N_p is a power of two, so the main samples are a whole Sobol net (but for the quietest pixels
// where the floor must rise past the powers of two, and a noiseless pilot, which leaves every
// pixel at the average).
#include <cstdint>
#include <vector>

#include "render/film.h"

namespace glow {

// What "noise" the plan follows. Display is Glow's; the other two are for the benchmark that
// measures why (bench/render_bench.cpp, BM_ColumnOverFloor_TimeToRmse_*).
enum class NoiseMeasure {
  Display,   // sigma / sqrt(mu + eps): the error of sqrt(I), about what the display shows
  Linear,    // sigma: the linear image's error
  Relative,  // sigma / (mu + eps)
};

// Every pixel's main-sequence count and pilot weight, row-major, planned once from the pilot.
struct SamplePlan {
  int width = 0, height = 0;
  uint32_t pilotSamples = 0;            // P, the pilot every pixel has
  uint32_t mainAverage = 0;             // a, the main samples per pixel it was planned for
  std::vector<uint32_t> samples;        // N_p
  std::vector<double> neighbourSamples; // N^_p: a count by the neighbours' noise (+inf: weight 0)

  size_t index(int x, int y) const { return static_cast<size_t>(y) * width + x; }
  // The main samples pixel i has at fraction F of the plan: ceil(N_p F), at least 1 (F > 0).
  uint32_t samplesAt(size_t i, double fraction) const;
  // c = P / (P + N^_p F).
  double pilotWeight(size_t i, double fraction) const;
};

// The pilot of an adaptive render of `averageSamples` per pixel: 4 samples, 2 below 16 spp, and
// none below 8 (such a render samples uniformly: a pilot would be most of its budget).
uint32_t adaptivePilotSamples(int64_t averageSamples);

// The largest main average a plan may take (its counts reach 16 times it).
inline constexpr uint32_t kMaxPlanAverageSamples = 1u << 24;

// The plan of a film whose pixels all have the same pilot (Renderer::renderPilotTo), for
// `mainAverage` main samples per pixel on average: N_p proportional to the pixel's noise as a
// viewer sees it, sigma / sqrt(mu + eps) (sigma the pilot's per-sample standard deviation of the
// luminance, mu the pixel's estimate, eps a tenth of the image's mean), averaged over its 3x3
// neighbourhood (one pixel's few samples may all miss a rare path); rounded to a power of two in
// [a/4, 16a] (a = mainAverage, the bounds themselves powers of two inside it), the total brought
// as near the budget as whole pixels' counts allow (assignCounts in the .cpp: where the noisy
// pixels at 16a leave it short, the floor rises, up to a).
SamplePlan planSamples(const Film& film, uint32_t mainAverage, NoiseMeasure measure = NoiseMeasure::Display);

}  // namespace glow
