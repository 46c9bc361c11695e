#include "pipeline/stage_cache.h"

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

// ---- What each stage reads: two scenes with equal keys give equal stage outputs. ----------

bool sameStrandInputs(const Scene& a, const Scene& b) {
  if (a.meshes.size() != b.meshes.size() || a.strands.size() != b.strands.size()) return false;
  for (size_t i = 0; i < a.meshes.size(); ++i) {
    const SceneMesh &x = a.meshes[i], &y = b.meshes[i];
    if (!(x.source == y.source && x.transform == y.transform && x.strands == y.strands)) return false;
  }
  for (size_t i = 0; i < a.strands.size(); ++i)
    if (a.strands[i].curve.p != b.strands[i].curve.p) return false;
  return a.base_dir == b.base_dir;
}

bool sameDischargeInputs(const Scene& a, const Scene& b) {
  if (writeDischarge(a.discharge) != writeDischarge(b.discharge)) return false;
  for (size_t i = 0; i < a.meshes.size(); ++i)
    if (a.meshes[i].discharge_override != b.meshes[i].discharge_override) return false;
  for (size_t i = 0; i < a.strands.size(); ++i)
    if (a.strands[i].discharge_override != b.strands[i].discharge_override) return false;
  return true;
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
  const bool strandsValid = prev && sameStrandInputs(prev->scene, scene);
  if (strandsValid) {
    next->strands = prev->strands;
    next->strandsVersion = prev->strandsVersion;
  } else {
    const auto t0 = Clock::now();
    next->strands = std::make_shared<const StrandSet>(generateSceneStrands(scene, next->geometry));
    next->strandsVersion = (prev ? prev->strandsVersion : 0) + 1;
    timings_.strandsMs = millisecondsSince(t0);
    ++counters_.strandBuilds;
  }

  if (strandsValid && sameDischargeInputs(prev->scene, scene)) {
    next->glow = prev->glow;
    next->glowVersion = prev->glowVersion;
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
    next->glowVersion = (prev ? prev->glowVersion : 0) + 1;
    timings_.glowMs = millisecondsSince(t0);
    ++counters_.glowSolves;
  }

  if (prev && prev->render && prev->glowVersion == next->glowVersion && sameRenderInputs(prev->scene, scene)) {
    next->render = prev->render;
    next->renderVersion = prev->renderVersion;
  } else {
    const auto t0 = Clock::now();
    next->render = buildRenderScene(scene, next->geometry, next->glow);
    next->renderVersion = (prev ? prev->renderVersion : 0) + 1;
    timings_.renderMs = millisecondsSince(t0);
    ++counters_.renderBuilds;
  }
  current_ = next;
  return next;
}

}  // namespace glow
