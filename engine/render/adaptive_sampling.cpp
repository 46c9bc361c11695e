#include "render/adaptive_sampling.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"
#include "render/rgb.h"

namespace glow {

namespace {

// sigma / (mu + eps) of every pixel, row-major.
std::vector<double> relativeNoise(const Film& film) {
  const int w = film.width(), h = film.height();
  std::vector<double> mu(static_cast<size_t>(w) * h), noise(mu.size());
  double meanMu = 0.0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) meanMu += mu[static_cast<size_t>(y) * w + x] = std::max(0.0, luminance(film.mean(x, y)));
  meanMu /= static_cast<double>(mu.size());
  const double eps = std::max(0.1 * meanMu, 1e-12);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      noise[i] = std::sqrt(film.sampleVariance(x, y)) / (mu[i] + eps);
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

SampleRound planSampleRound(const Film& film, uint32_t averageSamples) {
  if (averageSamples < 1 || averageSamples > kMaxRoundAverageSamples)
    throw GlowError("adaptive sampling: a round's average must be 1 .. " + std::to_string(kMaxRoundAverageSamples) +
                    " samples, got " + std::to_string(averageSamples));
  const int w = film.width(), h = film.height();
  SampleRound plan;
  plan.round = film.rounds(0, 0);
  plan.averageSamples = averageSamples;
  plan.samples.assign(static_cast<size_t>(w) * h, static_cast<uint16_t>(averageSamples));
  if (plan.round == 0) return plan;  // nothing measured yet

  const std::vector<double> need = neighbourhoodMean(relativeNoise(film), w, h);
  double meanNeed = 0.0;
  for (double n : need) meanNeed += n;
  meanNeed /= static_cast<double>(need.size());
  if (!(meanNeed > 0.0) || !std::isfinite(meanNeed)) return plan;  // a noiseless image: stay uniform

  const double a = averageSamples;
  const double lo = std::max(1.0, a / 4.0), hi = 4.0 * a;
  for (size_t i = 0; i < need.size(); ++i)
    plan.samples[i] = static_cast<uint16_t>(std::clamp(std::round(a * need[i] / meanNeed), lo, hi));
  return plan;
}

}  // namespace glow
