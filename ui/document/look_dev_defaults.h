#pragma once
// Look-development defaults: what a new scene and a newly added mesh start as, so that neither is
// black on black, out of view, or growing strands at the wrong scale. Pure functions of scenes
// and meshes (no window), so they are unit-tested.
#include <string>

#include "scene/scene.h"

namespace glow::ui {

struct WorldBounds {
  Vec3 lo{kInfinity}, hi{-kInfinity};
  bool empty() const { return !(lo.x <= hi.x); }
  void extend(const WorldBounds& b);
  double diagonal() const { return empty() ? 0.0 : glm::length(hi - lo); }
};
WorldBounds worldBounds(const TriangleMesh& mesh, const Transform& transform);
// The meshes that grow strands (the look-dev subject), or every mesh when none does.
WorldBounds subjectBounds(const Scene& scene, const SceneGeometry& geometry);

// Whether all of `bounds` projects inside the film of `camera` at `aspect` (width / height).
bool inView(const CameraSettings& camera, double aspect, const WorldBounds& bounds);

// Nothing lights the scene: a constant environment darker than a dim room and nothing that
// glows (no mesh grows strands, no strand is drawn by hand).
bool sceneIsUnlit(const Scene& scene);

// The new-scene template (resources/new_scene.json: the built-in studio environment, a floor,
// a copper box growing strands) with its camera framed on the subject. Throws GlowError when
// the template cannot be read.
Scene newScene(const std::string& templatePath);

// Strands at the scale of the mesh they grow on: a tenth of its world bounding-box diagonal.
inline constexpr double kStrandLengthFraction = 0.1;

// A mesh as the Add menu and drag-and-drop add it: identity transform, an aluminium conductor,
// 200 strands of the default length for its size.
SceneMesh newMesh(std::string name, MeshSource source, const TriangleMesh& geometry);

// The procedural mesh kind named `name` (cube, chamfered_box, gear, ...) with its default
// parameters. Throws GlowError listing the kinds.
ProceduralMesh proceduralMeshOfKind(const std::string& name);

// `scene` with `mesh` (object-space `geometry`) added. When the new mesh is not wholly in view,
// the camera frames it (`framed`); when nothing lights the scene, the studio environment is
// switched on (`lit`). One undo step in the editor.
struct AddedMesh {
  Scene scene;
  bool framed = false;
  bool lit = false;
};
AddedMesh withAddedMesh(const Scene& scene, SceneMesh mesh, const TriangleMesh& geometry);

}  // namespace glow::ui
