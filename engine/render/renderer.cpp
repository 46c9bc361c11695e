#include "render/renderer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <string>

#include "core/error.h"
#include "core/float_environment.h"
#include "core/rng.h"

namespace glow {

RendererOptions rendererOptions(const RenderSettings& settings) {
  RendererOptions o;
  o.integrator.maxDepth = static_cast<int>(settings.max_depth);
  o.seed = settings.seed;
  o.adaptive = settings.adaptive;
  return o;
}

Renderer::Renderer(std::shared_ptr<const RenderScene> scene, RendererOptions options)
    : scene_(std::move(scene)), options_(options) {
  if (!scene_) throw GlowError("renderer: no scene");
  options_.tileSize = std::max(1, options_.tileSize);
}

// One camera sample of image pixel (x, y).
PixelSample Renderer::cameraSample(int x, int y, Sampler& sampler) const {
  const RenderScene& scene = *scene_;
  // Box pixel filter: a uniform position inside the pixel (pbrt-v4 section 8.8).
  const Vec2 jitter = sampler.get2D();
  const Vec2 lens = sampler.get2D();
  const Vec2 filmPoint((x + jitter.x) / scene.width, (y + jitter.y) / scene.height);
  const Ray ray = generateRay(scene.camera, filmPoint, lens);
  return tracePath(scene, ray, sampler, options_.integrator);
}

uint64_t Renderer::pixelKey(int x, int y) const {
  // A pixel's samples depend on its place in the frame alone, so tiles equal the frame.
  return hashKey(options_.seed, static_cast<uint64_t>(y) * scene_->width + x);
}

template <class SamplesAt>
uint64_t Renderer::renderTile(Film& film, const PixelBounds& origin, int x0, int y0, int x1, int y1,
                              SamplesAt samplesAt) const {
  uint64_t traced = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const int fx = x - origin.x0, fy = y - origin.y0;
      const PixelSamples p = samplesAt(x, y, fx, fy);
      for (uint32_t s = p.first; s < p.end; ++s) {
        Sampler sampler(options_.sampler, p.key, s);
        const PixelSample sample = cameraSample(x, y, sampler);
        if (p.pilot) film.addPilotSample(fx, fy, sample);
        else film.addSample(fx, fy, sample);
      }
      traced += p.end - p.first;
    }
  return traced;
}

// The pilot's stream: a pixel's pilot samples are scrambled by hashKey(pixelKey, this), so they
// are independent of its main sequence, which they chose the count of.
constexpr uint64_t kPilotStream = 0x70696c6f74;  // "pilot"

template <class RenderTile>
PassResult Renderer::run(Film& film, const PixelBounds& bounds, const CancelToken& cancel, int ts,
                         RenderTile renderTilePixels) const {
  const RenderScene& scene = *scene_;
  if (bounds.x0 < 0 || bounds.y0 < 0 || bounds.x1 > scene.width || bounds.y1 > scene.height || bounds.width() < 1 ||
      bounds.height() < 1)
    throw GlowError("renderer: pixel bounds " + std::to_string(bounds.x0) + "," + std::to_string(bounds.y0) + "," +
                    std::to_string(bounds.x1) + "," + std::to_string(bounds.y1) + " are not a non-empty part of the " +
                    std::to_string(scene.width) + "x" + std::to_string(scene.height) + " frame");
  if (film.width() != bounds.width() || film.height() != bounds.height())
    throw GlowError("renderer: film is " + std::to_string(film.width()) + "x" + std::to_string(film.height()) +
                    " but the pixels to render are " + std::to_string(bounds.width()) + "x" +
                    std::to_string(bounds.height()));
  const int tilesX = (bounds.width() + ts - 1) / ts, tilesY = (bounds.height() + ts - 1) / ts;
  std::atomic<uint64_t> tilesDone{0};
  std::atomic<bool> stopped{false};
  std::atomic<uint64_t> samples{0}, rays{0};
  // One task per tile (a tile is hundreds of samples, far above a task's cost): a thread that
  // finishes early takes the next tile, however unequal the tiles' work.
  tbb::parallel_for(tbb::blocked_range<int>(0, tilesX * tilesY, 1), [&](const tbb::blocked_range<int>& r) {
    // One environment whichever thread started the pass (core/float_environment.h): `glow render`
    // traced with subnormals flushed (its TBB arena was made inside Embree's scene build) and the
    // editor's threads without. Flushed, as Embree recommends for tracing.
    const ScopedFloatEnvironment environment(Subnormals::Flushed);
    for (int tile = r.begin(); tile != r.end(); ++tile) {
      if (stopped.load(std::memory_order_relaxed) || cancel.cancelled()) {
        stopped.store(true, std::memory_order_relaxed);
        return;
      }
      const int x0 = bounds.x0 + (tile % tilesX) * ts, y0 = bounds.y0 + (tile / tilesX) * ts;
      const int x1 = std::min(x0 + ts, bounds.x1), y1 = std::min(y0 + ts, bounds.y1);
      // The thread's own counter: valid because a tile runs to its end on one thread (tracePath
      // starts no TBB work, so nothing is stolen in between); nested parallelism would break it.
      const uint64_t raysBefore = EmbreeScene::raysTracedByThisThread();
      const uint64_t tileSamples = renderTilePixels(x0, y0, x1, y1);
      rays.fetch_add(EmbreeScene::raysTracedByThisThread() - raysBefore, std::memory_order_relaxed);
      samples.fetch_add(tileSamples, std::memory_order_relaxed);
      tilesDone.fetch_add(1, std::memory_order_relaxed);
    }
  }, tbb::simple_partitioner());
  PassResult result;
  result.completed = tilesDone.load() == static_cast<uint64_t>(tilesX) * tilesY;
  result.samples = samples.load();
  result.rays = rays.load();
  return result;
}

