#pragma once
// The film: per-pixel accumulators for the beauty and the denoiser's feature buffers
// (DESIGN.md data flow: Renderer -> Film -> Denoiser / EXR). Sums are kept in double, so the
// mean and the variance of the mean come from sum and sum of squares without drift even after
// very many samples.
//
// Two estimators of a pixel (docs/renderer.md "Adaptive sampling"): the mean of its samples, when
// every pixel takes the same number; and, when the renderer allocates samples in rounds from what
// earlier rounds measured, the weighted mean of its rounds' means. The second stays unbiased
// although a round's sample count depends on the earlier samples: each round's mean is an
// unbiased estimate given the counts (its samples are freshly randomised, independent of the
// earlier ones), and round r weighs w_r, the round's planned average over the frame, fixed before
// it is rendered, not the pixel's count, which depends on the estimates.
//
// Thread safety: a pixel is only ever written by one task at a time (the renderer gives each
// tile to one task), and its samples arrive in sample-index order, so the film is the same
// bit for bit whatever the thread count.
#include <cstdint>
#include <vector>

#include "render/rgb.h"

namespace glow {

// What one camera sample contributes.
struct PixelSample {
  Rgb radiance{0.0};
  // The part of `radiance` the camera sees directly or through mirrors and glass: the glow's and
  // the environment's emission found before the path's first non-specular vertex. The rest is
  // light scattered by a surface; the denoiser filters the two apart.
  Rgb emission{0.0};
  Rgb albedo{0.0};          // first-hit albedo (zero on glow, see MODEL.md section 4)
  Vec3 normal{0.0};         // first-hit world-space normal (zero where nothing was hit)
  double depth = kInfinity; // camera distance to the first hit (+inf where nothing was hit)
  // The same of the first surface, looking through the glow (the surface behind a strand): the
  // guide of the scattered light, which the glow does not occlude (it is optically thin).
  Rgb surfaceAlbedo{0.0};
  Vec3 surfaceNormal{0.0};
  double surfaceDepth = kInfinity;
};

// The resolved film, row-major from the top-left pixel, in the layout the denoiser and the
// image writers take (3 floats per pixel for RGB and XYZ buffers, one otherwise). Finite values
// beyond float's range saturate at its largest value; only depth is ever infinite (no hit).
struct FilmBuffers {
  int width = 0;
  int height = 0;
  std::vector<float> beauty;    // mean radiance, RGB
  std::vector<float> albedo;    // mean first-hit albedo, RGB
  std::vector<float> normal;    // mean first-hit normal, XYZ (not renormalised)
  std::vector<float> depth;     // mean camera distance over the samples that hit; +inf if none
  std::vector<float> variance;  // variance of the mean of the beauty's luminance, s^2 / N
  std::vector<float> emission;  // mean of PixelSample::emission, RGB
  std::vector<float> emissionVariance;   // variance of the mean of its luminance
  std::vector<float> scatteredVariance;  // the same of the beauty minus the emission
  std::vector<float> surfaceAlbedo;  // mean first-surface albedo behind the glow, RGB
  std::vector<float> surfaceNormal;  // mean first-surface normal behind the glow, XYZ
  std::vector<float> surfaceDepth;   // mean first-surface distance behind the glow; +inf if none
  std::vector<uint32_t> sampleCount;
};

// The sums of one pixel's samples in one round (Film::closeRound), as the film recorded them.
struct RoundSums {
  Rgb radiance{0.0};
  Rgb emission{0.0};
  uint32_t count = 0;
};

class Film {
 public:
  // Refuses, before allocating, a film that does not fit the memory budget (core/memory_budget.h).
  Film(int width, int height);

  // What a film of this size costs: its accumulators, and what rendering makes from them (the
  // resolved buffers, the interleaved EXR pixels, the denoiser's planes), per pixel.
  static uint64_t memoryFor(int width, int height);
  // Refuses (GlowError naming the setting) a film that is not positive or exceeds the memory budget.
  static void requireMemoryFor(int width, int height);

  int width() const { return width_; }
  int height() const { return height_; }

  // A sample whose radiance is NaN, infinite or negative is recorded as black and counted as
  // rejected: it would otherwise bias the pixel for ever (an Inf never averages out).
  // With `round`, the sample also counts in that round's sums.
  void addSample(int x, int y, const PixelSample& sample, RoundSums* round = nullptr);
  // Ends one of the pixel's rounds, of weight w (the round's planned average samples per pixel):
  // from now on the pixel's estimate is sum_r w_r m_r / sum_r w_r over its rounds' means (a round
  // of no samples, or of a weight not positive, is refused). A pixel takes either rounds or plain
  // samples.
  void closeRound(int x, int y, const RoundSums& round, double weight);
  uint32_t rounds(int x, int y) const { return pixel(x, y).rounds; }
  // The per-sample variance of the luminance (unbiased, 0 below two samples): what the allocation
  // of the next round reads.
  double sampleVariance(int x, int y) const;

  uint32_t sampleCount(int x, int y) const { return pixel(x, y).count; }
  Rgb mean(int x, int y) const;
  // Variance of the pixel's estimate of the luminance: the unbiased sample variance s^2 divided by
  // N (0 with fewer than two samples); of the rounds' weighted mean, s^2 sum_r (w_r^2 / n_r) / W^2,
  // W = sum_r w_r.
  double varianceOfMean(int x, int y) const;
  double emissionVarianceOfMean(int x, int y) const;
  double scatteredVarianceOfMean(int x, int y) const;
  uint64_t rejectedSamples() const;
  uint64_t totalSamples() const;

  FilmBuffers resolve() const;
  void clear();

 private:
  struct Pixel {
    Vec3 radianceSum{0.0};
    double luminanceSum = 0.0;
    double luminanceSqSum = 0.0;
    Vec3 emissionSum{0.0};
    double emissionLuminanceSum = 0.0, emissionLuminanceSqSum = 0.0;
    double scatteredLuminanceSqSum = 0.0;  // its sum is luminanceSum - emissionLuminanceSum
    Vec3 albedoSum{0.0};
    Vec3 normalSum{0.0};
    double depthSum = 0.0;
    uint32_t depthCount = 0;
    Vec3 surfaceAlbedoSum{0.0};
    Vec3 surfaceNormalSum{0.0};
    double surfaceDepthSum = 0.0;
    uint32_t surfaceDepthCount = 0;
    uint32_t count = 0;
    uint32_t rejected = 0;
    // The round estimator: sums of the rounds' weighted means and of their weights, and of
    // w_r^2 / n_r for its variance.
    Vec3 roundMeanSum{0.0};
    Vec3 emissionRoundMeanSum{0.0};
    double roundWeightSum = 0.0;
    double squaredWeightPerCountSum = 0.0;
    uint32_t rounds = 0;
  };
  // s^2 / N for plain samples; s^2 sum_r (w_r^2 / n_r) / W^2 for rounds.
  static double varianceOfEstimate(double sampleVariance, const Pixel& p);
  const Pixel& pixel(int x, int y) const { return pixels_[static_cast<size_t>(y) * width_ + x]; }
  Pixel& pixel(int x, int y) { return pixels_[static_cast<size_t>(y) * width_ + x]; }

  int width_ = 0;
  int height_ = 0;
  std::vector<Pixel> pixels_;
};

}  // namespace glow
