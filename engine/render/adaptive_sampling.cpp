#include "render/adaptive_sampling.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "render/rgb.h"

namespace glow {

namespace {

// The noise of every pixel, row-major. Display: sigma / sqrt(mu + eps), the error the pixel's
// sample adds to sqrt(I), by the first-order d sqrt(I) = dI / (2 sqrt(I)). The square root stands for the display's
// curve (sRGB is close to I^(1/2.2)), so the shares minimise the error a viewer sees, as Cycles'
// sqrt-scaled error does: sigma alone (the linear image's error) starves the shadows, sigma / mu
// (relative error) the highlights (docs/renderer.md measures all three).
std::vector<double> pixelNoise(const Film& film, NoiseMeasure measure) {
  const int w = film.width(), h = film.height();
  std::vector<double> mu(static_cast<size_t>(w) * h), noise(mu.size());
  double meanMu = 0.0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) meanMu += mu[static_cast<size_t>(y) * w + x] = std::max(0.0, luminance(film.mean(x, y)));
  meanMu /= static_cast<double>(mu.size());
  // A black pixel is not infinitely noisy: eps, a tenth of the image's mean.
  const double eps = std::max(0.1 * meanMu, 1e-12);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      const double variance = film.sampleVariance(x, y);
      switch (measure) {
        case NoiseMeasure::Display: noise[i] = std::sqrt(variance / (mu[i] + eps)); break;
        case NoiseMeasure::Linear: noise[i] = std::sqrt(variance); break;
        case NoiseMeasure::Relative: noise[i] = std::sqrt(variance) / (mu[i] + eps); break;
      }
    }
  return noise;
}

// The 3x3 box average (clipped at the border).
std::vector<double> neighbourhoodMean(const std::vector<double>& v, int w, int h) {
  std::vector<double> out(v.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double sum = 0.0;
      int n = 0;
      for (int yy = std::max(0, y - 1); yy <= std::min(h - 1, y + 1); ++yy)
        for (int xx = std::max(0, x - 1); xx <= std::min(w - 1, x + 1); ++xx, ++n) sum += v[static_cast<size_t>(yy) * w + xx];
      out[static_cast<size_t>(y) * w + x] = sum / n;
    }
  return out;
}

// Share i: round(k a r_i) clamped to [floor, hi], r_i the pixel's need over the image's mean need.
uint32_t share(double relativeNeed, double k, double a, double floor, double hi) {
  return static_cast<uint32_t>(std::clamp(std::round(k * a * relativeNeed), floor, hi));
}

uint64_t totalShares(const std::vector<double>& relativeNeed, double k, double a, double floor, double hi) {
  uint64_t total = 0;
  for (double r : relativeNeed) total += share(r, k, a, floor, hi);
  return total;
}

// The shares of a round of average a: proportional to the need (k = 1) and clamped to
// [max(1, a/4), 16a]; the clamps move the total, so k is found by bisection (the total only grows
// with k) that brings it to a x pixels. Where even every noisy pixel at 16a leaves it short (a
// thin glow on a black sky), the floor rises instead; a round of average 1 (the viewport's)
// cannot take less than one sample anywhere, keeps k = 1 and averages more.
void assignShares(const std::vector<double>& relativeNeed, uint32_t averageSamples,
                  std::vector<uint32_t>& shares) {
  constexpr int kBisectionSteps = 40;  // k to 2^-40 of its bracket: far below one sample's change
  const double a = averageSamples, hi = 16.0 * a;
  double floor = std::max(1.0, a / 4.0);
  const uint64_t budget = static_cast<uint64_t>(averageSamples) * relativeNeed.size();
  double k = 1.0;
  if (totalShares(relativeNeed, 0.0, a, floor, hi) < budget) {
    // Every nonzero need reaches hi once k a r >= hi, that is k >= 16 / r.
    double minNeed = 0.0;
    for (double r : relativeNeed)
      if (r > 0.0 && (minNeed == 0.0 || r < minNeed)) minNeed = r;
    double below = 0.0, above = minNeed > 0.0 ? 32.0 / minNeed : 1.0;
    if (totalShares(relativeNeed, above, a, floor, hi) < budget) {
      k = above;  // short even so: raise the floor, a whole sample at a time
      while (floor < a && totalShares(relativeNeed, k, a, floor, hi) < budget) floor += 1.0;
    } else {
      for (int step = 0; step < kBisectionSteps; ++step) {
        const double mid = 0.5 * (below + above);
        (totalShares(relativeNeed, mid, a, floor, hi) < budget ? below : above) = mid;
      }
      k = above;
    }
  }
  for (size_t i = 0; i < relativeNeed.size(); ++i) shares[i] = share(relativeNeed[i], k, a, floor, hi);
}

}  // namespace

SampleRound planSampleRound(const Film& film, uint32_t averageSamples, NoiseMeasure measure) {
  if (averageSamples < 1 || averageSamples > kMaxRoundAverageSamples)
    throw GlowError("adaptive sampling: a round's average must be 1 .. " + std::to_string(kMaxRoundAverageSamples) +
                    " samples, got " + std::to_string(averageSamples));
  const int w = film.width(), h = film.height();
  SampleRound plan;
  plan.round = film.rounds(0, 0);
  // A round is planned for the film as a whole: a part-done one is finished with its own plan.
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (film.rounds(x, y) != plan.round)
        throw GlowError("adaptive sampling: pixel " + std::to_string(x) + "," + std::to_string(y) + " has " +
                        std::to_string(film.rounds(x, y)) + " rounds, pixel 0,0 " + std::to_string(plan.round) +
                        ": finish the part-done round with the plan it started with");
  plan.averageSamples = averageSamples;
  plan.samples.assign(static_cast<size_t>(w) * h, averageSamples);
  if (plan.round == 0) return plan;  // nothing measured yet

  std::vector<double> need = neighbourhoodMean(pixelNoise(film, measure), w, h);
  double meanNeed = 0.0;
  for (double n : need) meanNeed += n;
  meanNeed /= static_cast<double>(need.size());
  if (!(meanNeed > 0.0) || !std::isfinite(meanNeed)) return plan;  // a noiseless image: stay uniform

  for (double& n : need) n /= meanNeed;  // once, not in every bisection step
  assignShares(need, averageSamples, plan.samples);
  return plan;
}

}  // namespace glow
