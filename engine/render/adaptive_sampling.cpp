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
// image's mean need. They read log2(a r_i), taken once (-inf for no need), and log2 k: the
// bisection's steps then cost an addition and a rounding a pixel, not a log2 and an exp2.
struct Counts {
  double logK = 0.0, floor = 1.0, logFloor = 0.0, hi = 1.0;
  void setFloor(double f) {
    floor = f;
    logFloor = std::log2(f);
  }
  uint32_t count(double logNeed) const {
    const double v = logK + logNeed;  // log2(k a r)
    if (!(v > logFloor)) return static_cast<uint32_t>(floor);
    const uint32_t powerOfTwo = 1u << static_cast<int>(std::nearbyint(std::min(v, 31.0)));
    return std::clamp(powerOfTwo, static_cast<uint32_t>(floor), static_cast<uint32_t>(hi));
  }
  uint64_t total(const std::vector<double>& logNeed) const {
    uint64_t t = 0;
    for (double l : logNeed) t += count(l);
    return t;
  }
};

// k (and, where it must, the floor) bringing the counts' total nearest the budget a x pixels: the
// total only grows with k, so log2 k is bisected between every pixel at the floor and every noisy
// pixel at hi. Where even that leaves it short (a thin glow on a black sky), the floor rises
// instead: by doublings while it stays at most a, then by whole samples up to a (its pixels, the
// quietest, then take counts that are not whole nets). The floor never passes a, so every pixel
// at the floor never overspends.
std::vector<uint32_t> assignCounts(const std::vector<double>& relativeNeed, uint32_t mainAverage) {
  constexpr int kBisectionSteps = 48;  // log2 k to 2^-40 of its bracket
  const double a = mainAverage;
  Counts c;
  c.hi = largestPowerOfTwoAtMost(16.0 * a);
  c.setFloor(std::min(smallestPowerOfTwoAtLeast(std::max(1.0, a / 4.0)), a));
  const uint64_t budget = static_cast<uint64_t>(mainAverage) * relativeNeed.size();
  std::vector<double> logNeed(relativeNeed.size());
  double minLog = 0.0, maxLog = 0.0;
  bool any = false;
  for (size_t i = 0; i < relativeNeed.size(); ++i) {
    logNeed[i] = relativeNeed[i] > 0.0 ? std::log2(a * relativeNeed[i]) : -std::numeric_limits<double>::infinity();
    if (relativeNeed[i] > 0.0) {
      minLog = any ? std::min(minLog, logNeed[i]) : logNeed[i];
      maxLog = any ? std::max(maxLog, logNeed[i]) : logNeed[i];
      any = true;
    }
  }
  // Every nonzero need is at hi once log2(k a r) >= log2(hi) + 1/2, and every one at the floor
  // once it is below log2(floor) - 1/2 (with a sample of margin each way).
  const double above = std::log2(c.hi) + 1.5 - minLog;
  for (c.logK = above; c.total(logNeed) < budget && c.floor < a;)
    c.setFloor(2.0 * c.floor <= a ? 2.0 * c.floor : c.floor + 1.0);
  double lo = c.logFloor - 1.5 - maxLog, hi = above;
  c.logK = lo;
  if (any && c.total(logNeed) < budget) {  // else the floor alone spends it
    for (int step = 0; step < kBisectionSteps; ++step) {
      c.logK = 0.5 * (lo + hi);
      (c.total(logNeed) < budget ? lo : hi) = c.logK;
    }
    // The nearer of the two totals around the budget.
    c.logK = lo;
    const uint64_t short_ = c.total(logNeed);
    c.logK = hi;
    const uint64_t over = c.total(logNeed);
    if (budget - short_ < over - budget) c.logK = lo;
  }
  std::vector<uint32_t> counts(logNeed.size());
  for (size_t i = 0; i < logNeed.size(); ++i) counts[i] = c.count(logNeed[i]);
  return counts;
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
  plan.mainAverage = mainAverage;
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
    plan.samples = assignCounts(need, mainAverage);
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
