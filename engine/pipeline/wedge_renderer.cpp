#include "pipeline/wedge_renderer.h"

#include "io/preset.h"

namespace glow {

namespace {

// Everything a film depends on: the preset without the exposure (the EXR writer and the display
// apply it), and the sample budget.
std::string filmKey(const Scene& scene, const FinalRenderRequest& request) {
  Json preset = presetToJson(scene);
  preset["camera"].erase("exposure_ev");
  preset["base_dir"] = scene.base_dir;
  return preset.dump() + "|" + std::to_string(request.spp) + "|" +
         (request.seconds ? std::to_string(*request.seconds) : "") + "|" +
         (request.region ? std::to_string(request.region->x0) + "," + std::to_string(request.region->y0) + "," +
                               std::to_string(request.region->x1) + "," + std::to_string(request.region->y1)
                         : "");
}

}  // namespace

WedgePointRender WedgeRenderer::render(const Scene& scene, const FinalRenderRequest& request) {
  const StageCounters before = cache_.counters();
  const std::shared_ptr<const SceneStages> stages = cache_.update(scene);
  const StageCounters& after = cache_.counters();
  WedgePointRender out;
  out.reused.strands = after.strandBuilds == before.strandBuilds;
  out.reused.glow = after.glowSolves == before.glowSolves;
  out.reused.surfaces = after.surfaceBuilds == before.surfaceBuilds;
  out.solveMs = out.reused.glow ? 0.0 : cache_.timings().glowMs;
  out.solve = summarizeSolve(*stages->glow);

  const std::string key = filmKey(scene, request);
  if (lastFilm_ && key == lastFilmKey_) {
    out.render = *lastFilm_;
    out.render.seconds = 0.0;
    out.reused.film = true;
    return out;
  }
  const Renderer renderer(stages->render, rendererOptions(scene.render));
  out.render = renderFinal(renderer, request);
  if (!out.render.cancelled) {
    lastFilm_ = std::make_shared<const FinalRender>(out.render);
    lastFilmKey_ = key;
  }
  return out;
}

}  // namespace glow
