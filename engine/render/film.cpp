#include "render/film.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "core/memory_budget.h"

namespace glow {

namespace {

bool isValidRadiance(const Rgb& c) {
  return isFinite(c) && c.x >= 0.0 && c.y >= 0.0 && c.z >= 0.0;
}

// The buffers are float: a finite double beyond float's range saturates instead of becoming
// infinite (a variance of 1e60 is absurd, but it must not be an Inf in the EXR).
float toFloat(double v) {
  constexpr double kMax = std::numeric_limits<float>::max();
  return static_cast<float>(std::clamp(v, -kMax, kMax));
}

}  // namespace

uint64_t Film::memoryFor(int width, int height) {
  // Resolved buffers, EXR pixels and denoiser planes: measured with `glow render --denoise` at
  // 1024x1024 and 2048x2048 (docs/testing.md "Resource limits").
  constexpr uint64_t kDerivedBytesPerPixel = 400;
  return bytesFor(static_cast<uint64_t>(width) * static_cast<uint64_t>(height), sizeof(Pixel) + kDerivedBytesPerPixel);
}

void Film::requireMemoryFor(int width, int height) {
  if (width <= 0 || height <= 0)
    throw GlowError("film: resolution must be positive, got " + std::to_string(width) + "x" + std::to_string(height));
  requireMemory(memoryFor(width, height), "a " + std::to_string(width) + "x" + std::to_string(height) +
                                              " film (render.width x render.height, or --resolution)");
}

Film::Film(int width, int height) : width_(width), height_(height) {
  requireMemoryFor(width, height);
  pixels_.resize(static_cast<size_t>(width) * height);
}

void Film::addSample(int x, int y, const PixelSample& s, RoundSums* round) {
  Pixel& p = pixel(x, y);
  Rgb radiance = s.radiance, emission = s.emission;
  if (!isValidRadiance(radiance) || !isValidRadiance(emission)) {
    radiance = emission = Rgb(0.0);
    ++p.rejected;
  }
  const double y_ = luminance(radiance);
  p.radianceSum += radiance;
  p.luminanceSum += y_;
  p.luminanceSqSum += y_ * y_;
  const double e = luminance(emission);
  p.emissionSum += emission;
  p.emissionLuminanceSum += e;
  p.emissionLuminanceSqSum += e * e;
  p.scatteredLuminanceSqSum += (y_ - e) * (y_ - e);
  if (isFinite(s.albedo)) p.albedoSum += s.albedo;
  if (isFinite(s.normal)) p.normalSum += s.normal;
  if (std::isfinite(s.depth)) {
    p.depthSum += s.depth;
    ++p.depthCount;
  }
  if (isFinite(s.surfaceAlbedo)) p.surfaceAlbedoSum += s.surfaceAlbedo;
  if (isFinite(s.surfaceNormal)) p.surfaceNormalSum += s.surfaceNormal;
  if (std::isfinite(s.surfaceDepth)) {
    p.surfaceDepthSum += s.surfaceDepth;
    ++p.surfaceDepthCount;
  }
  ++p.count;
  if (round) {
    round->radiance += radiance;
    round->emission += emission;
    ++round->count;
  }
}

void Film::closeRound(int x, int y, const RoundSums& round, double weight) {
  if (round.count == 0) throw GlowError("film: a round of no samples at pixel " + std::to_string(x) + "," + std::to_string(y));
  if (!(weight > 0.0) || !std::isfinite(weight))
    throw GlowError("film: a round's weight must be positive, got " + std::to_string(weight));
  Pixel& p = pixel(x, y);
  const double n = round.count;
  p.roundMeanSum += weight * (round.radiance / n);
  p.emissionRoundMeanSum += weight * (round.emission / n);
  p.roundWeightSum += weight;
  p.squaredWeightPerCountSum += weight * weight / n;
  ++p.rounds;
}

namespace {
// A pixel's estimate: the mean of its samples, or of its rounds' weighted means once it has more
// than one round (one round is the mean of its samples, and so the same bits).
Vec3 estimate(const Vec3& sum, const Vec3& roundMeanSum, double roundWeightSum, uint32_t count, uint32_t rounds) {
  if (rounds > 1) return roundMeanSum / roundWeightSum;
  return count ? sum / static_cast<double>(count) : Vec3(0.0);
}

// The unbiased sample variance of n values from their sum and sum of squares.
double sampleVarianceFromSums(double sum, double sqSum, uint32_t count) {
  if (count < 2) return 0.0;
  const double n = count;
  return std::max(0.0, (sqSum - sum * sum / n) / (n - 1.0));
}
}  // namespace

Rgb Film::mean(int x, int y) const {
  const Pixel& p = pixel(x, y);
  return estimate(p.radianceSum, p.roundMeanSum, p.roundWeightSum, p.count, p.rounds);
}

// Var(mean of N) = s^2 / N; Var(sum_r w_r m_r / W) = sum_r w_r^2 (s^2 / n_r) / W^2 (the rounds
// are independent given their counts, and share the pixel's per-sample variance s^2).
double Film::varianceOfEstimate(double sampleVariance, const Pixel& p) {
  // One round is the plain mean (and, so, the same bits).
  if (p.rounds > 1) return sampleVariance * p.squaredWeightPerCountSum / (p.roundWeightSum * p.roundWeightSum);
  return p.count ? sampleVariance / p.count : 0.0;
}

double Film::sampleVariance(int x, int y) const {
  const Pixel& p = pixel(x, y);
  return sampleVarianceFromSums(p.luminanceSum, p.luminanceSqSum, p.count);
}

double Film::varianceOfMean(int x, int y) const {
  const Pixel& p = pixel(x, y);
  return varianceOfEstimate(sampleVarianceFromSums(p.luminanceSum, p.luminanceSqSum, p.count), p);
}

double Film::emissionVarianceOfMean(int x, int y) const {
  const Pixel& p = pixel(x, y);
  return varianceOfEstimate(sampleVarianceFromSums(p.emissionLuminanceSum, p.emissionLuminanceSqSum, p.count), p);
}

double Film::scatteredVarianceOfMean(int x, int y) const {
  const Pixel& p = pixel(x, y);
  return varianceOfEstimate(sampleVarianceFromSums(p.luminanceSum - p.emissionLuminanceSum, p.scatteredLuminanceSqSum, p.count), p);
}

uint64_t Film::rejectedSamples() const {
  uint64_t total = 0;
  for (const Pixel& p : pixels_) total += p.rejected;
  return total;
}

uint64_t Film::totalSamples() const {
  uint64_t total = 0;
  for (const Pixel& p : pixels_) total += p.count;
  return total;
}

FilmBuffers Film::resolve() const {
  FilmBuffers b;
  b.width = width_;
  b.height = height_;
  const size_t n = pixels_.size();
  b.beauty.resize(3 * n);
  b.albedo.resize(3 * n);
  b.normal.resize(3 * n);
  b.depth.resize(n);
  b.variance.resize(n);
  b.emission.resize(3 * n);
  b.emissionVariance.resize(n);
  b.scatteredVariance.resize(n);
  b.surfaceAlbedo.resize(3 * n);
  b.surfaceNormal.resize(3 * n);
  b.surfaceDepth.resize(n);
  b.sampleCount.resize(n);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const size_t i = static_cast<size_t>(y) * width_ + x;
      const Pixel& p = pixels_[i];
      const double inv = p.count ? 1.0 / p.count : 0.0;
      // The features are plain means: only the radiance's estimate must be unbiased.
      const Rgb radiance = estimate(p.radianceSum, p.roundMeanSum, p.roundWeightSum, p.count, p.rounds);
      const Rgb emission = estimate(p.emissionSum, p.emissionRoundMeanSum, p.roundWeightSum, p.count, p.rounds);
      for (int c = 0; c < 3; ++c) {
        b.beauty[3 * i + c] = toFloat(radiance[c]);
        b.albedo[3 * i + c] = toFloat(p.albedoSum[c] * inv);
        b.normal[3 * i + c] = toFloat(p.normalSum[c] * inv);
        b.emission[3 * i + c] = toFloat(emission[c]);
        b.surfaceAlbedo[3 * i + c] = toFloat(p.surfaceAlbedoSum[c] * inv);
        b.surfaceNormal[3 * i + c] = toFloat(p.surfaceNormalSum[c] * inv);
      }
      b.depth[i] = p.depthCount ? toFloat(p.depthSum / p.depthCount) : INFINITY;
      b.surfaceDepth[i] = p.surfaceDepthCount ? toFloat(p.surfaceDepthSum / p.surfaceDepthCount) : INFINITY;
      b.variance[i] = toFloat(varianceOfMean(x, y));
      b.emissionVariance[i] = toFloat(emissionVarianceOfMean(x, y));
      b.scatteredVariance[i] = toFloat(scatteredVarianceOfMean(x, y));
      b.sampleCount[i] = p.count;
    }
  return b;
}

void Film::clear() { std::fill(pixels_.begin(), pixels_.end(), Pixel{}); }

}  // namespace glow
