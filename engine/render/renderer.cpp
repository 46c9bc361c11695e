#include "render/renderer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <string>

#include "core/error.h"
#include "core/rng.h"

namespace glow {

RendererOptions rendererOptions(const RenderSettings& settings) {
  RendererOptions o;
  o.integrator.maxDepth = static_cast<int>(settings.max_depth);
  o.seed = settings.seed;
  return o;
}

Renderer::Renderer(std::shared_ptr<const RenderScene> scene, RendererOptions options)
    : scene_(std::move(scene)), options_(options) {
  if (!scene_) throw GlowError("renderer: no scene");
  options_.tileSize = std::max(1, options_.tileSize);
}

template <class SamplesFor>
PassResult Renderer::run(Film& film, const CancelToken& cancel, SamplesFor samplesFor) const {
  const RenderScene& scene = *scene_;
  if (film.width() != scene.width || film.height() != scene.height)
    throw GlowError("renderer: film is " + std::to_string(film.width()) + "x" + std::to_string(film.height()) +
                    " but the scene renders " + std::to_string(scene.width) + "x" + std::to_string(scene.height));
  const int ts = options_.tileSize;
  const int tilesX = (scene.width + ts - 1) / ts, tilesY = (scene.height + ts - 1) / ts;
  std::atomic<uint64_t> tilesDone{0};
  std::atomic<bool> stopped{false};
  std::atomic<uint64_t> samples{0}, rays{0};
  tbb::parallel_for(tbb::blocked_range<int>(0, tilesX * tilesY), [&](const tbb::blocked_range<int>& r) {
    for (int tile = r.begin(); tile != r.end(); ++tile) {
      if (stopped.load(std::memory_order_relaxed) || cancel.cancelled()) {
        stopped.store(true, std::memory_order_relaxed);
        return;
      }
      const int x0 = (tile % tilesX) * ts, y0 = (tile / tilesX) * ts;
      const int x1 = std::min(x0 + ts, scene.width), y1 = std::min(y0 + ts, scene.height);
      // The thread's own counter: valid because a tile runs to its end on one thread (tracePath
      // starts no TBB work, so nothing is stolen in between); nested parallelism would break it.
      const uint64_t raysBefore = EmbreeScene::raysTracedByThisThread();
      uint64_t tileSamples = 0;
      for (int y = y0; y < y1; ++y)
        for (int x = x0; x < x1; ++x) {
          const uint64_t pixelKey = hashKey(options_.seed, static_cast<uint64_t>(y) * scene.width + x);
          const uint32_t first = film.sampleCount(x, y);
          const uint32_t count = samplesFor(first);
          for (uint32_t s = 0; s < count; ++s) {
            Sampler sampler(options_.sampler, pixelKey, first + s);
            // Box pixel filter: a uniform position inside the pixel (pbrt-v4 section 8.8).
            const Vec2 jitter = sampler.get2D();
            const Vec2 lens = sampler.get2D();
            const Vec2 filmPoint((x + jitter.x) / scene.width, (y + jitter.y) / scene.height);
            const Ray ray = generateRay(scene.camera, filmPoint, lens);
            film.addSample(x, y, tracePath(scene, ray, sampler, options_.integrator));
          }
          tileSamples += count;
        }
      rays.fetch_add(EmbreeScene::raysTracedByThisThread() - raysBefore, std::memory_order_relaxed);
      samples.fetch_add(tileSamples, std::memory_order_relaxed);
      tilesDone.fetch_add(1, std::memory_order_relaxed);
    }
  });
  PassResult result;
  result.completed = tilesDone.load() == static_cast<uint64_t>(tilesX) * tilesY;
  result.samples = samples.load();
  result.rays = rays.load();
  return result;
}

PassResult Renderer::renderPass(Film& film, int samplesPerPixel, const CancelToken& cancel) const {
  const uint32_t n = static_cast<uint32_t>(std::max(samplesPerPixel, 0));
  return run(film, cancel, [n](uint32_t) { return n; });
}

PassResult Renderer::renderPassTo(Film& film, uint32_t samplesPerPixel, const CancelToken& cancel) const {
  return run(film, cancel, [samplesPerPixel](uint32_t count) { return count < samplesPerPixel ? samplesPerPixel - count : 0u; });
}

}  // namespace glow