PassResult Renderer::renderPass(Film& film, int samplesPerPixel, const CancelToken& cancel) const {
  return renderPass(film, frame(), samplesPerPixel, cancel);
}

PassResult Renderer::renderPass(Film& film, const PixelBounds& bounds, int samplesPerPixel,
                                const CancelToken& cancel) const {
  const uint32_t n = static_cast<uint32_t>(std::max(samplesPerPixel, 0));
  return run(film, bounds, cancel, options_.tileSize, [&](int x0, int y0, int x1, int y1) {
    return renderTile(film, bounds, x0, y0, x1, y1, [&](int x, int y, int fx, int fy) {
      const uint32_t first = film.mainSamples(fx, fy);
      return PixelSamples{pixelKey(x, y), first, first + n};
    });
  });
}

PassResult Renderer::renderPassTo(Film& film, uint32_t samplesPerPixel, const CancelToken& cancel) const {
  const PixelBounds bounds = frame();
  return run(film, bounds, cancel, options_.tileSize, [&](int x0, int y0, int x1, int y1) {
    return renderTile(film, bounds, x0, y0, x1, y1, [&](int x, int y, int fx, int fy) {
      const uint32_t first = film.mainSamples(fx, fy);
      return PixelSamples{pixelKey(x, y), first, std::max(first, samplesPerPixel)};
    });
  });
}

PassResult Renderer::renderPilotTo(Film& film, uint32_t samples, const CancelToken& cancel) const {
  const PixelBounds bounds = frame();
  return run(film, bounds, cancel, options_.tileSize, [&](int x0, int y0, int x1, int y1) {
    return renderTile(film, bounds, x0, y0, x1, y1, [&](int x, int y, int fx, int fy) {
      const uint32_t first = film.pilotSamples(fx, fy);
      return PixelSamples{hashKey(pixelKey(x, y), kPilotStream), first, std::max(first, samples), true};
    });
  });
}

PassResult Renderer::renderPlanTo(Film& film, const SamplePlan& plan, double fraction, const CancelToken& cancel) const {
  if (plan.width != film.width() || plan.height != film.height())
    throw GlowError("renderer: a sample plan made for another film");
  if (!(fraction > 0.0)) throw GlowError("renderer: a plan's fraction must be positive");
  // The noisiest pixels cluster (the glow's own), and a plan puts up to 16 times the average into
  // them: tiles of a quarter the area keep every thread busy to the pass's end.
  const int ts = std::max(1, options_.tileSize / 2);
  const PixelBounds bounds = frame();
  return run(film, bounds, cancel, ts, [&](int x0, int y0, int x1, int y1) {
    return renderTile(film, bounds, x0, y0, x1, y1, [&](int x, int y, int fx, int fy) {
      const size_t i = plan.index(fx, fy);
      film.setPilotWeight(fx, fy, plan.pilotWeight(i, fraction));
      const uint32_t first = film.mainSamples(fx, fy);
      return PixelSamples{pixelKey(x, y), first, std::max(first, plan.samplesAt(i, fraction))};
    });
  });
}

}  // namespace glow
