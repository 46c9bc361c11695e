#pragma once
// All strands of a scene: generated ones on every mesh with a strand count, plus the explicit
// strands drawn by hand. First stage of the data flow after the Scene (DESIGN.md).
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "strands/bezier.h"
#include "strands/sharpness.h"

namespace glow {

struct Strand {
  CubicBezier curve;         // world space
  int32_t mesh = -1;         // index into Scene::meshes, or -1 for an explicit strand
  uint32_t root = 0;         // root vertex of that mesh (generated strands)
  int32_t explicit_index = -1;  // index into Scene::strands (explicit strands)
};

struct StrandSet {
  std::vector<Strand> strands;
  std::vector<std::string> messages;  // what was skipped or fell back, for the user
  // Per Scene::meshes entry: the world-space sharpness the roots were drawn from (null for
  // meshes without strands). The editor's heat map shows it.
  std::vector<std::shared_ptr<const SurfaceSharpness>> sharpness;
};

// Strands of one mesh. `worldMesh` is the mesh after its transform; `sharpness` its sharpness.
std::vector<Strand> generateMeshStrands(const TriangleMesh& worldMesh, const SurfaceSharpness& sharpness,
                                        const StrandSettings& settings, int32_t meshIndex,
                                        std::vector<std::string>& messages);

// What the strands of one mesh are a function of: its object-space geometry (the very mesh, not
// an equal copy), its transform and its strand settings.
struct StrandSource {
  std::shared_ptr<const TriangleMesh> mesh;
  Transform transform;
  StrandSettings settings;
  bool operator==(const StrandSource&) const = default;
};
std::vector<StrandSource> strandSources(const Scene& scene, const SceneGeometry& geometry);
std::vector<CubicBezier> handDrawnCurves(const Scene& scene);

// Strands of one StrandSource per Scene::meshes entry, meshes in order, then the hand-drawn
// curves (Scene::strands) as explicit strands: a pure function of its arguments.
StrandSet generateStrands(std::span<const StrandSource> meshes, std::span<const CubicBezier> handDrawn);

// generateStrands of the scene's meshes and hand-drawn strands.
StrandSet generateSceneStrands(const Scene& scene, const SceneGeometry& geometry);

}  // namespace glow
