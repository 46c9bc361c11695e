// The built-in denoiser (engine/render/denoiser.h) on synthetic films whose noise-free truth is
// known: every expectation below is computed from that truth, not from the denoiser.
#include "render/denoiser.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <limits>
#include <optional>
#include <thread>
#include <utility>
#include <vector>
#if defined(__x86_64__)
#include <xmmintrin.h>
#endif

#include "core/error.h"
#include "core/math.h"
#include "core/rng.h"
#include "render/denoiser/numerics.h"

namespace glow {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// Rec. 709 luminance weights, as the film's variance is defined.
constexpr double kLuminanceWeight[3] = {0.2126, 0.7152, 0.0722};

// The buffers a DenoiserInput points into.
struct DenoiserBuffers {
  int width = 0, height = 0;
  std::vector<float> beauty, albedo, normal, depth, variance;
  std::vector<uint32_t> sampleCount;

  DenoiserBuffers(int w, int h)
      : width(w),
        height(h),
        beauty(3 * size_t(w) * h),
        albedo(beauty.size()),
        normal(beauty.size()),
        depth(size_t(w) * h, kInf),
        variance(depth.size()),
        sampleCount(depth.size(), 16) {}

  // The light-path split, when a test gives it (DenoiserInput::hasLightPathSplit).
  std::vector<float> emission, emissionVariance, scatteredVariance, surfaceAlbedo, surfaceNormal, surfaceDepth;

  size_t index(int x, int y) const { return size_t(y) * width + x; }
  DenoiserInput input() const {
    return {.width = width, .height = height, .beauty = beauty, .albedo = albedo, .normal = normal,
            .depth = depth, .variance = variance, .sampleCount = sampleCount};
  }
  DenoiserInput inputWithSplit() const {
    DenoiserInput in = input();
    in.emission = emission, in.emissionVariance = emissionVariance, in.scatteredVariance = scatteredVariance;
    in.surfaceAlbedo = surfaceAlbedo, in.surfaceNormal = surfaceNormal, in.surfaceDepth = surfaceDepth;
    return in;
  }
};

double gaussian(Pcg32& rng) {  // Box-Muller; 1 - u keeps the logarithm finite
  const double u1 = rng.nextDouble(), u2 = rng.nextDouble();
  return std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(2.0 * kPi * u2);
}

// `truth` plus independent Gaussian noise of standard deviation sigma(pixel) on each channel,
// with the variance of the luminance that noise implies.
DenoiserBuffers addNoise(const DenoiserBuffers& truth, const std::function<double(size_t)>& sigma, uint64_t seed) {
  DenoiserBuffers noisy = truth;
  double luminanceVariancePerSigma2 = 0.0;
  for (double w : kLuminanceWeight) luminanceVariancePerSigma2 += w * w;
  for (size_t p = 0; p < truth.depth.size(); ++p) {
    Pcg32 rng(hashKey(seed, p));
    const double s = sigma(p);
    for (int c = 0; c < 3; ++c) noisy.beauty[3 * p + c] += float(s * gaussian(rng));
    noisy.variance[p] = float(s * s * luminanceVariancePerSigma2);
  }
  return noisy;
}

double luminanceOf(const std::vector<float>& rgb, size_t p) {
  return kLuminanceWeight[0] * rgb[3 * p] + kLuminanceWeight[1] * rgb[3 * p + 1] +
         kLuminanceWeight[2] * rgb[3 * p + 2];
}

// Root-mean-square difference over the channels of the pixels `select` accepts.
double rmse(const std::vector<float>& a, const std::vector<float>& b,
            const std::function<bool(size_t)>& select) {
  double sum = 0.0;
  size_t count = 0;
  for (size_t p = 0; p < a.size() / 3; ++p) {
    if (!select(p)) continue;
    for (int c = 0; c < 3; ++c) sum += sqr(double(a[3 * p + c]) - b[3 * p + c]);
    count += 3;
  }
  return std::sqrt(sum / count);
}

bool anyPixel(size_t) { return true; }

// ---- Three flat regions (test 1 and 2) ---------------------------------------------------

// A wall facing the camera on the left; on the right a tilted plane above a floor, each with its
// own albedo, normal, depth and light level, all under one smooth shading field.
struct RegionScene {
  static constexpr int kWidth = 192, kHeight = 128, kSplitX = 80, kSplitY = 64;
  DenoiserBuffers truth{kWidth, kHeight};
  std::vector<int> region;  // 0, 1, 2 per pixel

