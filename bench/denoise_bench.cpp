// Time of the built-in denoiser on a 960x540 image with every buffer (docs/denoiser.md):
//   build/bench/denoise_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <vector>

#include "core/math.h"
#include "core/rng.h"
#include "render/denoiser.h"

namespace {

// A frame like the viewport's: background sky in the top third, a floor receding in depth, a
// wall of another albedo and normal, and a glowing diagonal strand crossing floor and sky, with
// the film's light-path split (the strand's light is emission, the surfaces' scattered light).
// Every pixel class, depth slope and noise level the filter distinguishes occurs in it.
struct BenchFrame {
  static constexpr int kWidth = 960, kHeight = 540;
  std::vector<float> beauty, albedo, normal, depth, variance;
  std::vector<uint32_t> sampleCount;
  std::vector<float> emission, emissionVariance, scatteredVariance, surfaceAlbedo, surfaceNormal, surfaceDepth;

  BenchFrame() {
    const size_t pixels = size_t{kWidth} * kHeight;
    for (auto* rgb : {&beauty, &albedo, &normal, &emission, &surfaceAlbedo, &surfaceNormal}) rgb->resize(3 * pixels);
    for (auto* one : {&depth, &variance, &emissionVariance, &scatteredVariance, &surfaceDepth}) one->resize(pixels);
    sampleCount.assign(pixels, 16);
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x) setPixel(x, y);
  }

  // Noise of a 16-sample mean of radiance rgb, per channel (shot-like; none where there is no
  // light, as for the renderer's black sky and the zero emission of surfaces without glow in
  // front), and the variance of its luminance.
  static double noiseSigma(const float rgb[3]) { return 0.1 * std::sqrt(rgb[0] + rgb[1] + rgb[2]); }
  static float luminanceVariance(double sigma) {
    return float(sigma * sigma * (0.2126 * 0.2126 + 0.7152 * 0.7152 + 0.0722 * 0.0722));
  }

  void setPixel(int x, int y) {
    const size_t p = size_t(y) * kWidth + x;
    // The surface (or sky) behind the strand.
    float surface[3] = {0, 0, 0}, a[3] = {0, 0, 0}, n[3] = {0, 0, 0};
    float z = glow::kInfinity;
    if (y > kHeight / 3) {
      const bool wall = x > 2 * kWidth / 3;
      const float base[3] = {wall ? 0.7f : 0.5f, wall ? 0.3f : 0.5f, wall ? 0.2f : 0.45f};
      const double irradiance = 0.3 + 0.6 * std::exp(-glow::sqr((x - 500.0) / 300.0));
      for (int c = 0; c < 3; ++c) a[c] = base[c], surface[c] = float(base[c] * irradiance);
      (wall ? n[0] : n[1]) = -1.0f;
      z = wall ? float(4.0 + 0.002 * y) : float(2.0 + 2000.0 / y);
    }
    // The strand y = 0.4 x + 40 in front of it; its distance from the pixel in pixels.
    const double strandDistance = std::abs(0.4 * x - y + 40.0) / std::sqrt(1.16);
    const double strandWidth = 4.0, strandRadius = strandWidth * std::sqrt(std::log(1e3));
    float glowRgb[3] = {0, 0, 0}, ga[3] = {a[0], a[1], a[2]}, gn[3] = {n[0], n[1], n[2]};
    float gz = z;
    if (strandDistance < strandRadius) {
      const double s = strandDistance / strandRadius;
      ga[0] = ga[1] = ga[2] = 0.0f;
      gn[0] = float(s), gn[1] = 0.0f, gn[2] = float(-std::sqrt(1.0 - s * s));
      gz = float(3.0 - 0.01 * strandRadius * gn[2]);
      const double glowRadiance = 2.0 * std::exp(-glow::sqr(strandDistance / strandWidth));
      glowRgb[0] = float(glowRadiance), glowRgb[1] = float(0.5 * glowRadiance), glowRgb[2] = float(0.2 * glowRadiance);
    }
    glow::Pcg32 rng(glow::hashKey(2024, p));
    auto gaussian = [&rng] {  // Box-Muller
      const double u1 = rng.nextDouble(), u2 = rng.nextDouble();
      return std::sqrt(-2.0 * std::log(1.0 - u1)) * std::cos(2.0 * glow::kPi * u2);
    };
    const double surfaceSigma = noiseSigma(surface), glowSigma = noiseSigma(glowRgb);
    for (int c = 0; c < 3; ++c) {
      emission[3 * p + c] = float(glowRgb[c] + glowSigma * gaussian());
      beauty[3 * p + c] = emission[3 * p + c] + float(surface[c] + surfaceSigma * gaussian());
      albedo[3 * p + c] = ga[c], normal[3 * p + c] = gn[c];
      surfaceAlbedo[3 * p + c] = a[c], surfaceNormal[3 * p + c] = n[c];
    }
    depth[p] = gz, surfaceDepth[p] = z;
    emissionVariance[p] = luminanceVariance(glowSigma);
    scatteredVariance[p] = luminanceVariance(surfaceSigma);
    variance[p] = emissionVariance[p] + scatteredVariance[p];
  }

  glow::DenoiserInput input() const {
    return {kWidth,           kHeight,          beauty,        albedo,        normal,        depth,
            variance,         sampleCount,      emission,      emissionVariance, scatteredVariance,
            surfaceAlbedo,    surfaceNormal,    surfaceDepth};
  }
};

// The fastest repetition next to the median: on a machine shared with other jobs it is the
// better estimate of the time the denoiser needs when it has the cores to itself.
double fastest(const std::vector<double>& times) {
  return *std::min_element(times.begin(), times.end());
}

// One call of glow::denoise, allocating its buffers afresh.
void BM_DenoiseOneShot(benchmark::State& state) {
  const BenchFrame frame;
  for (auto _ : state) benchmark::DoNotOptimize(glow::denoise(frame.input()));
}
BENCHMARK(BM_DenoiseOneShot)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->ComputeStatistics("min", fastest);

// A stream of frames through one glow::Denoiser, as the editor's viewport runs it, on as many
// threads as TBB has (Arg 0) or on one: its CPU time is the work, whatever else the machine runs.
void BM_DenoiseReused(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  std::optional<tbb::global_control> limit;
  if (threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, threads);
  const BenchFrame frame;
  glow::Denoiser denoiser;
  for (auto _ : state) benchmark::DoNotOptimize(denoiser.denoise(frame.input()).rgb.data());
}
BENCHMARK(BM_DenoiseReused)
    ->ArgName("threads")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->ComputeStatistics("min", fastest);

// The same frame without the light-path split: one layer, the whole beauty (what the split costs).
void BM_DenoiseReusedBeautyOnly(benchmark::State& state) {
  const BenchFrame frame;
  glow::DenoiserInput input = frame.input();
  input.emission = input.emissionVariance = input.scatteredVariance = {};
  input.surfaceAlbedo = input.surfaceNormal = input.surfaceDepth = {};
  glow::Denoiser denoiser;
  for (auto _ : state) benchmark::DoNotOptimize(denoiser.denoise(input).rgb.data());
}
BENCHMARK(BM_DenoiseReusedBeautyOnly)->Unit(benchmark::kMillisecond)->UseRealTime()->ComputeStatistics("min", fastest);

}  // namespace

BENCHMARK_MAIN();
