#pragma once
// The project's default scene (resources/default.json) at a benchmark's film size, with its
// meshes: what every renderer benchmark measures on.
#include <string>

#include "io/preset.h"

namespace glow::bench {

inline LoadedScene loadDefaultScene(int width, int height) {
  LoadedScene loaded = loadScene(std::string(GLOW_RESOURCE_DIR) + "/default.json");
  loaded.scene.render.width = width;
  loaded.scene.render.height = height;
  return loaded;
}

}  // namespace glow::bench