  RegionScene() : region(truth.depth.size()) {
    const float albedo[3][3] = {{0.8f, 0.5f, 0.3f}, {0.2f, 0.4f, 0.7f}, {0.5f, 0.5f, 0.5f}};
    const float normal[3][3] = {{0, 0, -1}, {0.6f, 0, -0.8f}, {0, -0.70710678f, -0.70710678f}};
    const double light[3] = {1.0, 1.6, 0.7};
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const size_t p = truth.index(x, y);
        const int r = x < kSplitX ? 0 : (y < kSplitY ? 1 : 2);
        region[p] = r;
        const double shading =
            light[r] * (1.0 + 0.5 * std::sin(2 * kPi * x / 150.0) * std::cos(2 * kPi * y / 110.0));
        const double tint[3] = {1.0, 0.95, 0.9};
        for (int c = 0; c < 3; ++c) {
          truth.albedo[3 * p + c] = albedo[r][c];
          truth.normal[3 * p + c] = normal[r][c];
          truth.beauty[3 * p + c] = float(albedo[r][c] * shading * tint[c]);
        }
        truth.depth[p] = r == 0 ? 5.0f : (r == 1 ? float(3.0 + 0.01 * x) : float(4.0 - 0.005 * y));
      }
  }

  // Within `radius` pixels (Chebyshev) of a pixel of another region.
  bool nearEdge(size_t p, int radius) const {
    const int x = int(p % kWidth), y = int(p / kWidth);
    for (int dy = -radius; dy <= radius; ++dy)
      for (int dx = -radius; dx <= radius; ++dx) {
        const int xq = x + dx, yq = y + dy;
        if (xq >= 0 && yq >= 0 && xq < kWidth && yq < kHeight &&
            region[truth.index(xq, yq)] != region[p])
          return true;
      }
    return false;
  }

  // A 4-neighbour of pixel (x, y) in another region, if any.
  std::optional<size_t> neighbourAcrossEdge(int x, int y) const {
    const int offsets[4][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
    for (const auto& [dx, dy] : offsets) {
      const int xq = x + dx, yq = y + dy;
      if (xq < 0 || yq < 0 || xq >= kWidth || yq >= kHeight) continue;
      const size_t q = truth.index(xq, yq);
      if (region[q] != region[truth.index(x, y)]) return q;
    }
    return std::nullopt;
  }

  // Shot-noise-like: standard deviation grows with the square root of the signal.
  DenoiserBuffers noisy(uint64_t seed) const {
    return addNoise(
        truth, [&](size_t p) { return 0.25 * std::sqrt(luminanceOf(truth.beauty, p)); }, seed);
  }
};

TEST(Denoiser, ReducesNoise) {
  const RegionScene scene;
  const DenoiserBuffers noisy = scene.noisy(7);
  const DenoisedImage denoised = denoise(noisy.input());
  auto nearEdge = [&](size_t p) { return scene.nearEdge(p, 2); };

  const double noisyError = rmse(noisy.beauty, scene.truth.beauty, anyPixel);
  const double denoisedError = rmse(denoised.rgb, scene.truth.beauty, anyPixel);
  const double noisyEdgeError = rmse(noisy.beauty, scene.truth.beauty, nearEdge);
  const double denoisedEdgeError = rmse(denoised.rgb, scene.truth.beauty, nearEdge);
  RecordProperty("rmse_ratio", std::to_string(noisyError / denoisedError));
  RecordProperty("edge_rmse_ratio", std::to_string(noisyEdgeError / denoisedEdgeError));
  // Measured: 8.4x overall, 6.7x within 2 pixels of an edge.
  EXPECT_GT(noisyError / denoisedError, 5.0) << noisyError << " -> " << denoisedError;
  EXPECT_GT(noisyEdgeError / denoisedEdgeError, 3.0)
      << noisyEdgeError << " -> " << denoisedEdgeError;
}

// Light that crosses an edge shows as a bias along it: the worst, over regions and channels, of
// the mean error of a region's pixels next to another region relative to the mean contrast across
// those edges. Over several noise seeds, because the residual noise of a denoised image is
// correlated along the edge and one seed does not average it out.
double worstEdgeBias(const RegionScene& scene, const DenoiserSettings& settings) {
  constexpr int kSeeds = 8;
  double bias[3][3] = {}, contrast[3][3] = {};
  for (int seed = 0; seed < kSeeds; ++seed) {
    const DenoisedImage denoised = denoise(scene.noisy(100 + seed).input(), settings);
    for (int y = 0; y < RegionScene::kHeight; ++y)
      for (int x = 0; x < RegionScene::kWidth; ++x) {
        const size_t p = scene.truth.index(x, y);
        const std::optional<size_t> across = scene.neighbourAcrossEdge(x, y);
        if (!across) continue;
        for (int c = 0; c < 3; ++c) {
          bias[scene.region[p]][c] += denoised.rgb[3 * p + c] - scene.truth.beauty[3 * p + c];
          contrast[scene.region[p]][c] +=
              std::abs(scene.truth.beauty[3 * *across + c] - scene.truth.beauty[3 * p + c]);
        }
      }
  }
  double worst = 0.0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(bias[r][c]) / contrast[r][c]);
  return worst;
}

