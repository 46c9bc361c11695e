#pragma once
// The Scene value type: everything a preset file says, and nothing derived from it
// (DESIGN.md data flow: preset -> Scene -> StrandSet -> GlowField -> Renderer -> Film).
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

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
  // Discharge keys that differ from the scene's (a partial "discharge" object, already
  // validated against it); empty object when the mesh uses the scene's settings.
  nlohmann::json discharge_override = nlohmann::json::object();
};

// A strand drawn by hand (a neon tube's column), in world space.
struct ExplicitStrand {
  CubicBezier curve;
  nlohmann::json discharge_override = nlohmann::json::object();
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
};

// The meshes a Scene's sources produce, in object space, one per Scene::meshes entry.
struct SceneGeometry {
  std::vector<std::shared_ptr<const TriangleMesh>> meshes;
};

}  // namespace glow
