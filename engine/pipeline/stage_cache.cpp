#include "pipeline/stage_cache.h"

#include "io/mesh_file.h"
#include "io/preset.h"
#include "pipeline/scene_glow.h"

namespace glow {

namespace {

using Clock = std::chrono::steady_clock;
double millisecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Runs build() and records how long it took in `ms`.
template <class Build>
auto timed(double& ms, Build&& build) {
  return [&ms, &build] {
    const auto t0 = Clock::now();
    auto value = build();
    ms = millisecondsSince(t0);
    return value;
  };
}

}  // namespace

std::shared_ptr<const TriangleMesh> StageCache::meshFor(const Scene& scene, const MeshSource& source) {
  const auto* file = std::get_if<MeshFile>(&source);
  const std::string resolved = file ? resolvePresetPath(scene, file->path) : std::string();
  for (const CachedMesh& c : meshes_)
    if (c.source == source && c.resolvedPath == resolved) return c.mesh;
  ++meshLoads_;
  auto mesh = std::make_shared<const TriangleMesh>(file ? loadMeshFile(resolved)
                                                        : buildProceduralMesh(std::get<ProceduralMesh>(source)));
  meshes_.push_back({source, resolved, mesh});
  return mesh;
}

StageCounters StageCache::counters() const {
  StageCounters c;
  c.meshLoads = meshLoads_;
  c.surfaceBuilds = surfaces_.builds();
  c.materialBuilds = materials_.builds();
  c.viewBuilds = view_.builds();
  c.environmentBuilds = environment_.builds();
  c.strandBuilds = strands_.builds();
  c.glowSolves = glow_.builds();
  c.glowLightBuilds = glowLight_.builds();
  c.renderBuilds = render_.builds();
  return c;
}

std::shared_ptr<const SceneStages> StageCache::update(const Scene& scene) {
  const auto start = Clock::now();
  auto next = std::make_shared<SceneStages>();
  next->scene = scene;
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    try {
      next->geometry.meshes.push_back(meshFor(scene, scene.meshes[i].source));
    } catch (const GlowError& e) {
      throw GlowError("$.meshes[" + std::to_string(i) + "].source: " + e.what());
    }
  }
  timings_.meshesMs = millisecondsSince(start);
  // Drop cached meshes the scene no longer uses.
  std::erase_if(meshes_, [&](const CachedMesh& c) {
    for (const auto& m : next->geometry.meshes)
      if (m == c.mesh) return false;
    return true;
  });

  const std::vector<MeshInstance> instances = meshInstances(scene, next->geometry);
  auto surfaces = surfaces_.get(instances, timed(timings_.surfacesMs, [&] { return buildSurfaces(instances); }));

  std::vector<Material> materialKey;
  for (const SceneMesh& m : scene.meshes) materialKey.push_back(m.material);
  auto materials = materials_.get(materialKey, timed(timings_.materialsMs, [&] { return buildMaterials(materialKey); }));

  ViewKey viewKey{scene.camera, scene.render.width, scene.render.height};
  viewKey.camera.exposure_ev = 0.0;
  view_.get(viewKey, [] { return std::shared_ptr<const View>(); });

  EnvironmentKey environmentKey{scene.environment, scene.environment.image.empty() || scene.environment.studio
                                                       ? std::string()
                                                       : resolvePresetPath(scene, scene.environment.image)};
  auto environment = environment_.get(environmentKey, timed(timings_.environmentMs, [&] {
    return buildEnvironment(environmentKey.settings, environmentKey.imagePath);
  }));

  StrandsKey strandsKey{strandSources(scene, next->geometry), handDrawnCurves(scene)};
  next->strands = strands_.get(strandsKey, timed(timings_.strandsMs, [&] {
    return std::make_shared<const StrandSet>(generateStrands(strandsKey.meshes, strandsKey.handDrawn));
  }));

  GlowKey glowKey{strands_.version(), strandSettings(*next->strands, resolveDischarge(scene))};
  const GlowField* previousGlow = glow_.value().get();
  const bool sameCurves = previousGlow && glowSolvedOnStrands_ == strands_.version();
  next->glow = glow_.get(glowKey, timed(timings_.glowMs, [&]() -> std::shared_ptr<const GlowField> {
    if (sameCurves) {
      // Same curves, new physics: re-solve keeping the curves' geometry.
      auto glow = std::make_shared<GlowField>(*previousGlow);
      glow->resolve(glowKey.strandSettings);
      return glow;
    }
    std::vector<GlowStrandInput> inputs;
    inputs.reserve(next->strands->strands.size());
    for (size_t i = 0; i < next->strands->strands.size(); ++i)
      inputs.push_back({next->strands->strands[i].curve, glowKey.strandSettings[i]});
    return std::make_shared<const GlowField>(inputs);
  }));
  glowSolvedOnStrands_ = strands_.version();

  auto glowLight = glowLight_.get(glow_.version(), timed(timings_.glowLightMs, [&] { return buildGlowLight(next->glow); }));

  StageVersions& v = next->versions;
  v.surfaces = surfaces_.version();
  v.materials = materials_.version();
  v.view = view_.version();
  v.environment = environment_.version();
  v.glowLight = glowLight_.version();
  next->render = render_.get(RenderKey{v}, [&] {
    return assembleRenderScene(scene.camera, static_cast<int>(scene.render.width),
                               static_cast<int>(scene.render.height), surfaces, materials, environment, glowLight);
  });
  v.strands = strands_.version();
  v.glow = glow_.version();
  v.render = render_.version();
  timings_.renderMs = millisecondsSince(start);
  current_ = next;
  return next;
}

}  // namespace glow