TEST(Denoiser, DoesNotBlurRegionEdges) {
  const RegionScene scene;
  const double guided = worstEdgeBias(scene, {});
  RecordProperty("edge_bias_per_contrast", std::to_string(guided));
  EXPECT_LT(guided, 0.1);
  // The measure sees blur: with the normal, albedo and depth weights off it fails.
  const double blind =
      worstEdgeBias(scene, {.sigmaNormal = 0.0f, .sigmaAlbedo = kInf, .sigmaDepth = kInf});
  RecordProperty("edge_bias_per_contrast_without_guides", std::to_string(blind));
  EXPECT_GT(blind, 0.1);
}

TEST(Denoiser, KeepsAConvergedImage) {
  const RegionScene scene;
  DenoiserBuffers converged = scene.truth;
  for (float& v : converged.variance) v = 1e-10f;  // a converged render: almost no variance
  const DenoisedImage denoised = denoise(converged.input());
  double truthPower = 0.0;
  for (float v : scene.truth.beauty) truthPower += double(v) * v;
  const double relativeError = rmse(denoised.rgb, scene.truth.beauty, anyPixel) /
                               std::sqrt(truthPower / scene.truth.beauty.size());
  RecordProperty("relative_rmse", std::to_string(relativeError));
  EXPECT_LT(relativeError, 0.01);
}

// ---- A glowing strand (test 3) -------------------------------------------------------------

// A straight vertical strand of Gaussian cross-section exp(-r^2 / w^2) in front of a black
// background. Pixels within the active region r < R = w sqrt(ln 1e3) (where the profile has
// fallen to 1e-3) are glow pixels, as the film writes them: albedo zero, the normal and depth
// of the level set r = R, a tube seen from the front. Outside, nothing is hit.
struct StrandScene {
  static constexpr int kWidth = 128, kHeight = 96;
  static constexpr double kAxisX = 64.3, kWidthW = 4.0, kPeak = 2.0;
  static constexpr double kPixelSize = 0.01, kAxisDepth = 3.0;  // world units
  const double activeRadius = kWidthW * std::sqrt(std::log(1e3));
  const double colour[3] = {1.0, 0.55, 0.25};
  DenoiserBuffers truth{kWidth, kHeight};

  StrandScene() {
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const size_t p = truth.index(x, y);
        const double r = offset(x);
        const double profile = kPeak * std::exp(-sqr(r / kWidthW));
        for (int c = 0; c < 3; ++c) truth.beauty[3 * p + c] = float(profile * colour[c]);
        if (std::abs(r) >= activeRadius) continue;  // background: depth +inf, normal zero
        const double s = r / activeRadius;
        truth.normal[3 * p + 0] = float(s);
        truth.normal[3 * p + 2] = float(-std::sqrt(1.0 - s * s));
        truth.depth[p] = float(kAxisDepth - kPixelSize * activeRadius * std::sqrt(1.0 - s * s));
      }
  }

  static double offset(int x) { return x + 0.5 - kAxisX; }

  // w from the second moment of the luminance cross-section of each row (for exp(-r^2/w^2)
  // the moment is w^2 / 2) over the active region, averaged over the rows.
  double measuredWidth(const std::vector<float>& rgb) const {
    double sumWidth = 0.0;
    for (int y = 0; y < kHeight; ++y) {
      double moment = 0.0, mass = 0.0;
      for (int x = 0; x < kWidth; ++x) {
        if (std::abs(offset(x)) >= activeRadius) continue;
        const double l = luminanceOf(rgb, truth.index(x, y));
        moment += sqr(offset(x)) * l;
        mass += l;
      }
      sumWidth += std::sqrt(2.0 * moment / mass);
    }
    return sumWidth / kHeight;
  }
};

