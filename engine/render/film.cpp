#include "render/film.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"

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

Film::Film(int width, int height) : width_(width), height_(height) {
  if (width <= 0 || height <= 0)
    throw GlowError("film: resolution must be positive, got " + std::to_string(width) + "x" + std::to_string(height));
  pixels_.resize(static_cast<size_t>(width) * height);
}

void Film::addSample(int x, int y, const PixelSample& s) {
  Pixel& p = pixel(x, y);
  Rgb radiance = s.radiance;
  if (!isValidRadiance(radiance)) {
    radiance = Rgb(0.0);
    ++p.rejected;
  }
  const double y_ = luminance(radiance);
  p.radianceSum += radiance;
  p.luminanceSum += y_;
  p.luminanceSqSum += y_ * y_;
  if (isFinite(s.albedo)) p.albedoSum += s.albedo;
  if (isFinite(s.normal)) p.normalSum += s.normal;
  if (std::isfinite(s.depth)) {
    p.depthSum += s.depth;
    ++p.depthCount;
  }
  ++p.count;
}

Rgb Film::mean(int x, int y) const {
  const Pixel& p = pixel(x, y);
  return p.count ? p.radianceSum / static_cast<double>(p.count) : Rgb(0.0);
}

double Film::varianceOfMean(int x, int y) const {
  const Pixel& p = pixel(x, y);
  if (p.count < 2) return 0.0;
  const double n = p.count;
  const double sampleVariance = std::max(0.0, (p.luminanceSqSum - p.luminanceSum * p.luminanceSum / n) / (n - 1.0));
  return sampleVariance / n;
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
  b.sampleCount.resize(n);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      const size_t i = static_cast<size_t>(y) * width_ + x;
      const Pixel& p = pixels_[i];
      const double inv = p.count ? 1.0 / p.count : 0.0;
      for (int c = 0; c < 3; ++c) {
        b.beauty[3 * i + c] = toFloat(p.radianceSum[c] * inv);
        b.albedo[3 * i + c] = toFloat(p.albedoSum[c] * inv);
        b.normal[3 * i + c] = toFloat(p.normalSum[c] * inv);
      }
      b.depth[i] = p.depthCount ? toFloat(p.depthSum / p.depthCount) : INFINITY;
      b.variance[i] = toFloat(varianceOfMean(x, y));
      b.sampleCount[i] = p.count;
    }
  return b;
}

void Film::clear() { std::fill(pixels_.begin(), pixels_.end(), Pixel{}); }

}  // namespace glow
