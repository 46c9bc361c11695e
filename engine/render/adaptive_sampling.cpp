#include "render/adaptive_sampling.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "render/rgb.h"

namespace glow {

namespace {

// The noise of every pixel, row-major. Display: sigma / sqrt(mu + eps), the error the pixel's
// sample adds to sqrt(I), by the first-order d sqrt(I) = dI / (2 sqrt(I)). The square root stands for the display's
// curve (sRGB is close to I^(1/2.2)), so the counts minimise the error a viewer sees, as Cycles'
// sqrt-scaled error does: sigma alone (the linear image's error) starves the shadows, sigma / mu
// (relative error) the highlights (docs/renderer.md measures all three).
std::vector<double> pixelNoise(const Film& film, NoiseMeasure measure, double eps) {
  const int w = film.width(), h = film.height();
  std::vector<double> noise(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double mu = std::max(0.0, luminance(film.pilotMean(x, y)));
      const double variance = film.pilotSampleVariance(x, y);
      double& n = noise[static_cast<size_t>(y) * w + x];
      switch (measure) {
        case NoiseMeasure::Display: n = std::sqrt(variance / (mu + eps)); break;
        case NoiseMeasure::Linear: n = std::sqrt(variance); break;
        case NoiseMeasure::Relative: n = std::sqrt(variance) / (mu + eps); break;
      }
    }
  return noise;
}

// A black pixel is not infinitely noisy: eps, a tenth of the mean of the pixels `counted` admits.
template <class Counted>
double blackLevel(const Film& film, Counted counted) {
  double sum = 0.0;
  int n = 0;
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x)
      if (counted(x, y)) {
        sum += std::max(0.0, luminance(film.pilotMean(x, y)));
        ++n;
      }
  return std::max(0.1 * sum / std::max(n, 1), 1e-12);
}

// The pixels whose pilots set the scale of every other pixel's pilot weight, one in 8 x 8: their
// own pilots weigh nothing (so no pixel's weight reads its own samples, not even through the
// image's scale), a 1/64 part of the pilots' samples.
bool setsTheScale(int x, int y) { return x % 8 == 0 && y % 8 == 0; }

// The 3x3 box average (clipped at the border), with or without the centre pixel. Without it, a
// pixel with no neighbours (a 1x1 film) gets -1: it has nothing to go by.
std::vector<double> neighbourhoodMean(const std::vector<double>& v, int w, int h, bool withCentre) {
  std::vector<double> out(v.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double sum = 0.0;
      int n = 0;
      for (int yy = std::max(0, y - 1); yy <= std::min(h - 1, y + 1); ++yy)
        for (int xx = std::max(0, x - 1); xx <= std::min(w - 1, x + 1); ++xx) {
          if (!withCentre && xx == x && yy == y) continue;
          sum += v[static_cast<size_t>(yy) * w + xx];
          ++n;
        }
      out[static_cast<size_t>(y) * w + x] = n ? sum / n : -1.0;
    }
  return out;
}

double largestPowerOfTwoAtMost(double v) { return std::exp2(std::floor(std::log2(v))); }
double smallestPowerOfTwoAtLeast(double v) { return std::exp2(std::ceil(std::log2(v))); }

// The counts of a plan: N_i = 2^round(log2(k a r_i)) in [floor, hi], r_i the pixel's need over the
// image's mean need.
struct Counts {
  double k = 1.0, floor = 1.0, hi = 1.0, a = 1.0;
  uint32_t count(double relativeNeed) const {
    const double v = k * a * relativeNeed;
    if (!(v > floor)) return static_cast<uint32_t>(floor);
    return static_cast<uint32_t>(std::clamp(std::exp2(std::round(std::log2(v))), floor, hi));
  }
  uint64_t total(const std::vector<double>& relativeNeed) const {
    uint64_t t = 0;
    for (double r : relativeNeed) t += count(r);
    return t;
  }
};

// k (and, where it must, the floor) bringing the counts' total nearest the budget a x pixels: the
// total only grows with k, so k is bisected between the floor's total and every noisy pixel at hi.
// Where even that leaves it short (a thin glow on a black sky), the floor rises instead: by
// doublings while it stays at most a, then by whole samples up to a (its pixels, the quietest,
// then take counts that are not whole nets). The floor never passes a, so k = 0 never overspends.
Counts assignCounts(const std::vector<double>& relativeNeed, uint32_t mainAverage) {
  constexpr int kBisectionSteps = 60;
  Counts c;
  c.a = mainAverage;
  c.hi = largestPowerOfTwoAtMost(16.0 * c.a);
  c.floor = smallestPowerOfTwoAtLeast(std::max(1.0, c.a / 4.0));
  const uint64_t budget = static_cast<uint64_t>(mainAverage) * relativeNeed.size();
  double minNeed = 0.0;
  for (double r : relativeNeed)
    if (r > 0.0 && (minNeed == 0.0 || r < minNeed)) minNeed = r;
  // Every nonzero need is at hi once k a r >= hi, that is k >= 16 / r (twice that: rounding).
  const double kMax = minNeed > 0.0 ? 64.0 / minNeed : 1.0;
  c.floor = std::min(c.floor, c.a);
  for (c.k = kMax; c.total(relativeNeed) < budget && c.floor < c.a;)
    c.floor = 2.0 * c.floor <= c.a ? 2.0 * c.floor : c.floor + 1.0;
  double below = 0.0, above = kMax;
  c.k = below;
  if (c.total(relativeNeed) >= budget) return c;  // the floor alone spends it
  for (int step = 0; step < kBisectionSteps; ++step) {
    c.k = 0.5 * (below + above);
    (c.total(relativeNeed) < budget ? below : above) = c.k;
  }
  // The nearer of the two totals around the budget.
  c.k = below;
  const uint64_t short_ = c.total(relativeNeed);
  c.k = above;
  const uint64_t over = c.total(relativeNeed);
  if (budget - short_ < over - budget) c.k = below;
  return c;
}

}  // namespace

