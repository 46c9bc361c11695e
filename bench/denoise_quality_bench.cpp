// Issue 5's quality measure on the project's default scene (resources/default.json at 160x90),
// as a speed-versus-accuracy trade: each benchmark renders the scene (and denoises it) and
// reports, beside the time, the RMSE against a 4096-spp reference render. The issue asks that
// the denoised 16-spp image be no worse than the raw 256-spp one (a 16x saving), and that
// denoising a converged render (a second 4096-spp render, another seed) not raise its error by
// more than 5%; docs/denoiser.md reports where the built-in denoiser stands.
//
// The two 4096-spp renders are tests/data/default_scene_160x90_4096spp_seed{1001,1002}.exr, made
// by scripts/make-denoise-references.sh with `glow render` (minutes each). Their stored preset must
// be the default scene's; a stale reference stops the benchmark with the command to run.
// Run: build/bench/denoise_quality_bench     (about a minute; also where the 16-spp error is:
// the variance share of the emission, the oracle of a perfect filter per layer, a settings sweep)
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <memory>
#include <string>
#include <span>
#include <vector>

#include "core/error.h"
#include "io/preset.h"
#include "pipeline/scene_glow.h"
#include "render/camera.h"
#include "render/denoiser.h"
#include "render/image_output.h"
#include "render/renderer.h"
#include "support/denoise_references.h"

