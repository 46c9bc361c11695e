#pragma once
// The Scene value type: everything a preset file says, and nothing derived from it
// (DESIGN.md data flow: preset -> Scene -> StrandSet -> GlowField -> Renderer -> Film).
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "discharge/discharge_override.h"
#include "discharge/discharge_settings.h"
#include "scene/camera_settings.h"
#include "scene/material.h"
#include "scene/procedural_mesh.h"
#include "scene/render_settings.h"
#include "scene/transform.h"
#include "scene/triangle_mesh.h"
#include "strands/bezier.h"
#include "strands/strand_settings.h"

namespace glow {

// A mesh file, the path as the preset wrote it (relative paths are relative to the preset).
struct MeshFile {
  std::string path;
  bool operator==(const MeshFile&) const = default;
};

using MeshSource = std::variant<MeshFile, ProceduralMesh>;

struct SceneMesh {
  std::string name;
  MeshSource source = ProceduralMesh{CubeMesh{}};
  Transform transform;
  Material material = DiffuseMaterial{};
  StrandSettings strands;
  // Discharge keys that replace the scene's (validated against it on load); empty when the mesh
  // uses the scene's settings.
  DischargeOverride discharge_override{};
  bool operator==(const SceneMesh&) const = default;
};

// A strand drawn by hand (a neon tube's column), in world space.
struct ExplicitStrand {
  CubicBezier curve;
  DischargeOverride discharge_override{};
  bool operator==(const ExplicitStrand&) const = default;
};

struct Scene {
  CameraSettings camera;
  EnvironmentSettings environment;
  std::vector<SceneMesh> meshes;
  std::vector<ExplicitStrand> strands;
  DischargeSettings discharge;
  RenderSettings render;
  // Directory relative paths are resolved against (the preset's folder); not saved.
  std::string base_dir = ".";
  // Value comparison, field by field: how the editor's undo tells an edit from a no-op.
  bool operator==(const Scene&) const = default;
};

// The meshes a Scene's sources produce, in object space, one per Scene::meshes entry.
struct SceneGeometry {
  std::vector<std::shared_ptr<const TriangleMesh>> meshes;
};

}  // namespace glow