uint32_t SamplePlan::samplesAt(size_t i, double fraction) const {
  if (fraction >= 1.0) return samples[i];
  return std::max<uint32_t>(1, static_cast<uint32_t>(std::ceil(samples[i] * fraction)));
}

double SamplePlan::pilotWeight(size_t i, double fraction) const {
  return pilotSamples / (pilotSamples + neighbourSamples[i] * std::min(1.0, fraction));
}

uint32_t adaptivePilotSamples(int64_t averageSamples) {
  if (averageSamples < 8) return 0;
  return averageSamples < 16 ? 2 : 4;
}

SamplePlan planSamples(const Film& film, uint32_t mainAverage, NoiseMeasure measure) {
  if (mainAverage < 1 || mainAverage > kMaxPlanAverageSamples)
    throw GlowError("adaptive sampling: a plan's average must be 1 .. " + std::to_string(kMaxPlanAverageSamples) +
                    " samples, got " + std::to_string(mainAverage));
  const int w = film.width(), h = film.height();
  SamplePlan plan;
  plan.width = w;
  plan.height = h;
  plan.pilotSamples = film.pilotSamples(0, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (film.pilotSamples(x, y) != plan.pilotSamples)
        throw GlowError("adaptive sampling: pixel " + std::to_string(x) + "," + std::to_string(y) + " has " +
                        std::to_string(film.pilotSamples(x, y)) + " pilot samples, pixel 0,0 " +
                        std::to_string(plan.pilotSamples) + ": plan once the whole pilot is done");
  if (plan.pilotSamples < 2) throw GlowError("adaptive sampling: a plan needs a pilot of at least 2 samples per pixel");
  const size_t n = static_cast<size_t>(w) * h;
  plan.samples.assign(n, mainAverage);
  plan.neighbourSamples.assign(n, mainAverage);

  // The counts, from every pixel's noise.
  const double eps = blackLevel(film, [](int, int) { return true; });
  std::vector<double> need = neighbourhoodMean(pixelNoise(film, measure, eps), w, h, true);
  double meanNeed = 0.0;
  for (double v : need) meanNeed += v;
  meanNeed /= static_cast<double>(n);
  if (meanNeed > 0.0 && std::isfinite(meanNeed)) {  // else a noiseless pilot: stay uniform
    for (double& v : need) v /= meanNeed;
    const Counts counts = assignCounts(need, mainAverage);
    for (size_t i = 0; i < n; ++i) plan.samples[i] = counts.count(need[i]);
  }

  // The pilot weights' counts N^: each pixel's 8 neighbours' noise, on the scale of the pixels
  // that set it (their black level and mean noise), clamped to the counts' first bounds (not to a
  // risen floor or k, which read every pixel). Nothing of it reads the pixel's own pilot, unless it
  // is one that sets the scale: those weigh nothing.
  const auto scaleSetter = [](int x, int y) { return setsTheScale(x, y); };
  const std::vector<double> noise = pixelNoise(film, measure, blackLevel(film, scaleSetter));
  const std::vector<double> neighbourNeed = neighbourhoodMean(noise, w, h, false);
  double scaleNoise = 0.0;
  int setters = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (setsTheScale(x, y)) {
        scaleNoise += noise[plan.index(x, y)];
        ++setters;
      }
  scaleNoise /= setters;
  const double a = mainAverage, floor = smallestPowerOfTwoAtLeast(std::max(1.0, a / 4.0)),
               hi = largestPowerOfTwoAtMost(16.0 * a);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = plan.index(x, y);
      if (setsTheScale(x, y)) plan.neighbourSamples[i] = std::numeric_limits<double>::infinity();  // weight 0
      else if (neighbourNeed[i] >= 0.0 && scaleNoise > 0.0 && std::isfinite(scaleNoise))
        plan.neighbourSamples[i] = std::clamp(a * neighbourNeed[i] / scaleNoise, floor, hi);
    }
  return plan;
}

}  // namespace glow
