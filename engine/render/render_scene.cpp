#include "render/render_scene.h"

#include <utility>

#include "io/preset.h"

namespace glow {

std::vector<MeshInstance> meshInstances(const Scene& scene, const SceneGeometry& geometry) {
  std::vector<MeshInstance> out;
  out.reserve(scene.meshes.size());
  for (size_t i = 0; i < scene.meshes.size(); ++i) out.push_back({geometry.meshes[i], scene.meshes[i].transform});
  return out;
}

std::vector<TriangleMesh> worldMeshes(std::span<const MeshInstance> meshes) {
  std::vector<TriangleMesh> world;
  world.reserve(meshes.size());
  for (const MeshInstance& m : meshes) world.push_back(transformed(*m.mesh, m.transform.matrix()));
  return world;
}

std::vector<TriangleMesh> worldMeshes(const Scene& scene, const SceneGeometry& geometry) {
  return worldMeshes(meshInstances(scene, geometry));
}

std::shared_ptr<const EmbreeScene> buildSurfaces(std::span<const MeshInstance> meshes) {
  return std::make_shared<const EmbreeScene>(worldMeshes(meshes));
}

std::shared_ptr<const std::vector<Bsdf>> buildMaterials(std::span<const Material> materials) {
  auto bsdfs = std::make_shared<std::vector<Bsdf>>();
  bsdfs->reserve(materials.size());
  for (const Material& m : materials) bsdfs->push_back(makeBsdf(m));
  return bsdfs;
}

std::shared_ptr<const Environment> buildEnvironment(const EnvironmentSettings& settings, const std::string& imagePath) {
  return std::make_shared<const Environment>(makeEnvironment(settings, imagePath));
}

std::shared_ptr<const GlowLight> buildGlowLight(std::shared_ptr<const GlowField> glow) {
  if (!glow || !(glow->totalPower() > 0.0)) return nullptr;
  return std::make_shared<const GlowLight>(std::move(glow));
}

std::shared_ptr<const RenderScene> assembleRenderScene(const CameraSettings& camera, int width, int height,
                                                       std::shared_ptr<const EmbreeScene> surfaces,
                                                       std::shared_ptr<const std::vector<Bsdf>> materials,
                                                       std::shared_ptr<const Environment> environment,
                                                       std::shared_ptr<const GlowLight> glow) {
  auto rs = std::make_shared<RenderScene>();
  rs->width = width;
  rs->height = height;
  rs->camera = makeCamera(camera, width, height);
  rs->surfaces = std::move(surfaces);
  rs->materials = std::move(materials);
  rs->environment = std::move(environment);
  rs->glow = std::move(glow);
  return rs;
}

std::shared_ptr<const RenderScene> buildRenderScene(const Scene& scene, const SceneGeometry& geometry,
                                                    std::shared_ptr<const GlowField> glow) {
  std::vector<Material> materials;
  for (const SceneMesh& m : scene.meshes) materials.push_back(m.material);
  const std::string image =
      scene.environment.image.empty() ? std::string() : resolvePresetPath(scene, scene.environment.image);
  return assembleRenderScene(scene.camera, static_cast<int>(scene.render.width), static_cast<int>(scene.render.height),
                             buildSurfaces(meshInstances(scene, geometry)), buildMaterials(materials),
                             buildEnvironment(scene.environment, image), buildGlowLight(std::move(glow)));
}

}  // namespace glow