namespace glow {
namespace {

constexpr int kWidth = test::kReferenceWidth, kHeight = test::kReferenceHeight;

[[noreturn]] void fail(const std::string& message) {
  std::fprintf(stderr, "denoise_quality_bench: %s\n", message.c_str());
  std::exit(1);
}

ExrFilm readReference(int seed) {
  try {
    return readExr(test::denoiseReferencePath(seed));
  } catch (const GlowError& e) {
    fail(std::string(e.what()) + ": run scripts/make-denoise-references.sh");
  }
}

struct Setup {
  LoadedScene loaded;
  std::shared_ptr<const RenderScene> scene;
  ExrFilm truth, converged;
};

const Setup& setup() {
  static const Setup s = [] {
    Setup out;
    out.loaded = test::referenceScene();
    out.truth = readReference(1001);
    out.converged = readReference(1002);
    for (const ExrFilm* r : {&out.truth, &out.converged})
      if (const std::string stale = test::staleReference(*r, out.loaded.scene); !stale.empty()) fail(stale);
    auto glow = std::make_shared<const GlowField>(makeGlowField(out.loaded.scene, out.loaded.geometry));
    out.scene = buildRenderScene(out.loaded.scene, out.loaded.geometry, glow);
    return out;
  }();
  return s;
}

std::vector<float> denoised(const FilmBuffers& f) {
  return denoise(denoiserInput(f)).rgb;
}

FilmBuffers renderDefaultScene(int spp) {
  const Setup& s = setup();
  const Renderer renderer(s.scene, rendererOptions(s.loaded.scene.render));
  Film film(kWidth, kHeight);
  for (int pass = 0; pass < spp; ++pass) renderer.renderPass(film, 1);
  return film.resolve();
}

// In the EXR's units: the camera's exposure applied.
std::vector<float> exposed(std::span<const float> image) {
  const double exposure = exposureScale(setup().loaded.scene.camera);
  std::vector<float> out(image.size());
  for (size_t i = 0; i < image.size(); ++i) out[i] = static_cast<float>(image[i] * exposure);
  return out;
}

double sum(std::span<const float> v) {
  double total = 0.0;
  for (float x : v) total += x;
  return total;
}

// Renders `spp` samples per pixel (denoised or not) per iteration; the counter is the RMSE of
// the last image against the reference, in the EXR's units. Raw images also report which share
// of the summed per-pixel variance is the emission's (the light-path split).
void renderAndMeasure(benchmark::State& state, int spp, bool denoise) {
  double error = 0.0, emissionShare = 0.0;
  for (auto _ : state) {
    const FilmBuffers buffers = renderDefaultScene(spp);
    error = test::rmse(denoise ? exposed(denoised(buffers)) : exposed(buffers.beauty), setup().truth.film.beauty);
    emissionShare = sum(buffers.emissionVariance) / sum(buffers.variance);
  }
  state.counters["rmse"] = error;
  if (!denoise) state.counters["emission_variance_share"] = emissionShare;
}

void BM_DefaultScene_Raw16(benchmark::State& state) { renderAndMeasure(state, 16, false); }
void BM_DefaultScene_Denoised16(benchmark::State& state) { renderAndMeasure(state, 16, true); }
void BM_DefaultScene_Raw256(benchmark::State& state) { renderAndMeasure(state, 256, false); }

// Where the 16-spp error is: the raw image with one part of the light-path split replaced by the
// reference's (what a perfect filter of that part would leave).
void BM_DefaultScene_Oracle16(benchmark::State& state) {
  const FilmBuffers& truth = setup().truth.film;
  double perfectScattered = 0.0, perfectEmission = 0.0;
  for (auto _ : state) {
    const FilmBuffers f = renderDefaultScene(16);
    const std::vector<float> beauty = exposed(f.beauty), emission = exposed(f.emission);
    std::vector<float> withTrueScattered(beauty.size()), withTrueEmission(beauty.size());
    for (size_t i = 0; i < beauty.size(); ++i) {
      withTrueScattered[i] = emission[i] + (truth.beauty[i] - truth.emission[i]);
      withTrueEmission[i] = truth.emission[i] + (beauty[i] - emission[i]);
    }
    perfectScattered = test::rmse(withTrueScattered, truth.beauty);
    perfectEmission = test::rmse(withTrueEmission, truth.beauty);
  }
  state.counters["rmse_perfect_scattered"] = perfectScattered;
  state.counters["rmse_perfect_emission"] = perfectEmission;
}

// The built-in denoiser's best over 48 settings on the 16-spp image: what tuning could buy.
void BM_DefaultScene_SettingsSweep16(benchmark::State& state) {
  double best = std::numeric_limits<double>::infinity();
  DenoiserSettings bestSettings;
  for (auto _ : state) {
    const FilmBuffers f = renderDefaultScene(16);
    for (int iterations : {4, 5, 6})
      for (float sigmaColor : {0.5f, 1.0f, 2.0f, 4.0f})
        for (float sigmaAlbedo : {0.1f, 0.3f})
          for (float sigmaNormal : {32.0f, 128.0f}) {
            const DenoiserSettings settings{.iterations = iterations, .sigmaColor = sigmaColor,
                                            .sigmaNormal = sigmaNormal, .sigmaAlbedo = sigmaAlbedo};
            const double error = test::rmse(exposed(denoise(denoiserInput(f), settings).rgb), setup().truth.film.beauty);
            if (error < best) best = error, bestSettings = settings;
          }
  }
  state.counters["best_rmse"] = best;
  state.counters["best_iterations"] = bestSettings.iterations;
  state.counters["best_sigma_color"] = bestSettings.sigmaColor;
  state.counters["best_sigma_albedo"] = bestSettings.sigmaAlbedo;
  state.counters["best_sigma_normal"] = bestSettings.sigmaNormal;
}

// The converged render, raw and denoised.
void BM_DefaultScene_Converged(benchmark::State& state) {
  const Setup& s = setup();
  double raw = test::rmse(s.converged.film.beauty, s.truth.film.beauty), after = 0.0;
  for (auto _ : state) after = test::rmse(denoised(s.converged.film), s.truth.film.beauty);
  state.counters["rmse_raw"] = raw;
  state.counters["rmse_denoised"] = after;
  state.counters["ratio"] = after / raw;
}

BENCHMARK(BM_DefaultScene_Raw16)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_DefaultScene_Denoised16)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_DefaultScene_Raw256)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_DefaultScene_Converged)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_DefaultScene_Oracle16)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_DefaultScene_SettingsSweep16)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
}  // namespace glow

BENCHMARK_MAIN();
