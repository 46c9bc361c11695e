#include "document/look_dev_defaults.h"

#include <algorithm>
#include <optional>
#include <utility>

#include "io/preset.h"
#include "render/film_projection.h"
#include "scene/camera_moves.h"

namespace glow::ui {

void WorldBounds::extend(const WorldBounds& b) {
  lo = glm::min(lo, b.lo);
  hi = glm::max(hi, b.hi);
}

WorldBounds worldBounds(const TriangleMesh& mesh, const Transform& transform) {
  WorldBounds b;
  const Mat4 toWorld = transform.matrix();
  for (const Vec3& p : mesh.positions) {
    const Vec3 w = transformPoint(toWorld, p);
    b.lo = glm::min(b.lo, w);
    b.hi = glm::max(b.hi, w);
  }
  return b;
}

WorldBounds subjectBounds(const Scene& scene, const SceneGeometry& geometry) {
  WorldBounds subject, all;
  for (size_t m = 0; m < scene.meshes.size() && m < geometry.meshes.size(); ++m) {
    const WorldBounds b = worldBounds(*geometry.meshes[m], scene.meshes[m].transform);
    all.extend(b);
    if (scene.meshes[m].strands.count > 0) subject.extend(b);
  }
  return subject.empty() ? all : subject;
}

bool inView(const CameraSettings& settings, double aspect, const WorldBounds& bounds) {
  if (bounds.empty()) return true;
  const int height = 1000, width = std::max(1, static_cast<int>(height * aspect));
  const Camera camera = makeCamera(settings, width, height);
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 p((corner & 1) ? bounds.hi.x : bounds.lo.x, (corner & 2) ? bounds.hi.y : bounds.lo.y,
                 (corner & 4) ? bounds.hi.z : bounds.lo.z);
    const auto f = projectToFilm(camera, p);
    if (!f || f->film.x < 0.0 || f->film.x > 1.0 || f->film.y < 0.0 || f->film.y > 1.0) return false;
  }
  return true;
}

bool sceneIsUnlit(const Scene& scene) {
  const EnvironmentSettings& e = scene.environment;
  if (e.studio || !e.image.empty()) return false;
  const double radiance = e.intensity * std::max({e.color.x, e.color.y, e.color.z});
  if (radiance > 0.02) return false;
  for (const SceneMesh& m : scene.meshes)
    if (m.strands.count > 0) return false;
  return scene.strands.empty();
}

Scene newScene(const std::string& templatePath) {
  Scene scene = readPresetFile(templatePath);
  const WorldBounds subject = subjectBounds(scene, loadSceneGeometry(scene));
  if (!subject.empty()) scene.camera = frameBounds(scene.camera, subject.lo, subject.hi);
  return scene;
}

SceneMesh newMesh(std::string name, MeshSource source, const TriangleMesh& geometry) {
  SceneMesh mesh;
  mesh.name = std::move(name);
  mesh.source = std::move(source);
  mesh.material = ConductorMaterial{};
  mesh.strands.count = 200;
  const double diagonal = worldBounds(geometry, mesh.transform).diagonal();
  if (diagonal > 0.0) mesh.strands.length = kStrandLengthFraction * diagonal;
  return mesh;
}

namespace {

template <size_t... I>
std::optional<ProceduralMesh> kindNamed(const std::string& name, std::string& all, std::index_sequence<I...>) {
  std::optional<ProceduralMesh> found;
  auto check = [&](auto kind) {
    all += (all.empty() ? "" : ", ") + std::string(decltype(kind)::kName);
    if (name == decltype(kind)::kName) found = ProceduralMesh{kind};
  };
  (check(std::variant_alternative_t<I, ProceduralMesh>{}), ...);
  return found;
}

}  // namespace

ProceduralMesh proceduralMeshOfKind(const std::string& name) {
  std::string all;
  if (auto kind = kindNamed(name, all, std::make_index_sequence<std::variant_size_v<ProceduralMesh>>{})) return *kind;
  throw GlowError("unknown procedural mesh \"" + name + "\"; the kinds are " + all);
}

AddedMesh withAddedMesh(const Scene& scene, SceneMesh mesh, const TriangleMesh& geometry) {
  AddedMesh out{scene};
  const WorldBounds bounds = worldBounds(geometry, mesh.transform);
  const double aspect = double(scene.render.width) / double(scene.render.height);
  if (!inView(scene.camera, aspect, bounds)) {
    out.scene.camera = frameBounds(scene.camera, bounds.lo, bounds.hi);
    out.framed = true;
  }
  if (sceneIsUnlit(scene)) {
    out.scene.environment.studio = true;
    out.lit = true;
  }
  out.scene.meshes.push_back(std::move(mesh));
  return out;
}

}  // namespace glow::ui
