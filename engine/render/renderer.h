#pragma once
// Progressive rendering (DESIGN.md "Threading"): each pass adds N samples per pixel to a Film,
// tile-parallel on TBB. A pass checks a cancel token before every tile, so the editor can abandon
// it as soon as the scene's generation counter moves on. Sample values are keyed by
// (seed, pixel, sample index, dimension) and every pixel's samples are added in index order by
// one task, so the film is identical bit for bit on any number of threads.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>

#include "render/adaptive_sampling.h"
#include "render/film.h"
#include "render/path_tracer.h"
#include "render/render_scene.h"
#include "render/sampler.h"
#include "scene/render_settings.h"

namespace glow {

struct RendererOptions {
  IntegratorSettings integrator;
  SamplerKind sampler = SamplerKind::Sobol;
  uint64_t seed = 0;
  // Whole-frame final renders and the viewport sample adaptively (render/adaptive_sampling.h);
  // renderPass and renderPassTo always sample uniformly.
  bool adaptive = false;
  int tileSize = 16;
  bool operator==(const RendererOptions&) const = default;
};

// The options the preset's render settings ask for (max_depth, seed, adaptive).
RendererOptions rendererOptions(const RenderSettings& settings);

// Checked before every tile. Cancelled once *generation differs from expected (the editor's
// edits), once *interrupt is non-zero (a signal, core/interrupt.h), or once the deadline has
// passed (`glow render --time`, honoured within a tile rather than a whole pass). A default token
// never cancels.
struct CancelToken {
  const std::atomic<uint64_t>* generation = nullptr;
  uint64_t expected = 0;
  const std::atomic<int>* interrupt = nullptr;
  std::optional<std::chrono::steady_clock::time_point> deadline = std::nullopt;
  bool cancelled() const {
    return (generation && generation->load(std::memory_order_relaxed) != expected) ||
           (interrupt && interrupt->load(std::memory_order_relaxed) != 0) ||
           (deadline && std::chrono::steady_clock::now() >= *deadline);
  }
};

// Pixel bounds [x0, x1) x [y0, y1) of the image (pbrt-v4's --pixelbounds): a tile of a frame
// that several processes render apart and `glow merge` puts together.
struct PixelBounds {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  bool operator==(const PixelBounds&) const = default;
};

struct PassResult {
  bool completed = true;      // false: cancelled, some tiles did not get this pass's samples
  uint64_t samples = 0;       // camera samples traced in this pass
  uint64_t rays = 0;          // surface rays of those samples: camera, bounce and shadow rays
};

class Renderer {
 public:
  Renderer(std::shared_ptr<const RenderScene> scene, RendererOptions options);

  // Adds samplesPerPixel samples to every pixel of `film` (which must match the scene's
  // resolution), continuing each pixel's sample sequence where it stopped.
  PassResult renderPass(Film& film, int samplesPerPixel, const CancelToken& cancel = {}) const;
  // The same for the pixels inside `bounds` only: `film` is the size of the bounds and its pixel
  // (x, y) is the image's pixel (bounds.x0 + x, bounds.y0 + y). A pixel's samples depend on its
  // image position alone, so tiles rendered apart equal the whole frame bit for bit.
  PassResult renderPass(Film& film, const PixelBounds& bounds, int samplesPerPixel, const CancelToken& cancel = {}) const;
  // Brings every pixel of `film` to `samplesPerPixel` samples, skipping pixels that have them:
  // after a cancelled pass, the same call finishes it, and the film is bit for bit the one an
  // uninterrupted pass makes (a pixel's samples are keyed by their index, added in order).
  PassResult renderPassTo(Film& film, uint32_t samplesPerPixel, const CancelToken& cancel = {}) const;
  // Adaptive sampling (render/adaptive_sampling.h), always of the whole frame. renderPilotTo
  // brings every pixel's pilot to `samples`, drawn from a scramble of its own (never the main
  // sequence's); renderPlanTo brings pixel i's main sequence to plan.samplesAt(i, fraction),
  // continuing it where it stopped, and sets its pilot weight plan.pilotWeight(i, fraction).
  // Pixels that have their samples are skipped, so after a cancel the same call finishes the film
  // bit for bit as an uninterrupted one.
  PassResult renderPilotTo(Film& film, uint32_t samples, const CancelToken& cancel = {}) const;
  PassResult renderPlanTo(Film& film, const SamplePlan& plan, double fraction, const CancelToken& cancel = {}) const;
  PixelBounds frame() const { return {0, 0, scene_->width, scene_->height}; }

  const RenderScene& scene() const { return *scene_; }
  const std::shared_ptr<const RenderScene>& scenePointer() const { return scene_; }
  const RendererOptions& options() const { return options_; }

 private:
  // renderTilePixels(x0, y0, x1, y1) renders one tile of tileSize x tileSize pixels and returns
  // the samples it traced.
  template <class RenderTile>
  PassResult run(Film& film, const PixelBounds& bounds, const CancelToken& cancel, int tileSize,
                 RenderTile renderTilePixels) const;
  // The samples a tile traces into one pixel: indices [first, end) of the sequence `key`
  // scrambles, added to the pixel's main sequence or its pilot.
  struct PixelSamples {
    uint64_t key = 0;
    uint32_t first = 0, end = 0;
    bool pilot = false;
  };
  // Image pixels [x0, x1) x [y0, y1) into `film`, whose pixel (0, 0) is image pixel `origin`:
  // samplesAt(x, y, fx, fy) says which samples image pixel (x, y), film pixel (fx, fy), gets.
  // Returns the samples traced.
  template <class SamplesAt>
  uint64_t renderTile(Film& film, const PixelBounds& origin, int x0, int y0, int x1, int y1, SamplesAt samplesAt) const;
  PixelSample cameraSample(int x, int y, Sampler& sampler) const;
  uint64_t pixelKey(int x, int y) const;

  std::shared_ptr<const RenderScene> scene_;
  RendererOptions options_;
};

}  // namespace glow
