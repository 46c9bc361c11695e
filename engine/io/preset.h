#pragma once
// Preset files (DESIGN.md "Files"): versioned JSON, strict on load, complete and atomic on save.
#include <string>

#include "scene/scene.h"

namespace glow {

inline constexpr const char* kPresetFormat = "glow-preset";
inline constexpr int kPresetVersion = 1;

// Parses preset text. `file` appears in error messages; `baseDir` resolves relative paths.
// Throws GlowError naming the JSON path and the allowed range; returns a complete Scene.
Scene parsePreset(const std::string& text, const std::string& file, const std::string& baseDir);
Scene readPresetFile(const std::string& path);

// Every key, explicitly, so a saved file documents itself and load -> save -> load round-trips.
Json presetToJson(const Scene& scene);
std::string presetToText(const Scene& scene);

// Atomic save. Relative mesh/image paths are rewritten so they still point at the same files
// when the preset moves to another folder; returns the scene as saved (base_dir updated).
Scene savePreset(const Scene& scene, const std::string& path);

// A scene together with its meshes: what "open" produces. Loads every mesh (or throws), so a
// failed open never leaves a half-loaded scene behind.
struct LoadedScene {
  Scene scene;
  SceneGeometry geometry;
};
LoadedScene loadScene(const std::string& presetPath);
SceneGeometry loadSceneGeometry(const Scene& scene);
// Mesh `index` of the scene; a GlowError names "$.meshes[index].source" and the file's problem.
std::shared_ptr<const TriangleMesh> loadSceneMesh(const Scene& scene, size_t index);

// Resolves a path written in a preset against the preset's folder.
std::string resolvePresetPath(const Scene& scene, const std::string& path);

}  // namespace glow
