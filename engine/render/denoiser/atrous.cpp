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

// Pixels per run of a row that forEachTapRow visits all taps for before moving on: the run's
// centre values, sums and one tap's neighbours (about 30 planes of 512 bytes) stay in L1.
constexpr int kRunLength = 128;

// Calls tapRow(i, j, neighbourRow, xBegin, xEnd) for each tap (i, j) of the kernel of the given
// size around row y, taps `step` pixels apart: pixel x of the row, for x in [xBegin, xEnd), has
// that tap's neighbour at index neighbourRow + x. Taps outside the image are skipped. Looping
// over taps outside and pixels inside lets the compiler vectorise the row, and the fixed tap
// order makes every pixel's sums the same on any thread count.
template <size_t KernelSize, typename TapRow>
void forEachTapRow(const DenoiserGuide& guide, int y, int step, TapRow&& tapRow) {
  constexpr int radius = static_cast<int>(KernelSize / 2);
  for (int runBegin = 0; runBegin < guide.width; runBegin += kRunLength) {
    const int runEnd = std::min(runBegin + kRunLength, guide.width);
    for (int j = 0; j < static_cast<int>(KernelSize); ++j) {
      const int yq = y + (j - radius) * step;
      if (yq < 0 || yq >= guide.height) continue;
      for (int i = 0; i < static_cast<int>(KernelSize); ++i) {
        const int dx = (i - radius) * step;
        const ptrdiff_t neighbourRow = static_cast<ptrdiff_t>(yq) * guide.width + dx;
        tapRow(i, j, neighbourRow, std::max(runBegin, -dx), std::min(runEnd, guide.width - dx));
      }
    }
  }
}

// SVGF prefilters the variance with a 3x3 Gaussian so that single outliers neither open nor
// close the filter; here only same-class samples take part.
void updateLuminanceGuide(const Illumination& in, const DenoiserGuide& guide, float sigmaColor,
                          LuminanceGuide& out) {
  out.luminance.resize(in.variance.size());
  out.scale.resize(in.variance.size());
  forEachRow(guide.height, [&](int y) {
    const ptrdiff_t row = static_cast<ptrdiff_t>(y) * guide.width;
    std::vector<float> weightSum(guide.width, 0.0f), varianceSum(guide.width, 0.0f);
    forEachTapRow<3>(guide, y, 1, [&](int i, int j, ptrdiff_t neighbourRow, int xBegin, int xEnd) {
      const float h = kGaussian3[i] * kGaussian3[j];
      for (int x = xBegin; x < xEnd; ++x) {
        const ptrdiff_t p = row + x, q = neighbourRow + x;
        const float w = keepIf(guide.pixelClass[q] == guide.pixelClass[p], h * in.sampleWeight[q]);
        weightSum[x] += w;
        varianceSum[x] += w * in.variance[q];
      }
    });
    for (int x = 0; x < guide.width; ++x) {
      const ptrdiff_t p = row + x;
      out.luminance[p] = luminance(in.rgb[0][p], in.rgb[1][p], in.rgb[2][p]);
      // A sampled pixel's weight sum includes its own tap; the max guards the others.
      const float variance = varianceSum[x] / std::max(weightSum[x], kGaussian3[1] * kGaussian3[1]);
      out.scale[p] = in.sampleWeight[p] / (sigmaColor * std::sqrt(variance + kVarianceFloor));
    }
  });
}

// Sums of one row of pixels over the taps visited so far.
struct RowSums {
  explicit RowSums(int width) : weight(width), rgb{weight, weight, weight}, variance(width) {}
  std::vector<float> weight;              // sum h w
  std::array<std::vector<float>, 3> rgb;  // sum h w c
  std::vector<float> variance;            // sum (h w)^2 Var
};

