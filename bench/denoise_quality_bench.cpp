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
// Run: build/bench/denoise_quality_bench     (about a minute)
#include <OpenImageIO/imageio.h>
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "default_scene.h"
#include "io/preset.h"
#include "render/camera.h"
#include "render/denoiser.h"
#include "render/glow_scene.h"
#include "render/image_output.h"
#include "render/renderer.h"

namespace glow {
namespace {

constexpr int kWidth = 160, kHeight = 90;

[[noreturn]] void fail(const std::string& message) {
  std::fprintf(stderr, "denoise_quality_bench: %s\n", message.c_str());
  std::exit(1);
}

// An EXR written by glow render, read back as the film buffers (exposure stays applied).
struct Reference {
  FilmBuffers film;
  std::string preset;
};

Reference readReference(int seed) {
  const std::string path =
      std::string(GLOW_TEST_DATA_DIR) + "/default_scene_160x90_4096spp_seed" + std::to_string(seed) + ".exr";
  auto in = OIIO::ImageInput::open(path);
  if (!in) fail("cannot read " + path + ": " + OIIO::geterror());
  const OIIO::ImageSpec spec = in->spec();
  const int n = spec.width * spec.height, nc = spec.nchannels;
  std::vector<float> data(static_cast<size_t>(n) * nc);
  if (!in->read_image(0, 0, 0, nc, OIIO::TypeDesc::FLOAT, data.data())) fail("cannot read the pixels of " + path);
  auto channel = [&](const std::string& name, std::vector<float>& out, int stride, int offset) {
    int c = 0;
    while (c < nc && spec.channelnames[c] != name) ++c;
    if (c == nc) fail(path + " has no channel " + name);
    out.resize(static_cast<size_t>(n) * stride);
    for (int p = 0; p < n; ++p) out[static_cast<size_t>(p) * stride + offset] = data[static_cast<size_t>(p) * nc + c];
  };
  Reference r;
  r.film.width = spec.width;
  r.film.height = spec.height;
  for (int c = 0; c < 3; ++c) {
    channel(std::string(1, "RGB"[c]), r.film.beauty, 3, c);
    channel(std::string("albedo.") + "RGB"[c], r.film.albedo, 3, c);
    channel(std::string("normal.") + "XYZ"[c], r.film.normal, 3, c);
  }
  channel("depth.Z", r.film.depth, 1, 0);
  channel("variance", r.film.variance, 1, 0);
  std::vector<float> count;
  channel("samplecount", count, 1, 0);
  for (float c : count) r.film.sampleCount.push_back(static_cast<uint32_t>(c));
  r.preset = spec.get_string_attribute(kPresetAttribute);
  return r;
}

struct Setup {
  LoadedScene loaded;
  std::shared_ptr<const RenderScene> scene;
  Reference truth, converged;
};

const Setup& setup() {
  static const Setup s = [] {
    Setup out;
    out.loaded = bench::loadDefaultScene(kWidth, kHeight);
    out.truth = readReference(1001);
    out.converged = readReference(1002);
    for (const Reference* r : {&out.truth, &out.converged}) {
      Scene stored = parsePreset(r->preset, "reference", out.loaded.scene.base_dir);
      stored.render.seed = out.loaded.scene.render.seed;
      stored.render.spp = out.loaded.scene.render.spp;
      if (r->film.width != kWidth || r->film.height != kHeight ||
          presetToText(stored) != presetToText(out.loaded.scene))
        fail("the reference renders are not of resources/default.json at 160x90: run scripts/make-denoise-references.sh");
    }
    auto glow = std::make_shared<const GlowField>(makeGlowField(out.loaded.scene, out.loaded.geometry));
    out.scene = buildRenderScene(out.loaded.scene, out.loaded.geometry, glow);
    return out;
  }();
  return s;
}

double rmse(std::span<const float> image, std::span<const float> truth) {
  double sum = 0.0;
  for (size_t i = 0; i < image.size(); ++i) sum += (double(image[i]) - truth[i]) * (double(image[i]) - truth[i]);
  return std::sqrt(sum / static_cast<double>(image.size()));
}

std::vector<float> denoised(const FilmBuffers& f) {
  return denoise(DenoiserInput{f.width, f.height, f.beauty, f.albedo, f.normal, f.depth, f.variance, f.sampleCount}).rgb;
}

// Renders `spp` samples per pixel (denoised or not) per iteration; the counter is the RMSE of
// the last image against the reference, in the EXR's units (exposure applied).
void renderAndMeasure(benchmark::State& state, int spp, bool denoise) {
  const Setup& s = setup();
  const Renderer renderer(s.scene, rendererOptions(s.loaded.scene.render));
  const double exposure = exposureScale(s.loaded.scene.camera);
  double error = 0.0;
  for (auto _ : state) {
    Film film(kWidth, kHeight);
    for (int pass = 0; pass < spp; ++pass) renderer.renderPass(film, 1);
    const FilmBuffers buffers = film.resolve();
    std::vector<float> image = denoise ? denoised(buffers) : buffers.beauty;
    for (float& v : image) v = static_cast<float>(v * exposure);
    error = rmse(image, s.truth.film.beauty);
  }
  state.counters["rmse"] = error;
}

void BM_DefaultScene_Raw16(benchmark::State& state) { renderAndMeasure(state, 16, false); }
void BM_DefaultScene_Denoised16(benchmark::State& state) { renderAndMeasure(state, 16, true); }
void BM_DefaultScene_Raw256(benchmark::State& state) { renderAndMeasure(state, 256, false); }

// The converged render, raw and denoised.
void BM_DefaultScene_Converged(benchmark::State& state) {
  const Setup& s = setup();
  double raw = rmse(s.converged.film.beauty, s.truth.film.beauty), after = 0.0;
  for (auto _ : state) after = rmse(denoised(s.converged.film), s.truth.film.beauty);
  state.counters["rmse_raw"] = raw;
  state.counters["rmse_denoised"] = after;
  state.counters["ratio"] = after / raw;
}

BENCHMARK(BM_DefaultScene_Raw16)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_DefaultScene_Denoised16)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_DefaultScene_Raw256)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_DefaultScene_Converged)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace glow

BENCHMARK_MAIN();
