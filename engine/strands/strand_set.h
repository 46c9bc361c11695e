#pragma once
// All strands of a scene: generated ones on every mesh with a strand count, plus the explicit
// strands drawn by hand. First stage of the data flow after the Scene (DESIGN.md).
#include <cstdint>
#include <memory>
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

// The hand-drawn strands of Scene::strands.
std::vector<Strand> explicitStrands(const Scene& scene);

// Strands of the whole scene, meshes in order, then explicit strands.
StrandSet generateSceneStrands(const Scene& scene, const SceneGeometry& geometry);

}  // namespace glow
