#include "pipeline/final_render.h"

#include <algorithm>
#include <chrono>

#include "io/preset.h"
#include "render/denoiser.h"
#include "render/image_output.h"

namespace glow {

namespace {
using Clock = std::chrono::steady_clock;

const char* denoiserName(DenoiserKind kind) { return kind == DenoiserKind::OpenImageDenoise ? "oidn" : "builtin"; }
}  // namespace

std::optional<FinalImage> renderFinal(std::shared_ptr<const RenderScene> scene, const RendererOptions& options,
                                      const FinalRenderSettings& settings, const CancelToken& cancel,
                                      const std::function<void(const FinalRenderProgress&)>& progress) {
  const Renderer renderer(std::move(scene), options);
  Film film(renderer.scene().width, renderer.scene().height);
  const auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  FinalImage image;
  CancelToken pass = cancel;  // the caller's cancel, and the time limit tile by tile
  if (settings.seconds) {
    const auto limit = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(*settings.seconds));
    pass.deadline = cancel.deadline ? std::min(*cancel.deadline, limit) : limit;
  }
  while (image.samplesPerPixel < settings.samplesPerPixel && !(settings.seconds && elapsed() >= *settings.seconds)) {
    const PassResult r = renderer.renderPass(film, 1, pass);
    if (cancel.cancelled()) return std::nullopt;
    image.samples += r.samples;
    if (!r.completed) {
      image.partialPass = true;
      break;
    }
    ++image.samplesPerPixel;
    if (progress) {
      const double t = elapsed();
      const double bySamples = static_cast<double>(image.samplesPerPixel) / settings.samplesPerPixel;
      const double byTime = settings.seconds ? t / *settings.seconds : 0.0;
      progress({std::min(1.0, std::max(bySamples, byTime)), image.samplesPerPixel, t, image.samples / std::max(t, 1e-9)});
    }
  }
  image.renderSeconds = elapsed();
  image.rejectedSamples = film.rejectedSamples();
  image.film = film.resolve();
  if (settings.denoise) denoiseFinal(image, settings.denoiser);
  return image;
}

void denoiseFinal(FinalImage& image, DenoiserKind kind) {
  try {
    image.denoised = denoise(denoiserInput(image.film), kind).rgb;
    image.denoisedWith = kind;
    image.denoiseError.clear();
  } catch (const GlowError& e) {
    image.denoised.clear();
    image.denoisedWith.reset();
    image.denoiseError = e.what();
  }
}

void writeFinalExr(const std::string& path, const FinalImage& image, const Scene& scene) {
  ExrOptions exr;
  exr.exposureScale = exposureScale(scene.camera);
  exr.presetJson = presetToText(scene);
  exr.attributes = {{"glow:spp", std::to_string(image.samplesPerPixel)},
                    {"glow:render_seconds", std::to_string(image.renderSeconds)},
                    {"glow:rejected_samples", std::to_string(image.rejectedSamples)},
                    {"glow:denoiser", image.denoisedWith ? denoiserName(*image.denoisedWith) : "none"}};
  if (!image.denoiseError.empty()) exr.attributes.push_back({"glow:denoise_error", image.denoiseError});
  exr.denoised = image.denoised;
  exr.halfColour = scene.render.half_float;
  writeExr(path, image.film, exr);
}

void writeFinalPng(const std::string& path, const FinalImage& image, const Scene& scene, const std::string& display,
                   const std::string& view) {
  writePng(path, image.film, {exposureScale(scene.camera), display, view, image.denoised});
}

}  // namespace glow
