#include "pipeline/final_render.h"

#include <algorithm>
#include <chrono>

#include "io/preset.h"
#include "render/camera.h"

namespace glow {

namespace {
using Clock = std::chrono::steady_clock;

const char* denoiserName(DenoiserKind kind) { return kind == DenoiserKind::OpenImageDenoise ? "oidn" : "builtin"; }

}  // namespace

// The main sequence's rounds of an adaptive render grow so a --time limit has rounds to stop
// between early on, and stay at most 64 so it loses little to the round it stops in.
int64_t finalRoundSamples(int64_t spp, int64_t done) {
  int64_t size = kFinalRoundSamples, planned = 0;
  for (int round = 0; planned + size <= done; ++round) {
    planned += size;
    if (round >= 1) size = std::min(2 * size, kFinalRoundSamplesMax);
  }
  return std::min(size, spp - done);
}

namespace {

// How many of the film's pixels have `n(x, y)` samples or more of what `has(x, y)` counts.
template <class Has, class Needs>
uint64_t pixelsWith(const Film& film, Has has, Needs n) {
  uint64_t count = 0;
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x) count += has(x, y) >= n(x, y);
  return count;
}
}  // namespace

FinalRender renderFinal(const Renderer& renderer, const FinalRenderRequest& request) {
  FinalRender out;
  out.frameWidth = renderer.scene().width;
  out.frameHeight = renderer.scene().height;
  out.region = request.region.value_or(renderer.frame());
  Film film(out.region.width(), out.region.height());
  const auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  CancelToken pass = request.cancel;  // the caller's cancel, and the time limit tile by tile
  if (request.seconds) {
    const auto limit = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(*request.seconds));
    pass.deadline = request.cancel.deadline ? std::min(*request.cancel.deadline, limit) : limit;
  }
  auto timeLeft = [&] { return !(request.seconds && elapsed() >= *request.seconds); };
  // One pass of `passSpp` on average; false once the render must stop. `done()` counts the pixels
  // that have the pass, for a pass the time limit cut.
  auto step = [&](int64_t passSpp, const PassResult& r, auto done) {
    out.samples += r.samples;
    if (request.cancel.cancelled()) {
      out.cancelled = true;
      return false;
    }
    if (!r.completed) {  // the time ran out within the pass: keep its finished tiles
      out.partialPass = true;
      out.partialPixels = done();
      return false;
    }
    out.spp += passSpp;
    if (request.progress) {
      const double t = elapsed();
      // Whichever limit is nearer decides how far along the render is.
      const double bySamples = static_cast<double>(out.spp) / request.spp;
      const double byTime = request.seconds ? t / *request.seconds : 0.0;
      request.progress({out.spp, std::min(1.0, std::max(bySamples, byTime)), t, out.samples});
    }
    return true;
  };
  // The pilot one sample per pixel a pass, so a time limit that cuts it leaves every pixel of
  // the passes before with their samples; true once it is whole.
  auto renderPilot = [&](uint32_t pilot) {
    for (uint32_t n = 1; n <= pilot; ++n) {
      if (!timeLeft()) return false;
      const PassResult r = renderer.renderPilotTo(film, n, pass);
      const auto has = [&](int x, int y) { return film.pilotSamples(x, y); };
      if (!step(1, r, [&] { return pixelsWith(film, has, [&](int, int) { return n; }); })) return false;
    }
    return true;
  };
  // Adaptive sampling needs the whole frame (its plan compares its pixels); a tile samples
  // uniformly, so the tiles of a frame merge to the same image whatever renders them.
  const uint32_t pilot = renderer.options().adaptive && !out.isTile() ? adaptivePilotSamples(request.spp) : 0;
  if (pilot == 0) {
    while (out.spp < request.spp && timeLeft()) {
      const PassResult r = renderer.renderPass(film, out.region, 1, pass);
      if (!step(1, r, [&] { return r.samples; })) break;
    }
  } else if (renderPilot(pilot)) {
    const int64_t mainAverage = request.spp - pilot;
    const SamplePlan plan = planSamples(film, static_cast<uint32_t>(mainAverage));
    for (int64_t done = 0; done < mainAverage && timeLeft();) {
      const int64_t size = finalRoundSamples(mainAverage, done);
      const double fraction = static_cast<double>(done + size) / mainAverage;
      done += size;
      if (!step(size, renderer.renderPlanTo(film, plan, fraction, pass), [&] {
            return pixelsWith(film, [&](int x, int y) { return film.mainSamples(x, y); },
                              [&](int x, int y) { return plan.samplesAt(plan.index(x, y), fraction); });
          }))
        break;
    }
  }
  out.seconds = elapsed();
  out.rejected = film.rejectedSamples();
  out.film = film.resolve();
  if (request.denoise && !out.cancelled && !out.isTile()) denoiseFinal(out, request.denoiser);
  return out;
}

void denoiseFinal(FinalRender& render, DenoiserKind kind) {
  const auto start = Clock::now();
  try {
    render.denoised = denoise(denoiserInput(render.film), kind).rgb;
    render.denoisedWith = kind;
    render.denoiseError.clear();
  } catch (const GlowError& e) {
    render.denoised.clear();
    render.denoisedWith.reset();
    render.denoiseError = e.what();
  }
  render.denoiseSeconds = std::chrono::duration<double>(Clock::now() - start).count();
}

ExrOptions finalRenderExrOptions(const Scene& scene, const FinalRender& render, bool withSeconds) {
  ExrOptions exr;
  const bool tile = render.isTile();
  exr.exposureScale = tile ? 1.0 : exposureScale(scene.camera);
  exr.presetJson = presetToText(scene);
  exr.attributes = {{"glow:spp", std::to_string(render.spp)},
                    {"glow:rejected_samples", std::to_string(render.rejected)},
                    {"glow:denoiser", render.denoisedWith ? denoiserName(*render.denoisedWith) : "none"}};
  if (withSeconds) exr.attributes.emplace_back("glow:render_seconds", std::to_string(render.seconds));
  if (!render.denoiseError.empty()) exr.attributes.emplace_back("glow:denoise_error", render.denoiseError);
  exr.stampDate = withSeconds;
  exr.denoised = render.denoised;
  exr.halfColour = scene.render.half_float;
  if (tile) {
    exr.attributes.emplace_back(kTileAttribute, "1");
    exr.window = {render.region.x0, render.region.y0, render.frameWidth, render.frameHeight};
  }
  return exr;
}

void writeFinalExr(const std::string& path, const FinalRender& render, const Scene& scene, bool withSeconds) {
  writeExr(path, render.film, finalRenderExrOptions(scene, render, withSeconds));
}

void writeFinalPng(const std::string& path, const FinalRender& render, const Scene& scene, const std::string& display,
                   const std::string& view) {
  writePng(path, render.film, {exposureScale(scene.camera), display, view, render.denoised});
}

}  // namespace glow
