#pragma once
// Everything the path tracer reads, assembled from the stages of DESIGN.md's data flow: the
// surfaces' BVH, one BSDF per mesh, the camera and film size, the environment and the glow
// light. Each part is built by its own function below from its own inputs only, and shared
// between scenes that agree on those inputs, so a camera edit re-uses the BVH, the materials,
// the environment and the glow of the scene before it (pipeline/stage_cache.h keeps them).
// Immutable once built, shared by the render threads.
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "render/bsdf.h"
#include "render/camera.h"
#include "render/embree_scene.h"
#include "render/environment.h"
#include "render/glow_light.h"
#include "scene/scene.h"

namespace glow {

struct RenderScene {
  int width = 0;  // the film
  int height = 0;
  Camera camera;
  std::shared_ptr<const EmbreeScene> surfaces;
  std::shared_ptr<const std::vector<Bsdf>> materials;  // one per Scene::meshes entry
  std::shared_ptr<const Environment> environment;
  std::shared_ptr<const GlowLight> glow;  // null: the scene has no (emitting) glow

  const Bsdf& bsdf(uint32_t mesh) const { return (*materials)[mesh]; }  // by SurfaceHit::mesh
};

// ---- The stages ----------------------------------------------------------------------------

// One mesh of the scene as the surfaces stage sees it: its object-space geometry and transform.
struct MeshInstance {
  std::shared_ptr<const TriangleMesh> mesh;
  Transform transform;
  bool operator==(const MeshInstance&) const = default;  // the same geometry, not an equal copy
};
std::vector<MeshInstance> meshInstances(const Scene& scene, const SceneGeometry& geometry);

// The meshes in world space (scene/triangle_mesh.h transformed(): mirrored ones re-wound).
std::vector<TriangleMesh> worldMeshes(std::span<const MeshInstance> meshes);
std::vector<TriangleMesh> worldMeshes(const Scene& scene, const SceneGeometry& geometry);

std::shared_ptr<const EmbreeScene> buildSurfaces(std::span<const MeshInstance> meshes);
// Throws GlowError for an unknown metal.
std::shared_ptr<const std::vector<Bsdf>> buildMaterials(std::span<const Material> materials);
// `imagePath` is the resolved path of settings.image. Throws GlowError for an unreadable image.
std::shared_ptr<const Environment> buildEnvironment(const EnvironmentSettings& settings, const std::string& imagePath);
// Null when the glow emits nothing (or there is none).
std::shared_ptr<const GlowLight> buildGlowLight(std::shared_ptr<const GlowField> glow);

// The parts above and a camera with its film size (a camera's exposure is not among its inputs:
// it scales the displayed and written image, not what is traced).
std::shared_ptr<const RenderScene> assembleRenderScene(const CameraSettings& camera, int width, int height,
                                                       std::shared_ptr<const EmbreeScene> surfaces,
                                                       std::shared_ptr<const std::vector<Bsdf>> materials,
                                                       std::shared_ptr<const Environment> environment,
                                                       std::shared_ptr<const GlowLight> glow);

// Every stage at once, for one-shot users (tests, benchmarks). Resolution from scene.render;
// `glow` is the solved GlowField of the scene (or null for none). Throws GlowError for an
// unusable camera, an unknown metal or an unreadable environment image.
std::shared_ptr<const RenderScene> buildRenderScene(const Scene& scene, const SceneGeometry& geometry,
                                                    std::shared_ptr<const GlowField> glow = nullptr);

}  // namespace glow
