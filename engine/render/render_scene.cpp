#include "render/render_scene.h"

#include <utility>

#include "io/preset.h"

namespace glow {

std::vector<TriangleMesh> worldMeshes(const Scene& scene, const SceneGeometry& geometry) {
  std::vector<TriangleMesh> meshes;
  meshes.reserve(scene.meshes.size());
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    const Mat4 toWorld = scene.meshes[i].transform.matrix();
    TriangleMesh world = transformed(*geometry.meshes[i], toWorld);
    if (glm::determinant(Mat3(toWorld)) < 0.0)
      for (auto& t : world.triangles) std::swap(t[1], t[2]);
    meshes.push_back(std::move(world));
  }
  return meshes;
}

std::shared_ptr<const EmbreeScene> buildSurfaces(const Scene& scene, const SceneGeometry& geometry) {
  return std::make_shared<const EmbreeScene>(worldMeshes(scene, geometry));
}

std::shared_ptr<const RenderScene> buildRenderScene(const Scene& scene, const SceneGeometry& geometry,
                                                    std::shared_ptr<const GlowField> glow,
                                                    std::shared_ptr<const EmbreeScene> surfaces) {
  auto rs = std::make_shared<RenderScene>();
  rs->width = static_cast<int>(scene.render.width);
  rs->height = static_cast<int>(scene.render.height);
  rs->camera = makeCamera(scene.camera, rs->width, rs->height);
  rs->surfaces = surfaces ? std::move(surfaces) : buildSurfaces(scene, geometry);
  rs->bsdfs.reserve(scene.meshes.size());
  for (const SceneMesh& m : scene.meshes) rs->bsdfs.push_back(makeBsdf(m.material));
  const std::string image =
      scene.environment.image.empty() ? std::string() : resolvePresetPath(scene, scene.environment.image);
  rs->environment = makeEnvironment(scene.environment, image);
  if (glow && glow->totalPower() > 0.0) rs->glow = std::make_shared<GlowLight>(std::move(glow));
  return rs;
}

}  // namespace glow
