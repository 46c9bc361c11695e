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
  int tileSize = 16;
  bool operator==(const RendererOptions&) const = default;
};

// The options the preset's render settings ask for (max_depth, seed).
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
  // Brings every pixel of `film` to `samplesPerPixel` samples, skipping pixels that have them:
  // after a cancelled pass, the same call finishes it, and the film is bit for bit the one an
  // uninterrupted pass makes (a pixel's samples are keyed by their index, added in order).
  PassResult renderPassTo(Film& film, uint32_t samplesPerPixel, const CancelToken& cancel = {}) const;

  const RenderScene& scene() const { return *scene_; }
  const std::shared_ptr<const RenderScene>& scenePointer() const { return scene_; }
  const RendererOptions& options() const { return options_; }

 private:
  // samplesFor(count) is how many samples a pixel holding `count` gets.
  template <class SamplesFor>
  PassResult run(Film& film, const CancelToken& cancel, SamplesFor samplesFor) const;

  std::shared_ptr<const RenderScene> scene_;
  RendererOptions options_;
};

}  // namespace glow