// 10% of the peak on the axis, falling with the square root of the signal.
DenoiserBuffers noisyStrand(const StrandScene& scene) {
  return addNoise(
      scene.truth,
      [&](size_t p) {
        return 0.1 * std::sqrt(StrandScene::kPeak * luminanceOf(scene.truth.beauty, p));
      },
      11);
}

// The largest error on the background. There the truth is below 1e-3 of the peak; a filter
// that let the strand's light across its edge would put a fair share of the peak there.
double maxBackgroundError(const StrandScene& scene, const DenoisedImage& denoised) {
  double error = 0.0;
  for (size_t p = 0; p < scene.truth.depth.size(); ++p)
    if (!std::isfinite(scene.truth.depth[p]))
      for (int c = 0; c < 3; ++c)
        error = std::max(error,
                         std::abs(double(denoised.rgb[3 * p + c]) - scene.truth.beauty[3 * p + c]));
  return error;
}

TEST(Denoiser, KeepsAGlowingStrandSharp) {
  const StrandScene scene;
  const DenoiserBuffers noisy = noisyStrand(scene);
  const DenoisedImage denoised = denoise(noisy.input());

  const double truthWidth = scene.measuredWidth(scene.truth.beauty);
  ASSERT_NEAR(truthWidth, StrandScene::kWidthW, 0.01 * StrandScene::kWidthW);  // the estimator
  const double denoisedWidth = scene.measuredWidth(denoised.rgb);
  RecordProperty("width_ratio", std::to_string(denoisedWidth / StrandScene::kWidthW));
  EXPECT_NEAR(denoisedWidth, StrandScene::kWidthW, 0.05 * StrandScene::kWidthW);
  // The measure sees blur: with the colour and normal weights off the strand comes out wider.
  const double blindWidth =
      scene.measuredWidth(denoise(noisy.input(), {.sigmaColor = kInf, .sigmaNormal = 0.0f}).rgb);
  RecordProperty("width_ratio_without_colour_and_normal",
                 std::to_string(blindWidth / StrandScene::kWidthW));
  EXPECT_GT(blindWidth, 1.05 * StrandScene::kWidthW);

  auto glow = [&](size_t p) { return std::isfinite(scene.truth.depth[p]); };
  const double noisyError = rmse(noisy.beauty, scene.truth.beauty, glow);
  const double denoisedError = rmse(denoised.rgb, scene.truth.beauty, glow);
  RecordProperty("glow_rmse_ratio", std::to_string(noisyError / denoisedError));
  EXPECT_GT(noisyError / denoisedError, 3.0) << noisyError << " -> " << denoisedError;
  const double backgroundError = maxBackgroundError(scene, denoised);
  RecordProperty("background_error_per_peak", std::to_string(backgroundError / StrandScene::kPeak));
  EXPECT_LT(backgroundError, 2e-3 * StrandScene::kPeak);
}

// The class edge alone keeps the glow off the background: with every feature weight switched
// off, glow and background are each blurred flat, but never into each other.
TEST(Denoiser, NeverMixesGlowWithBackground) {
  const StrandScene scene;
  const DenoiserSettings blind{
      .sigmaColor = kInf, .sigmaNormal = 0.0f, .sigmaAlbedo = kInf, .sigmaDepth = kInf};
  const DenoisedImage denoised = denoise(noisyStrand(scene).input(), blind);
  const double backgroundError = maxBackgroundError(scene, denoised);
  RecordProperty("background_error_per_peak", std::to_string(backgroundError / StrandScene::kPeak));
  EXPECT_LT(backgroundError, 2e-3 * StrandScene::kPeak);
}

// ---- Robustness, determinism, contract (test 4) ----------------------------------------------

// ---- A sub-pixel strand in front of a lit wall: mixed pixels (test 4) -----------------------

// A vertical strand of width w = 0.188 px in front of a shaded wall, as the film resolves it: its
// active region (R = 0.495 px) covers 99% of the column on its axis, whose mean albedo is then 1%
// of the wall's (the uncovered fraction), and whose depth mixes the level set's with the wall's. The wall stays lit and
// visible behind the glow (optically thin): beauty = the strand's emission (the pixel integral of
// its Gaussian profile) + the wall's scattered light. The light-path split holds both parts and
// the wall's own features.
struct MixedPixelScene {
  static constexpr int kWidth = 96, kHeight = 64;
  static constexpr double kAxisX = 48.5, kWidthW = 0.188, kPeak = 20.0;
  const double activeRadius = kWidthW * std::sqrt(std::log(1e3));
  const double colour[3] = {1.0, 0.55, 0.25};
  const float wallAlbedo[3] = {0.8f, 0.6f, 0.4f};
  DenoiserBuffers truth{kWidth, kHeight};
  std::vector<double> coverage;  // of each column by the active region

