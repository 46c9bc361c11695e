#include "render/adaptive_sampling.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "render/rgb.h"

namespace glow {

namespace {

// The noise of every pixel, row-major. Display: sigma / sqrt(mu + eps), the error the pixel's sample adds to sqrt(I),
// by the first-order d sqrt(I) = dI / (2 sqrt(I)). The square root stands for the display's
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

}  // namespace

SampleRound planSampleRound(const Film& film, uint32_t averageSamples, NoiseMeasure measure) {
  if (averageSamples < 1 || averageSamples > kMaxRoundAverageSamples)
    throw GlowError("adaptive sampling: a round's average must be 1 .. " + std::to_string(kMaxRoundAverageSamples) +
                    " samples, got " + std::to_string(averageSamples));
  const int w = film.width(), h = film.height();
  SampleRound plan;
  plan.round = film.rounds(0, 0);
  plan.averageSamples = averageSamples;
  plan.samples.assign(static_cast<size_t>(w) * h, averageSamples);
  if (plan.round == 0) return plan;  // nothing measured yet

  const std::vector<double> need = neighbourhoodMean(pixelNoise(film, measure), w, h);
  double meanNeed = 0.0;
  for (double n : need) meanNeed += n;
  meanNeed /= static_cast<double>(need.size());
  if (!(meanNeed > 0.0) || !std::isfinite(meanNeed)) return plan;  // a noiseless image: stay uniform

  const double a = averageSamples;
  const double lo = std::max(1.0, a / 4.0), hi = 16.0 * a;
  // The shares are proportional to the need, then clamped; the clamps move their total, so the
  // factor is found (bisection: the total only grows with it) that brings it to the budget.
  auto shares = [&](double factor, bool store) {
    uint64_t total = 0;
    for (size_t i = 0; i < need.size(); ++i) {
      const double n = std::clamp(std::round(factor * need[i] / meanNeed), lo, hi);
      total += static_cast<uint64_t>(n);
      if (store) plan.samples[i] = static_cast<uint32_t>(n);
    }
    return total;
  };
  const uint64_t budget = static_cast<uint64_t>(averageSamples) * need.size();
  if (shares(0.0, false) >= budget) {
    // No pixel may take less than one sample, so a round of average 1 (the viewport's passes)
    // cannot meet its budget and adapt: it takes a q / mean(q), clamped, and averages more.
    shares(a, true);
    return plan;
  }
  double below = 0.0, above = hi * 2.0;  // factor 0: every share lo; above: every nonzero need hi
  for (int k = 0; k < 40 && shares(above, false) < budget && above < 1e12; ++k) above *= 2.0;
  for (int k = 0; k < 40; ++k) {
    const double mid = 0.5 * (below + above);
    (shares(mid, false) < budget ? below : above) = mid;
  }
  shares(above, true);
  return plan;
}

}  // namespace glow
