#pragma once
// The data flow of DESIGN.md as a cache of stages, each a pure function of its own inputs with
// its own version (pipeline/stage.h):
//
//   meshes       (object-space geometry)  <- each mesh's source
//   surfaces     (Embree BVH)             <- the meshes and their transforms
//   materials    (one BSDF per mesh)      <- the meshes' materials
//   view         (camera and film size)   <- camera (not its exposure), render width and height
//   environment                           <- environment settings and the image they name
//   strands      (StrandSet)              <- meshes, transforms, strand settings, hand-drawn curves
//   glow         (solved GlowField)       <- strands, each strand's resolved discharge settings
//   glow light   (bounds, light sampling) <- glow
//   render       (RenderScene)            <- surfaces, materials, view, environment, glow light
//
// update() compares every stage's inputs with those it last ran on and re-runs only the stages
// whose inputs changed (the glow and its light remember their last kGlowHistory solves, so going
// back to earlier physics, an undo or the next camera of a wedge, solves nothing): a camera edit never rebuilds the triangle BVH, a material edit rebuilds
// no geometry, a discharge edit re-solves without re-sampling strands, and an edit no stage reads
// (a mesh's name, the exposure, the final render's sample count) rebuilds nothing, so the render
// scene is the very same object and the live render keeps accumulating.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "discharge/glow_field.h"
#include "pipeline/stage.h"
#include "render/render_scene.h"
#include "scene/scene.h"
#include "strands/strand_set.h"

namespace glow {

// How many times each stage has run: what the tests (and the editor's status) look at.
struct StageCounters {
  uint64_t meshLoads = 0;         // mesh files read or procedural meshes built
  uint64_t surfaceBuilds = 0;     // triangle BVHs
  uint64_t materialBuilds = 0;
  uint64_t viewBuilds = 0;
  uint64_t environmentBuilds = 0;
  uint64_t strandBuilds = 0;      // sharpness + roots + curves of the scene
  uint64_t glowSolves = 0;        // discharge solves of every strand
  uint64_t glowLightBuilds = 0;   // glow bounds (Embree) and power sampling
  uint64_t renderBuilds = 0;      // render scenes assembled from the stages above
};

// Milliseconds of each stage's latest run.
struct StageTimings {
  double meshesMs = 0.0;  // reading (or building) the meshes the cache does not hold yet
  double surfacesMs = 0.0;
  double materialsMs = 0.0;
  double environmentMs = 0.0;
  double strandsMs = 0.0;
  double glowMs = 0.0;
  double glowLightMs = 0.0;
  double renderMs = 0.0;  // the whole update that last assembled a render scene
};

struct StageVersions {
  uint64_t surfaces = 0, materials = 0, view = 0, environment = 0, strands = 0, glow = 0, glowLight = 0, render = 0;
  bool operator==(const StageVersions&) const = default;
};

// One consistent set of stage outputs for one scene; immutable, shared with render threads.
struct SceneStages {
  Scene scene;
  SceneGeometry geometry;
  std::shared_ptr<const StrandSet> strands;
  std::shared_ptr<const GlowField> glow;
  std::shared_ptr<const RenderScene> render;  // the surfaces, materials, view, environment, glow light
  StageVersions versions;
};

class StageCache {
 public:
  // Brings every stage up to date with `scene`. Throws GlowError (a mesh that cannot be read, an
  // unusable camera...) and then keeps its previous state, so the last good stages stay usable.
  std::shared_ptr<const SceneStages> update(const Scene& scene);

  StageCounters counters() const;
  const StageTimings& timings() const { return timings_; }

 private:
  std::shared_ptr<const TriangleMesh> meshFor(const Scene& scene, const MeshSource& source);

  struct CachedMesh {
    MeshSource source;
    std::string resolvedPath;
    std::shared_ptr<const TriangleMesh> mesh;
  };
  struct ViewKey {
    CameraSettings camera;  // exposure_ev zeroed: display only
    int64_t width = 0, height = 0;
    bool operator==(const ViewKey&) const = default;
  };
  struct View {};  // the camera itself is made when the render scene is assembled
  struct EnvironmentKey {
    EnvironmentSettings settings;
    std::string imagePath;  // resolved
    bool operator==(const EnvironmentKey&) const = default;
  };
  struct StrandsKey {
    std::vector<StrandSource> meshes;
    std::vector<CubicBezier> handDrawn;
    bool operator==(const StrandsKey&) const = default;
  };
  struct GlowKey {
    uint64_t strandsVersion = 0;
    std::vector<DischargeSettings> strandSettings;  // resolved, one per strand
    bool operator==(const GlowKey&) const = default;
  };
  struct RenderKey {
    StageVersions parts;  // surfaces, materials, view, environment, glow light (the rest zero)
    bool operator==(const RenderKey&) const = default;
  };

  std::vector<CachedMesh> meshes_;
  uint64_t meshLoads_ = 0;
  Stage<std::vector<MeshInstance>, EmbreeScene> surfaces_;
  Stage<std::vector<Material>, std::vector<Bsdf>> materials_;
  Stage<ViewKey, View> view_;
  Stage<EnvironmentKey, Environment> environment_;
  Stage<StrandsKey, StrandSet> strands_;
  static constexpr size_t kGlowHistory = 8;
  Stage<GlowKey, GlowField, kGlowHistory> glow_;
  uint64_t glowSolvedOnStrands_ = 0;  // the strands version the kept GlowField was solved on
  Stage<uint64_t, GlowLight, kGlowHistory> glowLight_;
  Stage<RenderKey, RenderScene> render_;
  std::shared_ptr<const SceneStages> current_;
  StageTimings timings_;
};

}  // namespace glow
