#pragma once
// The one final render of Glow (DESIGN.md data flow: Renderer -> Film -> Denoiser -> EXR), shared
// by `glow render`, the editor's Export EXR and the editor's Save Viewport Film: progressive
// passes to a sample count or a time limit, the film resolved, the denoiser run, and one function
// that writes the EXR through render/image_output.h with the same channels and metadata
// everywhere. A denoiser that fails at run time never loses the render: the EXR is written
// without the denoised image (Combined is then the raw beauty), and the failure is returned to say so.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "render/film.h"
#include "render/render_scene.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace glow {

struct FinalRenderSettings {
  int64_t samplesPerPixel = 64;
  std::optional<double> seconds;  // stop once this much time has passed (whichever comes first)
  bool denoise = false;
  DenoiserKind denoiser = DenoiserKind::Builtin;
};

struct FinalRenderProgress {
  double fraction = 0.0;  // whichever limit is nearer
  int64_t samplesPerPixel = 0;
  double seconds = 0.0;
  double samplesPerSecond = 0.0;
};

// What a final render produced: the buffers and everything the EXR's metadata says about them.
struct FinalImage {
  FilmBuffers film;
  std::vector<float> denoised;  // RGB; empty when not asked for, or when the denoiser failed
  std::optional<DenoiserKind> denoisedWith;
  std::string denoiseError;     // why the denoiser failed ("" when it did not)
  int64_t samplesPerPixel = 0;
  double renderSeconds = 0.0;
  uint64_t samples = 0;          // camera samples traced
  uint64_t rejectedSamples = 0;  // NaN or infinite samples counted as black
  // The time limit ran out inside the last pass: its finished tiles are kept, so some pixels have
  // samplesPerPixel + 1 samples (the samplecount channel says which).
  bool partialPass = false;
};

// Renders `scene` pass by pass (one sample per pixel each), calling progress after every pass.
// The time limit is checked before every tile, not only between passes. Returns nullopt when
// `cancel` cancels (an edit or a signal): nothing is half-written.
std::optional<FinalImage> renderFinal(std::shared_ptr<const RenderScene> scene, const RendererOptions& options,
                                      const FinalRenderSettings& settings, const CancelToken& cancel = {},
                                      const std::function<void(const FinalRenderProgress&)>& progress = {});

// Runs `kind` on the image's film into image.denoised; a failure is recorded in denoiseError.
void denoiseFinal(FinalImage& image, DenoiserKind kind);

// The EXR of `image` rendered from `scene`: every film buffer in Cycles' layers, the denoised
// image as Combined when denoised, the camera's exposure applied, the colour passes as half
// floats when scene.render.half_float is set, and the metadata: the preset (glow:preset),
// glow:spp, glow:render_seconds, glow:rejected_samples, glow:denoiser, and glow:denoise_error
// when the denoiser failed. Atomic: a failed write leaves nothing under `path`.
void writeFinalExr(const std::string& path, const FinalImage& image, const Scene& scene);
// A look at the same image (the denoised one when there is one) through an OpenColorIO display
// and view (render/colour_config.h; empty names: the config's defaults).
void writeFinalPng(const std::string& path, const FinalImage& image, const Scene& scene, const std::string& display = "",
                   const std::string& view = "");

}  // namespace glow