  MixedPixelScene() : coverage(kWidth) {
    for (auto* rgb : {&truth.emission, &truth.surfaceAlbedo, &truth.surfaceNormal}) rgb->assign(3 * truth.depth.size(), 0.0f);
    for (auto* one : {&truth.emissionVariance, &truth.scatteredVariance, &truth.surfaceDepth}) one->assign(truth.depth.size(), 0.0f);
    for (int x = 0; x < kWidth; ++x) {
      const double lo = std::clamp(kAxisX - activeRadius, double(x), x + 1.0);
      const double hi = std::clamp(kAxisX + activeRadius, double(x), x + 1.0);
      coverage[x] = hi - lo;
    }
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) {
        const size_t p = truth.index(x, y);
        // The pixel integral of kPeak exp(-(u - axis)^2 / w^2) over u in [x, x + 1].
        const double glow = kPeak * 0.5 * std::sqrt(kPi) * kWidthW *
                            (std::erf((x + 1 - kAxisX) / kWidthW) - std::erf((x - kAxisX) / kWidthW));
        const double shading = 1.0 + 0.5 * std::sin(2 * kPi * x / 70.0) * std::cos(2 * kPi * y / 50.0);
        const double c = coverage[x];
        for (int k = 0; k < 3; ++k) {
          truth.emission[3 * p + k] = float(glow * colour[k]);
          truth.beauty[3 * p + k] = float(glow * colour[k] + wallAlbedo[k] * shading);
          truth.surfaceAlbedo[3 * p + k] = wallAlbedo[k];
          truth.albedo[3 * p + k] = float((1.0 - c) * wallAlbedo[k]);
        }
        truth.surfaceNormal[3 * p + 2] = -1.0f;
        truth.normal[3 * p + 2] = -1.0f;  // the level set's normal faces the camera on the axis too
        truth.surfaceDepth[p] = 4.0f;
        truth.depth[p] = float(c * 3.0 + (1.0 - c) * 4.0);
      }
  }

  // Shot-like noise of `scale` times the square root of the signal, split between emission and
  // scattered light in proportion to their luminance (so their variances are share^2 and
  // (1 - share)^2 of the beauty's).
  DenoiserBuffers noisy(double scale, uint64_t seed) const {
    DenoiserBuffers film = addNoise(truth, [&](size_t p) { return scale * std::sqrt(luminanceOf(truth.beauty, p)); }, seed);
    for (size_t p = 0; p < truth.depth.size(); ++p) {
      const double share = luminanceOf(truth.emission, p) / luminanceOf(truth.beauty, p);
      film.emissionVariance[p] = float(share * share * film.variance[p]);
      film.scatteredVariance[p] = float((1.0 - share) * (1.0 - share) * film.variance[p]);
      for (int k = 0; k < 3; ++k)
        film.emission[3 * p + k] = truth.emission[3 * p + k] +
                                   float(share * (film.beauty[3 * p + k] - truth.beauty[3 * p + k]));
    }
    return film;
  }
  // Almost converged: noise of 0.3% of the signal's square root.
  DenoiserBuffers nearlyConverged(uint64_t seed) const { return noisy(3e-3, seed); }
};

TEST(Denoiser, LightPathSplitKeepsANearlyConvergedImageWithMixedPixels) {
  // Issue 5: denoising an already converged image must not raise its error by more than 5%.
  const MixedPixelScene scene;
  const DenoiserBuffers film = scene.nearlyConverged(21);
  const double raw = rmse(film.beauty, scene.truth.beauty, anyPixel);
  const double split = rmse(denoise(film.inputWithSplit()).rgb, scene.truth.beauty, anyPixel);
  const double whole = rmse(denoise(film.input()).rgb, scene.truth.beauty, anyPixel);
  RecordProperty("split_over_raw", std::to_string(split / raw));
  RecordProperty("beauty_only_over_raw", std::to_string(whole / raw));
  EXPECT_LT(split, 1.05 * raw);
  // The scene shows the failure the split avoids: the beauty alone, demodulated by the mixed
  // column's 1% albedo, has its variance inflated 1e4-fold and spread to the neighbours.
  EXPECT_GT(whole, 1.05 * raw);
}

