#pragma once
// The film: per-pixel accumulators for the beauty and the denoiser's feature buffers
// (DESIGN.md data flow: Renderer -> Film -> Denoiser / EXR). Sums are kept in double, so the
// mean and the variance of the mean come from sum and sum of squares without drift even after
// very many samples.
//
// Two sequences of samples per pixel (docs/renderer.md "Adaptive sampling"): the main one, the
// only one a uniform render draws, whose estimate is the mean of its samples; and, in an adaptive
// render, a short pilot drawn from a scramble of its own, which measured the noise that chose the
// main sequence's count. The estimate is then c m_pilot + (1 - c) m_main with the pilot weight c
// set by the renderer from what the pilot's count and the plan say (render/adaptive_sampling.h),
// never from the pixel's own samples: each mean is unbiased given the counts, and so is the blend.
//
// Thread safety: a pixel is only ever written by one task at a time (the renderer gives each
// tile to one task), and its samples arrive in sample-index order, so the film is the same
// bit for bit whatever the thread count.
#include <cstdint>
#include <vector>

#include "core/huge_page_allocator.h"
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
// A buffer is written whole each time the film is resolved (after every viewport pass), so it
// lives in huge pages like the film's pixels, whose 4 KB pages' faults cost microseconds each
// on a virtual machine (render_bench BM_FilmSizedBuffer_*, BM_Film_Resolve: docs/renderer.md).
template <class T>
using FilmPlane = std::vector<T, HugePageAllocator<T>>;

struct FilmBuffers {
  int width = 0;
  int height = 0;
  FilmPlane<float> beauty;    // the estimate of the radiance (Film::mean), RGB
  FilmPlane<float> albedo;    // mean first-hit albedo, RGB
  FilmPlane<float> normal;    // mean first-hit normal, XYZ (not renormalised)
  FilmPlane<float> depth;     // mean camera distance over the samples that hit; +inf if none
  FilmPlane<float> variance;  // variance of the estimate of the luminance (Film::varianceOfMean)
  FilmPlane<float> emission;  // the estimate of PixelSample::emission, RGB
  FilmPlane<float> emissionVariance;   // variance of the mean of its luminance
  FilmPlane<float> scatteredVariance;  // the same of the beauty minus the emission
  FilmPlane<float> surfaceAlbedo;  // mean first-surface albedo behind the glow, RGB
  FilmPlane<float> surfaceNormal;  // mean first-surface normal behind the glow, XYZ
  FilmPlane<float> surfaceDepth;   // mean first-surface distance behind the glow; +inf if none
  FilmPlane<uint32_t> sampleCount;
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
  // addSample adds to the main sequence, addPilotSample to the pilot; the feature buffers
  // (albedo, normal, depth) take both.
  void addSample(int x, int y, const PixelSample& sample);
  void addPilotSample(int x, int y, const PixelSample& sample);
  // The pilot's weight c in the estimate, 0..1 (refused otherwise). Unset, the estimate pools
  // the two sequences' samples alike, c = P / (P + M).
  void setPilotWeight(int x, int y, double weight);
  uint32_t mainSamples(int x, int y) const { return pixel(x, y).main.count; }
  uint32_t pilotSamples(int x, int y) const { return pixel(x, y).pilot.count; }
  // The per-sample variance of the luminance (unbiased, 0 below two samples) of the main
  // sequence, and of the pilot: what the plan of an adaptive render reads.
  double sampleVariance(int x, int y) const;
  double pilotSampleVariance(int x, int y) const;

  uint32_t sampleCount(int x, int y) const { return pixel(x, y).main.count + pixel(x, y).pilot.count; }
  Rgb mean(int x, int y) const;
  Rgb pilotMean(int x, int y) const;  // black without a pilot
  // Variance of the pixel's estimate of the luminance: s^2 / M for the main sequence alone (s^2 its
  // unbiased sample variance, 0 with fewer than two samples); with a pilot,
  // c^2 s_P^2 / P + (1 - c)^2 s_M^2 / M (the main samples are independent of the pilot; with one
  // main sample, s_P^2 stands for s_M^2).
  double varianceOfMean(int x, int y) const;
  double emissionVarianceOfMean(int x, int y) const;
  double scatteredVarianceOfMean(int x, int y) const;
  uint64_t rejectedSamples() const;
  uint64_t totalSamples() const;

  FilmBuffers resolve() const;
  void clear();

 private:
  // The sums of one sequence's estimate.
  struct Sequence {
    Vec3 radianceSum{0.0};
    double luminanceSum = 0.0;
    double luminanceSqSum = 0.0;
    Vec3 emissionSum{0.0};
    double emissionLuminanceSum = 0.0, emissionLuminanceSqSum = 0.0;
    double scatteredLuminanceSqSum = 0.0;  // its sum is luminanceSum - emissionLuminanceSum
    uint32_t count = 0;
    void add(const Rgb& radiance, const Rgb& emission);
  };
  struct Pixel {
    Sequence main, pilot;
    double pilotWeight = -1.0;  // < 0: unset (the samples pooled)
    Vec3 albedoSum{0.0};
    Vec3 normalSum{0.0};
    double depthSum = 0.0;
    uint32_t depthCount = 0;
    Vec3 surfaceAlbedoSum{0.0};
    Vec3 surfaceNormalSum{0.0};
    double surfaceDepthSum = 0.0;
    uint32_t surfaceDepthCount = 0;
    uint32_t features = 0;  // samples in the feature sums: both sequences'
    uint32_t rejected = 0;
  };
  // The pilot's weight c of a pixel (0 without a pilot, 1 without main samples).
  static double pilotShare(const Pixel& p);
  // The blend of the two sequences' means of one quantity, and of their variances of the mean.
  static Vec3 blend(const Pixel& p, const Vec3& pilotSum, const Vec3& mainSum);
  static double blendVariance(const Pixel& p, double pilotSampleVariance, double mainSampleVariance);
  void addFeatures(Pixel& p, const PixelSample& s);
  const Pixel& pixel(int x, int y) const { return pixels_[static_cast<size_t>(y) * width_ + x]; }
  Pixel& pixel(int x, int y) { return pixels_[static_cast<size_t>(y) * width_ + x]; }

  int width_ = 0;
  int height_ = 0;
  std::vector<Pixel, HugePageAllocator<Pixel>> pixels_;
};

}  // namespace glow
