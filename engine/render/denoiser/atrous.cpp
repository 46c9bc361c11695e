#include "render/denoiser/atrous.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <utility>

#include "render/denoiser/numerics.h"
#include "render/denoiser/parallel_rows.h"

namespace glow::denoiser {
namespace {

// The B3-spline scaling function of the a-trous transform (Dammertz et al. 2010), per axis.
constexpr std::array<float, 5> kB3Spline = {1.0f / 16, 1.0f / 4, 3.0f / 8, 1.0f / 4, 1.0f / 16};
// The 3x3 Gaussian SVGF prefilters the variance with, per axis.
constexpr std::array<float, 3> kGaussian3 = {1.0f / 4, 1.0f / 2, 1.0f / 4};

// Added to the prefiltered variance so that a noise-free pixel keeps a finite luminance scale.
constexpr float kVarianceFloor = 1e-10f;

// Where the taps of a separable kernel, `step` pixels apart, fall around the pixels of row y.
// Rows outside the image are clamped into it and weighted 0: the row loops have no cases.
template <size_t KernelSize>
struct TapRows {
  TapRows(const DenoiserGuide& guide, int y, int step, const std::array<float, KernelSize>& h) {
    constexpr int radius = static_cast<int>(KernelSize / 2);
    for (size_t j = 0; j < KernelSize; ++j) {
      const int yq = y + (static_cast<int>(j) - radius) * step;
      start[j] = static_cast<ptrdiff_t>(std::clamp(yq, 0, guide.height - 1)) * guide.width;
      weight[j] = yq >= 0 && yq < guide.height ? h[j] : 0.0f;
    }
  }
  std::array<ptrdiff_t, KernelSize> start;  // index of the tap row's first pixel
  std::array<float, KernelSize> weight;     // the kernel's weight for the row, 0 outside
};

// 1 where column x + dx of a tap lies in the image, else 0 (see Plane for what such a tap reads).
inline float insideRow(int x, int dx, int width) {
  return keepIf(static_cast<unsigned>(x + dx) < static_cast<unsigned>(width), 1.0f);
}

size_t runsPerRow(int width) { return (static_cast<size_t>(width) + kNoiseFreeRunLength - 1) / kNoiseFreeRunLength; }

// Pixels [begin, end) of row y of updateLevelGuide. SVGF prefilters the variance with a 3x3
// Gaussian so that single outliers neither open nor close the filter; here only same-class
// samples take part. Returns whether some pixel of the run is not noise-free.
GLOW_DENOISER_HOT_LOOP
bool updateLevelGuidePixels(const Illumination& in, const DenoiserGuide& guide, float sigmaColor,
                            const TapRows<3>& rows, int y, int begin, int end, LevelGuide& out) {
  const int width = guide.width;  // a local: the stores below might alias guide.width
  const ptrdiff_t row = static_cast<ptrdiff_t>(y) * width;
  GLOW_INDEPENDENT_ITERATIONS  // each pixel writes only its own outputs and reads only inputs
  for (int x = begin; x < end; ++x) {
    const ptrdiff_t p = row + x;
    float weightSum = 0.0f, varianceSum = 0.0f;
#pragma GCC unroll 3
    for (size_t j = 0; j < 3; ++j)
#pragma GCC unroll 3
      for (int i = 0; i < 3; ++i) {
        const ptrdiff_t q = rows.start[j] + x + (i - 1);
        const float h = rows.weight[j] * kGaussian3[i] * insideRow(x, i - 1, width);
        const float w = keepIf(guide.pixelClass[p] == in.sampleClass[q], h);
        weightSum += w;
        varianceSum += w * in.variance[q];
      }
    // A sampled pixel's weight sum includes its own tap; the max guards the others.
    out.luminanceScale[p] = varianceSum / std::max(weightSum, kGaussian3[1] * kGaussian3[1]);
    out.luminance[p] = luminance(in.rgb[0][p], in.rgb[1][p], in.rgb[2][p]);
  }
  // From variance to scale in a loop of its own: std::sqrt may set errno, a branch that would
  // keep the loop above from vectorising. Here too which pixels are noise-free.
  bool needsFiltering = false;
  for (ptrdiff_t p = row + begin; p < row + end; ++p) {
    const bool hasSample = in.sampleClass[p] != kNoSample;
    out.noiseFree[p] = hasSample && out.luminanceScale[p] == 0.0f;
    needsFiltering |= !out.noiseFree[p];
    const float standardDeviation = std::sqrt(out.luminanceScale[p] + kVarianceFloor);
    out.luminanceScale[p] = keepIf(hasSample, 1.0f / (sigmaColor * standardDeviation));
  }
  return needsFiltering;
}

// Whether run r of row y and the runs around it were all noise-free at the previous level: then
// they were copied unchanged, the run's 3x3 windows read the same values as then, and its guide
// still holds (the run is noise-free again).
bool settledSincePreviousLevel(const LevelGuide& level, int height, size_t runs, int y, size_t r) {
  for (int yq = std::max(0, y - 1); yq <= std::min(height - 1, y + 1); ++yq)
    for (size_t rq = r > 0 ? r - 1 : 0; rq <= std::min(runs - 1, r + 1); ++rq)
      if (level.runNeededFiltering[static_cast<size_t>(yq) * runs + rq]) return false;
  return true;
}

void updateLevelGuide(const Illumination& in, const DenoiserGuide& guide, float sigmaColor,
                      bool firstLevel, LevelGuide& out) {
  const size_t pixels = in.variance.size(), runs = runsPerRow(guide.width);
  out.luminance.resize(pixels);
  out.luminanceScale.resize(pixels);
  out.noiseFree.resize(pixels);
  const size_t flags = static_cast<size_t>(guide.height) * runs;
  std::swap(out.runNeedsFiltering, out.runNeededFiltering);
  out.runNeedsFiltering.resize(flags);
  if (firstLevel) out.runNeededFiltering.assign(flags, 1);  // nothing is settled yet
  forEachRow(guide.height, [&](int y) {
    const TapRows<3> rows(guide, y, 1, kGaussian3);
    for (size_t r = 0; r < runs; ++r) {
      uint8_t& needsFiltering = out.runNeedsFiltering[static_cast<size_t>(y) * runs + r];
      if (settledSincePreviousLevel(out, guide.height, runs, y, r)) {
        needsFiltering = 0;
        continue;
      }
      const int begin = static_cast<int>(r) * kNoiseFreeRunLength;
      const int end = std::min(guide.width, begin + kNoiseFreeRunLength);
      needsFiltering = updateLevelGuidePixels(in, guide, sigmaColor, rows, y, begin, end, out);
    }
  });
}

void copyPixels(const Illumination& in, ptrdiff_t begin, ptrdiff_t end, Illumination& out) {
  for (ptrdiff_t p = begin; p < end; ++p) {
    for (int c = 0; c < 3; ++c) out.rgb[c][p] = in.rgb[c][p];
    out.variance[p] = in.variance[p];
    out.sampleClass[p] = in.sampleClass[p];
  }
}

GLOW_DENOISER_HOT_LOOP  // on the first declaration too, as Clang requires
void filterPixels(const Illumination& in, const LevelGuide& level, const DenoiserGuide& guide,
                  const TapRows<5>& rows, const std::array<std::array<float, 5>, 5>& inverseDistance,
                  int step, int y, int begin, int end, Illumination& out);

// One row of filterLevel: the sums of atrous.h over the 25 taps of each pixel, run by run.
// Most of the denoiser's running time is spent in filterPixels.
void filterLevelRow(const Illumination& in, const LevelGuide& level, const DenoiserGuide& guide,
                    int step, int y, Illumination& out) {
  const TapRows<5> rows(guide, y, step, kB3Spline);
  // 1 / |p - q| in pixels per tap; the centre tap has no depth difference to scale.
  std::array<std::array<float, 5>, 5> inverseDistance;
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) {
      const float distance = static_cast<float>(step) * std::hypot(i - 2.0f, j - 2.0f);
      inverseDistance[j][i] = distance > 0.0f ? 1.0f / distance : 0.0f;
    }
  const int width = guide.width;  // a local: the stores below might alias guide.width
  const ptrdiff_t row = static_cast<ptrdiff_t>(y) * width;
  const size_t runs = runsPerRow(width);
  for (size_t run = 0; run < runs; ++run) {
    const int begin = static_cast<int>(run) * kNoiseFreeRunLength;
    const int end = std::min(width, begin + kNoiseFreeRunLength);
    const size_t flag = static_cast<size_t>(y) * runs + run;
    if (!level.runNeedsFiltering[flag]) {
      // Noise-free at the level before too: it was copied then, both buffers hold it already.
      if (level.runNeededFiltering[flag]) copyPixels(in, row + begin, row + end, out);
      continue;
    }
    filterPixels(in, level, guide, rows, inverseDistance, step, y, begin, end, out);
    // The noise-free pixels of a run that needed filtering keep their values too.
    for (ptrdiff_t p = row + begin; p < row + end; ++p)
      if (level.noiseFree[p]) copyPixels(in, p, p + 1, out);
  }
}

// The taps of pixels [begin, end) of row y: the sums of atrous.h.
GLOW_DENOISER_HOT_LOOP
void filterPixels(const Illumination& in, const LevelGuide& level, const DenoiserGuide& guide,
                  const TapRows<5>& rows, const std::array<std::array<float, 5>, 5>& inverseDistance,
                  int step, int y, int begin, int end, Illumination& out) {
  const int width = guide.width;  // a local: the stores below might alias guide.width
  const ptrdiff_t row = static_cast<ptrdiff_t>(y) * width;
  GLOW_INDEPENDENT_ITERATIONS  // each pixel writes only its own outputs and reads only inputs
  for (int x = begin; x < end; ++x) {
    const ptrdiff_t p = row + x;
    float weightSum = 0.0f, rSum = 0.0f, gSum = 0.0f, bSum = 0.0f, varianceSum = 0.0f;
#pragma GCC unroll 5
    for (size_t j = 0; j < 5; ++j)
#pragma GCC unroll 5
      for (int i = 0; i < 5; ++i) {
        const int dx = (i - 2) * step;
        const ptrdiff_t q = rows.start[j] + x + dx;
        float exponent =
            std::abs(level.luminance[p] - level.luminance[q]) * level.luminanceScale[p] +
            std::abs(guide.depth[p] - guide.depth[q]) * guide.depthScale[p] * inverseDistance[j][i];
#pragma GCC unroll 3
        for (const Plane<uint32_t>& pair : guide.featurePairs) {
          const float low = lowBfloat16(pair[p]) - lowBfloat16(pair[q]);
          const float high = highBfloat16(pair[p]) - highBfloat16(pair[q]);
          exponent += low * low + high * high;
        }
        const float h = rows.weight[j] * kB3Spline[i] * insideRow(x, dx, width);
        const float w = keepIf(guide.pixelClass[p] == in.sampleClass[q], h * expNegative(exponent));
        weightSum += w;
        rSum += w * in.rgb[0][q];
        gSum += w * in.rgb[1][q];
        bSum += w * in.rgb[2][q];
        varianceSum += w * w * in.variance[q];
      }
    // Zero weight: no sample of the pixel's class within reach, the pixel stays missing.
    const bool hasWeight = weightSum > 0.0f;
    const float inverseWeight = keepIf(hasWeight, 1.0f / weightSum);
    out.rgb[0][p] = rSum * inverseWeight;
    out.rgb[1][p] = gSum * inverseWeight;
    out.rgb[2][p] = bSum * inverseWeight;
    out.variance[p] = varianceSum * inverseWeight * inverseWeight;
    const int32_t pixelClass = guide.pixelClass[p];  // loaded before the select: no branch
    out.sampleClass[p] = hasWeight ? pixelClass : kNoSample;
  }
}

void filterLevel(const Illumination& in, const LevelGuide& level, const DenoiserGuide& guide,
                 int levelIndex, Illumination& out) {
  out.resize(in.variance.size());
  const int step = 1 << levelIndex;
  forEachRowInStrides(guide.height, step,
                      [&](int y) { filterLevelRow(in, level, guide, step, y, out); });
}

}  // namespace

void filterLevels(Illumination& illumination, const DenoiserGuide& guide,
                  const DenoiserSettings& settings, AtrousBuffers& buffers) {
  for (int level = 0; level < settings.iterations; ++level) {
    updateLevelGuide(illumination, guide, settings.sigmaColor, level == 0, buffers.levelGuide);
    filterLevel(illumination, buffers.levelGuide, guide, level, buffers.filtered);
    std::swap(illumination, buffers.filtered);
  }
}

}  // namespace glow::denoiser