TEST(Denoiser, NeverOutputsNonFiniteValues) {
  const RegionScene scene;
  DenoiserBuffers film = scene.noisy(3);
  // Single pixels deep inside the regions, each corrupt in its own way. A corrupt sample is
  // filled from its neighbours; a corrupt guide (normal, albedo, depth) leaves the pixel's class
  // or features unknown, so only finiteness is expected there.
  struct Corruption {
    int x, y;
    bool sampleOnly;
    std::function<void(size_t)> apply;
  };
  const std::vector<Corruption> corruptions = {
      {20, 20, true, [&](size_t p) { film.beauty[3 * p] = kNaN; }},
      {40, 100, true, [&](size_t p) { film.beauty[3 * p + 1] = kInf; }},
      {120, 30, true, [&](size_t p) { film.beauty[3 * p + 2] = -kInf; }},
      {150, 40, true, [&](size_t p) { film.variance[p] = kNaN; }},
      {130, 100, true, [&](size_t p) { film.variance[p] = kInf; }},
      {100, 110, true, [&](size_t p) { film.sampleCount[p] = 0; }},
      {60, 60, false, [&](size_t p) { film.normal[3 * p] = kNaN; }},
      {170, 90, false, [&](size_t p) { film.albedo[3 * p + 1] = kInf; }},
      {30, 70, false, [&](size_t p) { film.depth[p] = kNaN; }},
  };
  for (const Corruption& corruption : corruptions)
    corruption.apply(film.index(corruption.x, corruption.y));

  const DenoisedImage denoised = denoise(film.input());
  ASSERT_EQ(denoised.width, film.width);
  ASSERT_EQ(denoised.height, film.height);
  ASSERT_EQ(denoised.rgb.size(), film.beauty.size());
  for (size_t i = 0; i < denoised.rgb.size(); ++i)
    ASSERT_TRUE(std::isfinite(denoised.rgb[i])) << "value " << i;
  for (const Corruption& corruption : corruptions) {
    if (!corruption.sampleOnly) continue;
    const size_t p = film.index(corruption.x, corruption.y);
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(denoised.rgb[3 * p + c], scene.truth.beauty[3 * p + c], 0.05)
          << corruption.x << ", " << corruption.y << " channel " << c;
  }
}

// Taps beyond every edge, on images smaller than the filter's reach: a flat image stays flat.
TEST(Denoiser, KeepsAFlatImageOfAnySizeFlat) {
  for (const auto& [width, height] : {std::pair{1, 1}, {7, 3}, {3, 40}, {130, 2}}) {
    DenoiserBuffers film(width, height);
    for (size_t p = 0; p < film.depth.size(); ++p) {
      for (int c = 0; c < 3; ++c) {
        film.beauty[3 * p + c] = 0.3f + 0.2f * c;
        film.albedo[3 * p + c] = 0.5f;
      }
      film.normal[3 * p + 2] = -1.0f;
      film.depth[p] = 2.0f;
      film.variance[p] = 1e-2f;
    }
    const DenoisedImage denoised = denoise(film.input());
    for (size_t i = 0; i < film.beauty.size(); ++i)
      ASSERT_NEAR(denoised.rgb[i], film.beauty[i], 1e-6)
          << width << "x" << height << " value " << i;
  }
}

// The non-finite values of the split's own buffers are missing samples too.
TEST(Denoiser, NeverOutputsNonFiniteValuesFromTheLightPathSplit) {
  const MixedPixelScene scene;
  DenoiserBuffers film = scene.noisy(0.05, 31);
  film.emission[3 * film.index(10, 10)] = kNaN;
  film.emission[3 * film.index(48, 20) + 1] = kInf;
  film.surfaceAlbedo[3 * film.index(30, 30) + 2] = kNaN;
  film.surfaceNormal[3 * film.index(47, 40)] = -kInf;
  film.surfaceDepth[film.index(49, 50)] = kNaN;
  film.emissionVariance[film.index(48, 60)] = -1.0f;
  film.scatteredVariance[film.index(70, 5)] = kNaN;
  const DenoisedImage denoised = denoise(film.inputWithSplit());
  for (size_t i = 0; i < denoised.rgb.size(); ++i) ASSERT_TRUE(std::isfinite(denoised.rgb[i])) << "value " << i;
}

