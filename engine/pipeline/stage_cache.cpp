#include "pipeline/stage_cache.h"

#include <algorithm>

#include "io/discharge_preset.h"
#include "io/mesh_file.h"
#include "io/preset.h"
#include "pipeline/scene_glow.h"

namespace glow {

namespace {

using Clock = std::chrono::steady_clock;
double millisecondsSince(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

}  // namespace

Json strandStageKey(const Scene& scene) {
  const Json preset = presetToJson(scene);
  Json key = {{"meshes", Json::array()}, {"strands", Json::array()}, {"base_dir", scene.base_dir}};
  for (const Json& m : preset["meshes"])
    key["meshes"].push_back({{"source", m["source"]}, {"transform", m["transform"]}, {"strands", m["strands"]}});
  for (const Json& s : preset["strands"]) key["strands"].push_back(s["points"]);
  return key;
}

Json dischargeStageKey(const Scene& scene) {
  Json key = {{"scene", writeDischarge(scene.discharge)}, {"meshes", Json::array()}, {"strands", Json::array()}};
  for (const SceneMesh& m : scene.meshes) key["meshes"].push_back(m.discharge_override);
  for (const ExplicitStrand& s : scene.strands) key["strands"].push_back(s.discharge_override);
  return key;
}

namespace {

bool sameSurfaceInputs(const Scene& a, const Scene& b) {
  if (a.meshes.size() != b.meshes.size()) return false;
  for (size_t i = 0; i < a.meshes.size(); ++i)
    if (!(a.meshes[i].source == b.meshes[i].source && a.meshes[i].transform == b.meshes[i].transform)) return false;
  return a.base_dir == b.base_dir;
}

bool sameRenderInputs(const Scene& a, const Scene& b) {
  if (a.meshes.size() != b.meshes.size()) return false;
  for (size_t i = 0; i < a.meshes.size(); ++i) {
    const SceneMesh &x = a.meshes[i], &y = b.meshes[i];
    if (!(x.source == y.source && x.transform == y.transform && x.material == y.material)) return false;
  }
  return a.camera == b.camera && a.environment == b.environment && a.render.width == b.render.width &&
         a.render.height == b.render.height && a.base_dir == b.base_dir;
}

}  // namespace

std::shared_ptr<const TriangleMesh> StageCache::meshFor(const Scene& scene, const MeshSource& source) {
  const auto* file = std::get_if<MeshFile>(&source);
  const std::string resolved = file ? resolvePresetPath(scene, file->path) : std::string();
  for (const CachedMesh& c : meshes_)
    if (c.source == source && c.resolvedPath == resolved) return c.mesh;
  ++counters_.meshLoads;
  auto mesh = std::make_shared<const TriangleMesh>(file ? loadMeshFile(resolved)
                                                        : buildProceduralMesh(std::get<ProceduralMesh>(source)));
  meshes_.push_back({source, resolved, mesh});
  return mesh;
}

std::shared_ptr<const SceneStages> StageCache::update(const Scene& scene) {
  auto next = std::make_shared<SceneStages>();
  next->scene = scene;
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    try {
      next->geometry.meshes.push_back(meshFor(scene, scene.meshes[i].source));
    } catch (const GlowError& e) {
      throw GlowError("$.meshes[" + std::to_string(i) + "].source: " + e.what());
    }
  }
  // Drop cached meshes the scene no longer uses.
  std::erase_if(meshes_, [&](const CachedMesh& c) {
    for (const auto& m : next->geometry.meshes)
      if (m == c.mesh) return false;
    return true;
  });

  const SceneStages* prev = current_.get();
  const bool strandsValid = prev && strandStageKey(prev->scene) == strandStageKey(scene);
  if (strandsValid) {
    next->strands = prev->strands;
    next->strandsVersion = prev->strandsVersion;
  } else {
    const auto t0 = Clock::now();
    next->strands = std::make_shared<const StrandSet>(generateSceneStrands(scene, next->geometry));
    next->strandsVersion = ++lastStrandsVersion_;
    timings_.strandsMs = millisecondsSince(t0);
    ++counters_.strandBuilds;
  }

  const Json dischargeKey = dischargeStageKey(scene);
  const auto cachedGlow = std::find_if(glowHistory_.begin(), glowHistory_.end(), [&](const CachedGlow& c) {
    return c.strandsVersion == next->strandsVersion && c.key == dischargeKey;
  });
  if (cachedGlow != glowHistory_.end()) {
    next->glow = cachedGlow->glow;
    next->glowVersion = cachedGlow->glowVersion;
  } else {
    const auto t0 = Clock::now();
    const ResolvedDischarge discharge = resolveDischarge(scene);
    if (strandsValid && prev->glow) {
      // Same curves, new physics: re-solve in place of rebuilding the geometry.
      auto glow = std::make_shared<GlowField>(*prev->glow);
      glow->resolve(strandSettings(*next->strands, discharge));
      next->glow = glow;
    } else {
      next->glow = std::make_shared<const GlowField>(glowStrandInputs(*next->strands, discharge));
    }
    next->glowVersion = ++lastGlowVersion_;
    timings_.glowMs = millisecondsSince(t0);
    ++counters_.glowSolves;
    glowHistory_.insert(glowHistory_.begin(), {next->strandsVersion, dischargeKey, next->glow, next->glowVersion});
    if (glowHistory_.size() > kGlowHistory) glowHistory_.pop_back();
  }

  if (prev && prev->surfaces && sameSurfaceInputs(prev->scene, scene)) {
    next->surfaces = prev->surfaces;
    next->surfacesVersion = prev->surfacesVersion;
  } else {
    next->surfaces = buildSurfaces(scene, next->geometry);
    next->surfacesVersion = ++lastSurfacesVersion_;
    ++counters_.surfaceBuilds;
  }

  if (prev && prev->render && prev->glowVersion == next->glowVersion && prev->surfacesVersion == next->surfacesVersion &&
      sameRenderInputs(prev->scene, scene)) {
    next->render = prev->render;
    next->renderVersion = prev->renderVersion;
  } else {
    const auto t0 = Clock::now();
    next->render = buildRenderScene(scene, next->geometry, next->glow, next->surfaces);
    next->renderVersion = ++lastRenderVersion_;
    timings_.renderMs = millisecondsSince(t0);
    ++counters_.renderBuilds;
  }
  current_ = next;
  return next;
}

}  // namespace glow
