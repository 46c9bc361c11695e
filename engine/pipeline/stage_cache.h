#pragma once
// The data flow of DESIGN.md as a cache: Scene -> geometry -> StrandSet -> GlowField ->
// RenderScene, with the surface BVH a stage of its own. Each stage is a pure function of its
// inputs; update() compares the inputs of every stage with those it last ran on and re-runs only
// the stages whose inputs changed, so a material tweak never re-solves strands, a discharge tweak
// never re-samples them and neither rebuilds the BVH. The last few glow solves are kept, so going
// back to earlier physics (undo, the next camera of a wedge) does not solve again.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "discharge/glow_field.h"
#include "render/render_scene.h"
#include "scene/scene.h"
#include "strands/strand_set.h"

namespace glow {

// How many times each stage has run: what the tests (and the editor's status) look at.
struct StageCounters {
  uint64_t meshLoads = 0;      // mesh files read or procedural meshes built
  uint64_t strandBuilds = 0;   // sharpness + roots + curves of the scene
  uint64_t glowSolves = 0;     // discharge solves of every strand
  uint64_t surfaceBuilds = 0;  // Embree BVH builds of the meshes in world space
  uint64_t renderBuilds = 0;   // render scene (BSDFs, camera, environment, glow light) builds
};

struct StageTimings {
  double strandsMs = 0.0;
  double glowMs = 0.0;
  double renderMs = 0.0;
};

// One consistent set of stage outputs for one scene; immutable, shared with render threads.
struct SceneStages {
  Scene scene;
  SceneGeometry geometry;
  std::shared_ptr<const StrandSet> strands;
  std::shared_ptr<const GlowField> glow;
  std::shared_ptr<const EmbreeScene> surfaces;
  std::shared_ptr<const RenderScene> render;
  uint64_t strandsVersion = 0;
  uint64_t glowVersion = 0;
  uint64_t surfacesVersion = 0;
  uint64_t renderVersion = 0;
};

// What the strand and discharge stages read of a scene: two scenes with equal keys give the same
// strands (mesh sources, transforms, strand settings, hand-drawn curves) and, with the same
// strands, the same solve (the discharge section and every override). The cache compares them;
// a wedge orders its points by them so that points sharing a stage run one after the other.
Json strandStageKey(const Scene& scene);
Json dischargeStageKey(const Scene& scene);

class StageCache {
 public:
  // Brings every stage up to date with `scene`. Throws GlowError (a mesh that cannot be read, an
  // unusable camera...) and then keeps its previous state, so the last good stages stay usable.
  std::shared_ptr<const SceneStages> update(const Scene& scene);

  const StageCounters& counters() const { return counters_; }
  const StageTimings& timings() const { return timings_; }

 private:
  std::shared_ptr<const TriangleMesh> meshFor(const Scene& scene, const MeshSource& source);

  struct CachedMesh {
    MeshSource source;
    std::string resolvedPath;
    std::shared_ptr<const TriangleMesh> mesh;
  };
  std::vector<CachedMesh> meshes_;
  // Recent solves: the glow of the strands of strandsVersion under the discharge inputs `key`.
  struct CachedGlow {
    uint64_t strandsVersion = 0;
    Json key;
    std::shared_ptr<const GlowField> glow;
    uint64_t glowVersion = 0;
  };
  static constexpr size_t kGlowHistory = 8;
  std::vector<CachedGlow> glowHistory_;
  // Versions count up for ever (never reused, even after a failed update), so a version names
  // one stage output.
  uint64_t lastStrandsVersion_ = 0, lastGlowVersion_ = 0, lastSurfacesVersion_ = 0, lastRenderVersion_ = 0;
  std::shared_ptr<const SceneStages> current_;
  StageCounters counters_;
  StageTimings timings_;
};

}  // namespace glow
