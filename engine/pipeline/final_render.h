#pragma once
// The one final render of Glow (DESIGN.md data flow: Renderer -> Film -> Denoiser -> EXR), shared
// by `glow render` (whole frame or a --region tile), each point of `glow wedge`, the Python
// module, the editor's Export EXR and its Save Viewport Film: progressive passes to a sample count
// or a time limit, the film resolved, the denoiser run, and one description of the EXR (channels
// and metadata) for every writer. A denoiser that fails at run time never loses the render: the
// EXR is written without the denoised image (Combined is then the raw beauty), and the failure is
// returned to say so.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "render/denoiser.h"
#include "render/image_output.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace glow {

// An adaptive final render (RendererOptions::adaptive) takes its pilot (adaptivePilotSamples),
// then brings the main sequence to its plan in rounds that average this many samples per pixel in
// the first two; from the third on each doubles, up to kFinalRoundSamplesMax.
inline constexpr int64_t kFinalRoundSamples = 4;
inline constexpr int64_t kFinalRoundSamplesMax = 64;
// The average samples of the round after `done` of a main budget of `spp`: 4, 4, 8, 16, 32, 64, 64, ...,
// the last cut to what the budget leaves (17 spp: 4, 4, 8, 1).
int64_t finalRoundSamples(int64_t spp, int64_t done);

struct FinalRenderProgress {
  int64_t spp = 0;        // samples per pixel of the complete passes (adaptive: their average)
  double fraction = 0.0;  // of the nearer limit (samples or time), 0..1
  double seconds = 0.0;
  uint64_t samples = 0;   // camera samples traced
};

struct FinalRenderRequest {
  int64_t spp = 64;                   // target samples per pixel (adaptive: the average)
  std::optional<double> seconds;      // also stop once this many seconds have passed
  std::optional<PixelBounds> region;  // default: the whole frame
  bool denoise = false;               // a region is never denoised (the filter reaches across it)
  DenoiserKind denoiser = DenoiserKind::Builtin;
  CancelToken cancel;                 // an edit or a signal: checked before every tile
  std::function<void(const FinalRenderProgress&)> progress;  // after every pass
};

// What a final render produced: the buffers and everything the EXR's metadata says about them.
struct FinalRender {
  FilmBuffers film;     // the region's buffers
  PixelBounds region;   // where they sit in the frame
  int frameWidth = 0, frameHeight = 0;
  int64_t spp = 0;      // samples per pixel of the complete passes (adaptive: their average)
  double seconds = 0.0;
  uint64_t samples = 0;   // camera samples traced
  uint64_t rejected = 0;  // NaN or infinite samples counted as black
  // The time limit ran out inside the last pass: its finished tiles are kept, so some pixels have
  // its samples and the rest do not (the samplecount channel says which).
  bool partialPass = false;
  uint64_t partialPixels = 0;  // how many have them
  bool cancelled = false;  // request.cancel stopped it: the film is incomplete, write nothing
  std::vector<float> denoised;  // RGB; empty when not asked for, or when the denoiser failed
  std::optional<DenoiserKind> denoisedWith;
  std::string denoiseError;     // why the denoiser failed ("" when it did not)
  double denoiseSeconds = 0.0;  // wall time of the last denoiseFinal
  bool isTile() const { return !(region == PixelBounds{0, 0, frameWidth, frameHeight}); }
};

// Renders pass by pass (uniform: one sample per pixel each; adaptive: the pilot, then the plan's
// rounds), calling progress after every pass. The time limit is checked before every tile, not
// only between passes. An adaptive render's spp is its budget's average: the plan's powers of two
// spend it to within a few pixels' counts (the Sample Count buffer has every pixel's).
FinalRender renderFinal(const Renderer& renderer, const FinalRenderRequest& request);

// Runs `kind` on the render's film into render.denoised; a failure is recorded in denoiseError.
void denoiseFinal(FinalRender& render, DenoiserKind kind);

// The EXR of a final render of `scene`: every film buffer in Cycles' layers, the denoised image
// as Combined when denoised, the camera's exposure applied, the colour passes as half floats when
// scene.render.half_float is set, and the metadata: the preset (glow:preset), glow:spp,
// glow:rejected_samples, glow:denoiser, glow:denoise_error when the denoiser failed, and with
// `withSeconds` glow:render_seconds and the date (a wedge leaves both out, so its files are the
// same bit for bit on any run). A region keeps its place in the frame (data window inside the
// display window) and leaves the exposure out, so `glow merge` rebuilds the whole frame's file
// exactly (it applies the exposure once).
ExrOptions finalRenderExrOptions(const Scene& scene, const FinalRender& render, bool withSeconds);
// Writes it, atomically: a failed write leaves nothing under `path`.
void writeFinalExr(const std::string& path, const FinalRender& render, const Scene& scene, bool withSeconds = true);
// A look at the same image (the denoised one when there is one) through an OpenColorIO display
// and view (render/colour_config.h; empty names: the config's defaults).
void writeFinalPng(const std::string& path, const FinalRender& render, const Scene& scene, const std::string& display = "",
                   const std::string& view = "");

// The attribute that marks a tile: "1" when the file's values are not yet exposure-scaled.
inline constexpr const char* kTileAttribute = "glow:tile";

}  // namespace glow