// Adds one tap's contributions to the sums of pixels [xBegin, xEnd) of row `row`; the centre
// pixel of x is row + x, its neighbour neighbourRow + x. See atrous.h for the weight.
__attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
void addTap(const Illumination& in, const LuminanceGuide& luminanceGuide,
            const DenoiserGuide& guide, float h, float depthPerTapDistance, ptrdiff_t row,
            ptrdiff_t neighbourRow, int xBegin, int xEnd, RowSums& sums) {
  const float* r = in.rgb[0].data();
  const float* g = in.rgb[1].data();
  const float* b = in.rgb[2].data();
  const float* variance = in.variance.data();
  const float* sampleWeight = in.sampleWeight.data();
  const float* luminance = luminanceGuide.luminance.data();
  const float* luminanceScale = luminanceGuide.scale.data();
  const int32_t* pixelClass = guide.pixelClass.data();
  const float* depth = guide.depth.data();
  const float* depthScale = guide.depthScale.data();
  std::array<const float*, 6> feature;
  for (size_t k = 0; k < feature.size(); ++k) feature[k] = guide.feature[k].data();
  float* weightSum = sums.weight.data();
  float* rSum = sums.rgb[0].data();
  float* gSum = sums.rgb[1].data();
  float* bSum = sums.rgb[2].data();
  float* varianceSum = sums.variance.data();
  // The sums are written only at x, the inputs only read: no dependence between iterations.
#pragma GCC ivdep
  for (int x = xBegin; x < xEnd; ++x) {
    const ptrdiff_t p = row + x, q = neighbourRow + x;
    float exponent = std::abs(luminance[p] - luminance[q]) * luminanceScale[p] +
                     std::abs(depth[p] - depth[q]) * depthScale[p] * depthPerTapDistance;
    for (const float* f : feature) exponent += (f[p] - f[q]) * (f[p] - f[q]);
    const float w =
        keepIf(pixelClass[p] == pixelClass[q], h * expNegative(exponent) * sampleWeight[q]);
    weightSum[x] += w;
    rSum[x] += w * r[q];
    gSum[x] += w * g[q];
    bSum[x] += w * b[q];
    varianceSum[x] += w * w * variance[q];
  }
}

void filterLevel(const Illumination& in, const LuminanceGuide& luminanceGuide,
                 const DenoiserGuide& guide, int level, Illumination& out) {
  out.resize(in.variance.size());
  const int step = 1 << level;
  forEachRow(guide.height, [&](int y) {
    const ptrdiff_t row = static_cast<ptrdiff_t>(y) * guide.width;
    RowSums sums(guide.width);
    forEachTapRow<5>(
        guide, y, step, [&](int i, int j, ptrdiff_t neighbourRow, int xBegin, int xEnd) {
          // 1 / |p - q| in pixels; the centre tap has no depth difference to scale.
          const float distance = static_cast<float>(step) * std::hypot(i - 2.0f, j - 2.0f);
          const float depthPerTapDistance = distance > 0.0f ? 1.0f / distance : 0.0f;
          addTap(in, luminanceGuide, guide, kB3Spline[i] * kB3Spline[j], depthPerTapDistance, row,
                 neighbourRow, xBegin, xEnd, sums);
        });
    for (int x = 0; x < guide.width; ++x) {
      // Zero weight: no sample of the pixel's class within reach, the pixel stays missing.
      const float weight = sums.weight[x];
      const float inverseWeight = weight > 0.0f ? 1.0f / weight : 0.0f;
      const ptrdiff_t p = row + x;
      for (int c = 0; c < 3; ++c) out.rgb[c][p] = sums.rgb[c][x] * inverseWeight;
      out.variance[p] = sums.variance[x] * inverseWeight * inverseWeight;
      out.sampleWeight[p] = weight > 0.0f ? 1.0f : 0.0f;
    }
  });
}

}  // namespace

void filterLevels(Illumination& illumination, const DenoiserGuide& guide,
                  const DenoiserSettings& settings, AtrousBuffers& buffers) {
  for (int level = 0; level < settings.iterations; ++level) {
    updateLuminanceGuide(illumination, guide, settings.sigmaColor, buffers.luminance);
    filterLevel(illumination, buffers.luminance, guide, level, buffers.filtered);
    std::swap(illumination, buffers.filtered);
  }
}

}  // namespace glow::denoiser
