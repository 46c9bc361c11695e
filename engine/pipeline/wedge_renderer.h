#pragma once
// Renders the points of a wedge one after another (glow wedge, the editor's Wedge panel) and
// redoes only the work a point changes: a StageCache carries the strands, the solve and the
// surface BVH from point to point (points that differ only in discharge keys share the strands and
// the BVH; points that differ only in the camera share the solve), and points that differ only in
// exposure, which scales an image after rendering, share the film itself.
#include <memory>
#include <string>

#include "discharge/solve_summary.h"
#include "pipeline/final_render.h"
#include "pipeline/stage_cache.h"

namespace glow {

struct WedgePointRender {
  FinalRender render;
  SolveSummary solve;
  // Which stages this point took from an earlier point instead of running them.
  struct Reuse {
    bool strands = false, glow = false, surfaces = false, film = false;
  } reused;
  double solveMs = 0.0;  // the solve of this point (0 when reused)
};

class WedgeRenderer {
 public:
  // Renders `scene` (meshes loaded through the cache) as `request` asks. Throws GlowError for a
  // scene the stages cannot build; the cache keeps its last good state.
  WedgePointRender render(const Scene& scene, const FinalRenderRequest& request);
  StageCounters counters() const { return cache_.counters(); }

 private:
  StageCache cache_;
  std::string lastFilmKey_;
  std::shared_ptr<const FinalRender> lastFilm_;
};

}  // namespace glow
