#pragma once
// Small scenes for the renderer tests, built in code (no files), and a helper that renders them.
#include <tbb/global_control.h>

#include <memory>

#include "io/preset.h"
#include "render/renderer.h"

namespace glow::testing {

inline SceneMesh sceneMesh(const std::string& name, ProceduralMesh source, Material material,
                           Transform transform = {}) {
  SceneMesh m;
  m.name = name;
  m.source = std::move(source);
  m.material = std::move(material);
  m.transform = transform;
  return m;
}

// A sphere of radius 1 at the origin seen by a pinhole camera, in a constant environment.
inline Scene furnaceScene(const Rgb& albedo, const Rgb& environment, int size = 24) {
  Scene s;
  s.camera.position = Vec3(0, 0, 4);
  s.camera.target = Vec3(0, 0, 0);
  s.camera.fov_deg = 30.0;
  s.environment.color = environment;
  s.render.width = s.render.height = size;
  s.render.max_depth = 16;
  s.meshes.push_back(sceneMesh("sphere", SphereMesh{1.0, 4}, DiffuseMaterial{albedo}));
  return s;
}

// The default-like look-development set: floor, metal box, glass sphere, under a sky gradient.
inline Scene materialsScene(int width = 32, int height = 24) {
  Scene s;
  s.camera.position = Vec3(0, 1.5, 5);
  s.camera.target = Vec3(0, 0.5, 0);
  s.environment.color = Rgb(0.8, 0.9, 1.0);
  s.render.width = width;
  s.render.height = height;
  s.render.max_depth = 6;
  s.meshes.push_back(sceneMesh("floor", PlaneMesh{Vec2(10, 10), 0}, DiffuseMaterial{Rgb(0.5)}));
  Transform box;
  box.translate = Vec3(-0.8, 0.5, 0);
  box.rotate_deg = Vec3(0, 30, 0);
  ConductorMaterial gold;
  gold.metal = "gold";
  gold.roughness = 0.4;
  s.meshes.push_back(sceneMesh("box", ChamferedBoxMesh{Vec3(1.0), 0.1}, gold, box));
  Transform ball;
  ball.translate = Vec3(0.8, 0.6, 0.3);
  s.meshes.push_back(sceneMesh("ball", SphereMesh{0.6, 3}, DielectricMaterial{1.5, 0.0, Rgb(1.0)}, ball));
  return s;
}

inline std::shared_ptr<const RenderScene> build(const Scene& scene) {
  return buildRenderScene(scene, loadSceneGeometry(scene));
}

// Renders `spp` samples per pixel in passes of `passSpp`, optionally on a limited thread count.
inline Film render(const Scene& scene, int spp, RendererOptions options, int passSpp = 0, int threads = 0) {
  std::unique_ptr<tbb::global_control> limit;
  if (threads > 0) limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, threads);
  const Renderer renderer(build(scene), options);
  Film film(static_cast<int>(scene.render.width), static_cast<int>(scene.render.height));
  if (passSpp <= 0) passSpp = spp;
  for (int done = 0; done < spp; done += passSpp) renderer.renderPass(film, std::min(passSpp, spp - done));
  return film;
}

inline Film render(const Scene& scene, int spp) { return render(scene, spp, rendererOptions(scene.render)); }

}  // namespace glow::testing
