#include "pipeline/final_render.h"

#include <algorithm>
#include <chrono>

#include "io/preset.h"
#include "render/camera.h"

namespace glow {

FinalRender renderFinal(const Renderer& renderer, const FinalRenderRequest& request) {
  using Clock = std::chrono::steady_clock;
  FinalRender out;
  out.frameWidth = renderer.scene().width;
  out.frameHeight = renderer.scene().height;
  out.region = request.region.value_or(renderer.frame());
  Film film(out.region.width(), out.region.height());
  const auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  // At least one pass: an image with no samples is of no use to anyone.
  while (out.spp < request.spp && (out.spp == 0 || !(request.seconds && elapsed() >= *request.seconds))) {
    const PassResult pass = renderer.renderPass(film, out.region, 1, request.cancel);
    out.samples += pass.samples;
    if (!pass.completed) {
      out.cancelled = true;
      break;
    }
    ++out.spp;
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
  return out;
}

ExrOptions finalRenderExrOptions(const Scene& scene, const FinalRender& render, bool withSeconds) {
  ExrOptions exr;
  const bool tile = !(render.region == PixelBounds{0, 0, render.frameWidth, render.frameHeight});
  exr.exposureScale = tile ? 1.0 : exposureScale(scene.camera);
  exr.presetJson = presetToText(scene);
  exr.attributes = {{"glow:spp", std::to_string(render.spp)},
                    {"glow:rejected_samples", std::to_string(render.rejected)}};
  if (withSeconds) exr.attributes.emplace_back("glow:render_seconds", std::to_string(render.seconds));
  exr.stampDate = withSeconds;
  if (tile) {
    exr.attributes.emplace_back(kTileAttribute, "1");
    exr.window = {render.region.x0, render.region.y0, render.frameWidth, render.frameHeight};
  }
  return exr;
}

}  // namespace glow
