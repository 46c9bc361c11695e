#pragma once
// A final render of one scene: passes of one sample per pixel until a target sample count or a
// time limit, over the whole frame or a region of it, then the film resolved and optionally
// denoised. `glow render`, each point of `glow wedge`, `glow render --region` tiles and the
// Python module all render through renderFinal, and write what it made through
// finalRenderExrOptions, so they agree on the sample sequence, the metadata and the layout.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "render/denoiser.h"
#include "render/image_output.h"
#include "render/renderer.h"

namespace glow {

struct FinalRenderProgress {
  int64_t spp = 0;        // samples per pixel done
  double fraction = 0.0;  // of the nearer limit (samples or time), 0..1
  double seconds = 0.0;
  uint64_t samples = 0;   // camera samples traced
};

struct FinalRenderRequest {
  int64_t spp = 64;                   // target samples per pixel
  std::optional<double> seconds;      // also stop once this many seconds have passed
  std::optional<PixelBounds> region;  // default: the whole frame
  CancelToken cancel;                 // checked between tiles; a cancelled render stops early
  std::function<void(const FinalRenderProgress&)> progress;  // after every pass
};

struct FinalRender {
  FilmBuffers film;     // the region's buffers
  PixelBounds region;   // where they sit in the frame
  int frameWidth = 0, frameHeight = 0;
  int64_t spp = 0;      // complete passes (samples per pixel)
  double seconds = 0.0;
  uint64_t samples = 0;
  uint64_t rejected = 0;  // NaN or infinite samples counted as black
  bool cancelled = false;
};

FinalRender renderFinal(const Renderer& renderer, const FinalRenderRequest& request);

// The EXR of a final render: the exposure scale of `scene`'s camera, its whole preset, the sample
// count and the rejected samples as "glow:" attributes, and for a region its place in the frame
// (data window inside the display window) with the exposure left out, so `glow merge` can
// rebuild the whole frame's file exactly (it applies the exposure once). `withSeconds` adds
// glow:render_seconds and the date; a wedge leaves both out so its files are the same bit for bit
// on any run.
ExrOptions finalRenderExrOptions(const Scene& scene, const FinalRender& render, bool withSeconds);

// The attribute that marks a tile: "1" when the file's values are not yet exposure-scaled.
inline constexpr const char* kTileAttribute = "glow:tile";

}  // namespace glow
