#include "render/film.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "core/error.h"
#include "core/float_environment.h"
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

void Film::Sequence::add(const Rgb& radiance, const Rgb& emission) {
  const double y = luminance(radiance), e = luminance(emission);
  radianceSum += radiance;
  luminanceSum += y;
  luminanceSqSum += y * y;
  emissionSum += emission;
  emissionLuminanceSum += e;
  emissionLuminanceSqSum += e * e;
  scatteredLuminanceSqSum += (y - e) * (y - e);
  ++count;
}

namespace {
// The sample's radiance and emission, or black (and counted) where either is not a valid radiance.
std::pair<Rgb, Rgb> acceptedLight(const PixelSample& s, uint32_t& rejected) {
  if (isValidRadiance(s.radiance) && isValidRadiance(s.emission)) return {s.radiance, s.emission};
  ++rejected;
  return {Rgb(0.0), Rgb(0.0)};
}
}  // namespace

void Film::addFeatures(Pixel& p, const PixelSample& s) {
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
  ++p.features;
}

void Film::addSample(int x, int y, const PixelSample& s) {
  Pixel& p = pixel(x, y);
  const auto [radiance, emission] = acceptedLight(s, p.rejected);
  p.main.add(radiance, emission);
  addFeatures(p, s);
}

void Film::addPilotSample(int x, int y, const PixelSample& s) {
  Pixel& p = pixel(x, y);
  const auto [radiance, emission] = acceptedLight(s, p.rejected);
  p.pilot.add(radiance, emission);
  addFeatures(p, s);
}

void Film::setPilotWeight(int x, int y, double weight) {
  if (!(weight >= 0.0 && weight <= 1.0))
    throw GlowError("film: a pilot weight must be in 0..1, got " + std::to_string(weight) + " at pixel " +
                    std::to_string(x) + "," + std::to_string(y));
  pixel(x, y).pilotWeight = weight;
}

namespace {
// The unbiased sample variance of n values from their sum and sum of squares.
double sampleVarianceFromSums(double sum, double sqSum, uint32_t count) {
  if (count < 2) return 0.0;
  const double n = count;
  return std::max(0.0, (sqSum - sum * sum / n) / (n - 1.0));
}
double luminanceVariance(const auto& q) { return sampleVarianceFromSums(q.luminanceSum, q.luminanceSqSum, q.count); }
double emissionVariance(const auto& q) {
  return sampleVarianceFromSums(q.emissionLuminanceSum, q.emissionLuminanceSqSum, q.count);
}
double scatteredVariance(const auto& q) {
  return sampleVarianceFromSums(q.luminanceSum - q.emissionLuminanceSum, q.scatteredLuminanceSqSum, q.count);
}
}  // namespace

double Film::pilotShare(const Pixel& p) {
  if (p.pilot.count == 0) return 0.0;
  if (p.main.count == 0) return 1.0;
  if (p.pilotWeight >= 0.0) return p.pilotWeight;
  return static_cast<double>(p.pilot.count) / (p.pilot.count + p.main.count);
}

// c m_P + (1 - c) m_M; the main mean alone (the same bits as a plain mean) without a pilot.
Vec3 Film::blend(const Pixel& p, const Vec3& pilotSum, const Vec3& mainSum) {
  const double c = pilotShare(p);
  if (c == 0.0) return p.main.count ? mainSum / static_cast<double>(p.main.count) : Vec3(0.0);
  const Vec3 pilotMean = pilotSum / static_cast<double>(p.pilot.count);
  if (c == 1.0) return pilotMean;
  return c * pilotMean + (1.0 - c) * (mainSum / static_cast<double>(p.main.count));
}

// c^2 s_P^2 / P + (1 - c)^2 s_M^2 / M: the main samples are independent of the pilot (the pilot's
// term takes its count as fixed). One main sample has no variance of its own: the pilot's, of the
// same pixel, stands in for it.
double Film::blendVariance(const Pixel& p, double pilotSampleVariance, double mainSampleVariance) {
  const double c = pilotShare(p);
  double v = 0.0;
  if (c > 0.0) v += c * c * pilotSampleVariance / p.pilot.count;
  if (p.main.count < 2 && p.pilot.count >= 2) mainSampleVariance = pilotSampleVariance;
  if (c < 1.0 && p.main.count) v += (1.0 - c) * (1.0 - c) * mainSampleVariance / p.main.count;
  return v;
}

Rgb Film::mean(int x, int y) const {
  const Pixel& p = pixel(x, y);
  return blend(p, p.pilot.radianceSum, p.main.radianceSum);
}

Rgb Film::pilotMean(int x, int y) const {
  const Sequence& q = pixel(x, y).pilot;
  return q.count ? q.radianceSum / static_cast<double>(q.count) : Rgb(0.0);
}

double Film::sampleVariance(int x, int y) const { return luminanceVariance(pixel(x, y).main); }
double Film::pilotSampleVariance(int x, int y) const { return luminanceVariance(pixel(x, y).pilot); }

double Film::varianceOfMean(int x, int y) const {
  const Pixel& p = pixel(x, y);
  return blendVariance(p, luminanceVariance(p.pilot), luminanceVariance(p.main));
}

double Film::emissionVarianceOfMean(int x, int y) const {
  const Pixel& p = pixel(x, y);
  return blendVariance(p, emissionVariance(p.pilot), emissionVariance(p.main));
}

double Film::scatteredVarianceOfMean(int x, int y) const {
  const Pixel& p = pixel(x, y);
  return blendVariance(p, scatteredVariance(p.pilot), scatteredVariance(p.main));
}

uint64_t Film::rejectedSamples() const {
  uint64_t total = 0;
  for (const Pixel& p : pixels_) total += p.rejected;
  return total;
}

uint64_t Film::totalSamples() const {
  uint64_t total = 0;
  for (const Pixel& p : pixels_) total += p.features;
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
  // Rows in parallel: the buffers are written each viewport pass, and each pixel is its own.
  tbb::parallel_for(tbb::blocked_range<int>(0, height_), [&](const tbb::blocked_range<int>& rows) {
    // IEEE arithmetic on every thread (core/float_environment.h): a worker may have inherited
    // flushed subnormals, and a row's values must not depend on which thread resolved it.
    const ScopedFloatEnvironment environment;
    for (int y = rows.begin(); y < rows.end(); ++y)
      for (int x = 0; x < width_; ++x) {
        const size_t i = static_cast<size_t>(y) * width_ + x;
        const Pixel& p = pixels_[i];
        const double inv = p.features ? 1.0 / p.features : 0.0;
        // The features are plain means of both sequences: only the light's estimate must be unbiased.
        const Rgb radiance = blend(p, p.pilot.radianceSum, p.main.radianceSum);
        const Rgb emission = blend(p, p.pilot.emissionSum, p.main.emissionSum);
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
        b.sampleCount[i] = p.features;
      }
  });
  return b;
}

void Film::clear() {
  tbb::parallel_for(tbb::blocked_range<size_t>(0, pixels_.size(), size_t{1} << 14),
                    [&](const tbb::blocked_range<size_t>& r) {
                      std::fill(pixels_.begin() + r.begin(), pixels_.begin() + r.end(), Pixel{});
                    });
}

}  // namespace glow
