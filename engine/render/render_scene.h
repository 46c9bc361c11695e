#pragma once
// Everything the path tracer reads, built once per scene edit from the Scene value type and the
// solved GlowField (the Renderer stage of DESIGN.md's data flow): the surface BVH, one BSDF per
// mesh, the camera, the environment, the glow. Immutable once built, shared by the threads.
#include <memory>
#include <vector>

#include "render/bsdf.h"
#include "render/camera.h"
#include "render/embree_scene.h"
#include "render/environment.h"
#include "render/glow_light.h"
#include "scene/scene.h"

namespace glow {

struct RenderScene {
  int width = 0;
  int height = 0;
  Camera camera;
  std::shared_ptr<const EmbreeScene> surfaces;  // shared by scenes with the same meshes and transforms
  std::vector<Bsdf> bsdfs;  // one per Scene::meshes entry, indexed by SurfaceHit::mesh
  Environment environment = ConstantEnvironment{};
  std::shared_ptr<const GlowLight> glow;  // null: the scene has no (emitting) glow
};

// The scene's meshes in world space. A transform with negative determinant mirrors the mesh, so
// its triangles are re-wound to keep geometric normals pointing outwards.
std::vector<TriangleMesh> worldMeshes(const Scene& scene, const SceneGeometry& geometry);

// The surface BVH of the scene's meshes in world space: the part of a render scene that only
// mesh sources and transforms change (a wedge over discharge keys or materials builds it once).
std::shared_ptr<const EmbreeScene> buildSurfaces(const Scene& scene, const SceneGeometry& geometry);

// Resolution from scene.render; `glow` is the solved GlowField of the scene (or null for none);
// `surfaces`, when given, is buildSurfaces of the same meshes and transforms.
// Throws GlowError for an unusable camera, an unknown metal or an unreadable environment image.
std::shared_ptr<const RenderScene> buildRenderScene(const Scene& scene, const SceneGeometry& geometry,
                                                    std::shared_ptr<const GlowField> glow = nullptr,
                                                    std::shared_ptr<const EmbreeScene> surfaces = nullptr);

}  // namespace glow