// A film of one sample per pixel has no sample variance (the film reports 0): the denoiser
// estimates it from the neighbourhood, so the first pass of the viewport is denoised too.
TEST(Denoiser, EstimatesTheVarianceOfSingleSamplePixels) {
  const RegionScene scene;
  DenoiserBuffers film = scene.noisy(12);
  for (size_t p = 0; p < film.depth.size(); ++p) film.variance[p] = 0.0f, film.sampleCount[p] = 1;
  const double ratio =
      rmse(film.beauty, scene.truth.beauty, anyPixel) / rmse(denoise(film.input()).rgb, scene.truth.beauty, anyPixel);
  RecordProperty("rmse_ratio", std::to_string(ratio));
  EXPECT_GT(ratio, 3.0);
}

// One film without and one with the light-path split.
std::vector<DenoiserBuffers> threadTestFilms() { return {RegionScene().noisy(5), MixedPixelScene().noisy(0.05, 6)}; }
DenoiserInput inputOf(const DenoiserBuffers& film) { return film.emission.empty() ? film.input() : film.inputWithSplit(); }

TEST(Denoiser, IsBitIdenticalOnAnyThreadCount) {
  for (const DenoiserBuffers& film : threadTestFilms()) {
    auto denoiseOn = [&](int threads) {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
      return denoise(inputOf(film)).rgb;
    };
    const std::vector<float> serial = denoiseOn(1), parallel = denoiseOn(2);
    ASSERT_EQ(serial.size(), parallel.size());
    EXPECT_EQ(std::memcmp(serial.data(), parallel.data(), serial.size() * sizeof(float)), 0);
  }
}

// The film with its variances scaled down to at most FLT_MIN, most of them subnormal: what the
// a-trous levels make of the small variances of an emission layer, where the squared weights of
// far taps meet variances of 1e-23 (the default scene at 48x27 holds such pixels), here in every
// pixel. A subnormal variance counted as zero makes a pixel noise-free, and it is not filtered.
DenoiserBuffers withSubnormalVariances(DenoiserBuffers film) {
  for (std::vector<float>* v : {&film.variance, &film.emissionVariance, &film.scatteredVariance}) {
    const float largest = v->empty() ? 0.0f : *std::max_element(v->begin(), v->end());
    for (float& x : *v) x = largest > 0.0f ? float(double(x) / largest * std::numeric_limits<float>::min()) : x;
  }
  return film;
}

#if defined(__x86_64__)
constexpr unsigned kFlushToZeroAndDenormalsAreZero = 0x8040;  // MXCSR bits 15 and 6
#endif

// The result is a function of the input alone, not of the thread that asks for it nor of the
// floating-point environment that thread or its TBB tasks run in. Embree's rtcCommitScene sets
// flush-to-zero and denormals-are-zero while it builds, and a thread whose first TBB algorithm it
// runs keeps them in its TBB arena for every task after: the main thread of a program that loads
// a scene first, but not a std::thread started later, so the same film was denoised differently
// on the two (render/denoiser/numerics.h, ScopedFloatEnvironment).
TEST(Denoiser, IsBitIdenticalOnAnyThreadWhateverItsFloatEnvironment) {
  for (const DenoiserBuffers& film : threadTestFilms()) {
    const DenoiserBuffers tiny = withSubnormalVariances(film);
    const DenoiserInput input = inputOf(tiny);
    const std::vector<float> onMain = denoise(input).rgb;
    auto expectSame = [&](const std::vector<float>& other, const char* where) {
      ASSERT_EQ(other.size(), onMain.size()) << where;
      size_t differing = 0;
      for (size_t i = 0; i < other.size(); ++i) differing += std::memcmp(&other[i], &onMain[i], sizeof(float)) != 0;
      EXPECT_EQ(differing, 0u) << "values differing from the main thread's, " << where;
    };
    std::vector<float> onThread;
    std::thread([&] { onThread = denoise(input).rgb; }).join();
    expectSame(onThread, "on a std::thread");
#if defined(__x86_64__)
    std::vector<float> arenaMadeUnderFtz;
    std::thread([&] {
      const unsigned mxcsr = _mm_getcsr();
      _mm_setcsr(mxcsr | kFlushToZeroAndDenormalsAreZero);  // as inside rtcCommitScene
      tbb::parallel_for(0, 1, [](int) {});  // the thread's first TBB algorithm: its arena is made
      _mm_setcsr(mxcsr);
      arenaMadeUnderFtz = denoise(input).rgb;
    }).join();
    expectSame(arenaMadeUnderFtz, "on a std::thread whose TBB arena was made under flush-to-zero");
    const unsigned mxcsr = _mm_getcsr();
    _mm_setcsr(mxcsr | kFlushToZeroAndDenormalsAreZero);
    const std::vector<float> callerFlushes = denoise(input).rgb;
    _mm_setcsr(mxcsr);
    expectSame(callerFlushes, "on the main thread with flush-to-zero set");
#endif
  }
}

