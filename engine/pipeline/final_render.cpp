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

// Each round is a net of its own (a fresh scramble), and a smooth pixel's error falls faster than
// 1/n within a net, so the rounds grow; the film weighs them by these planned sizes
// (render/film.h), fixed before rendering.
int64_t finalRoundSamples(int64_t spp, int64_t done) {
  int64_t size = kFinalRoundSamples, planned = 0;
  for (int round = 0; planned + size <= done; ++round) {
    planned += size;
    if (round >= 1) size = std::min(2 * size, kFinalRoundSamplesMax);
  }
  return std::min(size, spp - done);
}

namespace {

uint64_t pixelsWithRounds(const Film& film, uint32_t rounds) {
  uint64_t n = 0;
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x) n += film.rounds(x, y) >= rounds;
  return n;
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
  // Adaptive rounds need the whole frame (their shares compare its pixels); a tile samples
  // uniformly, so the tiles of a frame merge to the same image whatever renders them.
  const bool adaptive = renderer.options().adaptive && !out.isTile();
  while (out.spp < request.spp && !(request.seconds && elapsed() >= *request.seconds)) {
    const int64_t passSpp = adaptive ? finalRoundSamples(request.spp, out.spp) : 1;
    std::optional<SampleRound> round;
    if (adaptive) round = planSampleRound(film, static_cast<uint32_t>(passSpp));
    const PassResult r = round ? renderer.renderRound(film, *round, pass) : renderer.renderPass(film, out.region, 1, pass);
    out.samples += r.samples;
    if (request.cancel.cancelled()) {
      out.cancelled = true;
      break;
    }
    if (!r.completed) {  // the time ran out within the pass: keep its finished tiles
      out.partialPass = true;
      out.partialPixels = round ? pixelsWithRounds(film, round->round + 1) : r.samples;
      break;
    }
    out.spp += passSpp;
    if (request.progress) {
      const double t = elapsed();
      // Whichever limit is nearer decides how far along the render is.
      const double bySamples = static_cast<double>(out.spp) / request.spp;
      const double byTime = request.seconds ? t / *request.seconds : 0.0;
      request.progress({out.spp, std::min(1.0, std::max(bySamples, byTime)), t, out.samples});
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
