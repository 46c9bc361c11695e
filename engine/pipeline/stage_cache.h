#pragma once
// The data flow of DESIGN.md as a cache: Scene -> geometry -> StrandSet -> GlowField ->
// RenderScene. Each stage is a pure function of its inputs; update() compares the inputs of every
// stage with those it last ran on and re-runs only the stages whose inputs changed, so a material
// tweak never re-solves strands and a discharge tweak never re-samples them.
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
  uint64_t renderBuilds = 0;   // render scene (BVH, BSDFs, camera, environment) builds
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
  std::shared_ptr<const RenderScene> render;
  uint64_t strandsVersion = 0;
  uint64_t glowVersion = 0;
  uint64_t renderVersion = 0;
};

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
  std::shared_ptr<const SceneStages> current_;
  StageCounters counters_;
  StageTimings timings_;
};

}  // namespace glow