TEST(Denoiser, ReusedDenoiserMatchesOneShotCalls) {
  const DenoiserBuffers large = RegionScene().noisy(1);
  const DenoiserBuffers small = addNoise(
      StrandScene().truth, [](size_t) { return 0.05; }, 2);
  const DenoiserBuffers split = MixedPixelScene().noisy(0.05, 3);
  Denoiser denoiser;
  for (const DenoiserBuffers* film : {&large, &split, &small, &large, &split}) {
    const std::vector<float> expected = denoise(inputOf(*film)).rgb;
    const DenoisedImage& reused = denoiser.denoise(inputOf(*film));
    ASSERT_EQ(reused.rgb.size(), expected.size());
    EXPECT_EQ(std::memcmp(reused.rgb.data(), expected.data(), expected.size() * sizeof(float)), 0);
  }
}

TEST(Denoiser, RejectsMismatchedBuffersAndSettings) {
  DenoiserBuffers film(8, 4);
  film.depth.pop_back();
  EXPECT_THROW(denoise(film.input()), GlowError);
  const DenoiserBuffers valid(8, 4);
  EXPECT_THROW(denoise(valid.input(), {.iterations = 11}), GlowError);
  EXPECT_THROW(denoise(valid.input(), {.sigmaColor = 0.0f}), GlowError);
  EXPECT_THROW(denoise(valid.input(), {.sigmaNormal = kInf}), GlowError);
  EXPECT_THROW(denoise(valid.input(), {.sigmaAlbedo = kNaN}), GlowError);
  EXPECT_THROW(denoise(valid.input(), {.sigmaDepth = -1.0f}), GlowError);
  EXPECT_NO_THROW(denoise(valid.input(), {.sigmaColor = kInf, .sigmaNormal = 0.0f}));
  // The light-path split: all of it at the right sizes, or none of it.
  DenoiserBuffers split = MixedPixelScene().noisy(0.05, 4);
  EXPECT_NO_THROW(denoise(split.inputWithSplit()));
  split.surfaceDepth.pop_back();
  EXPECT_THROW(denoise(split.inputWithSplit()), GlowError);
  const MixedPixelScene mixed;
  DenoiserInput partial = mixed.truth.inputWithSplit();
  partial.emission = {};
  EXPECT_THROW(denoise(partial), GlowError);
}

TEST(DenoiserNumerics, ExpNegativeMatchesStdExp) {
  for (float x = 0.0f; x < denoiser::kExpCutoff; x += 0.01f)
    ASSERT_NEAR(denoiser::expNegative(x), std::exp(-x), 3e-7 * std::exp(-x)) << x;
  EXPECT_EQ(denoiser::expNegative(denoiser::kExpCutoff), 0.0f);
  EXPECT_EQ(denoiser::expNegative(1e30f), 0.0f);
  EXPECT_EQ(denoiser::expNegative(kInf), 0.0f);
  EXPECT_EQ(denoiser::expNegative(kNaN), 0.0f);
}

TEST(DenoiserNumerics, Bfloat16PairsKeepEightMantissaBits) {
  Pcg32 rng(hashKey(17));
  for (int i = 0; i < 1000; ++i) {
    const float low = float(20.0 * rng.nextSigned()), high = float(20.0 * rng.nextSigned());
    const uint32_t pair = denoiser::packBfloat16Pair(low, high);
    ASSERT_NEAR(denoiser::lowBfloat16(pair), low, std::abs(low) / 256) << low;
    ASSERT_NEAR(denoiser::highBfloat16(pair), high, std::abs(high) / 256) << high;
  }
  EXPECT_EQ(denoiser::lowBfloat16(denoiser::packBfloat16Pair(0.0f, 1.0f)), 0.0f);
  EXPECT_EQ(denoiser::highBfloat16(denoiser::packBfloat16Pair(0.0f, 1.0f)), 1.0f);
}

}  // namespace
}  // namespace glow
