#pragma once
// The project's default scene (resources/default.json) at a benchmark's film size, with its
// meshes: what the renderer benchmarks measure on and the denoiser references show.
#include <string>

#include "io/preset.h"

namespace glow::test {

inline LoadedScene loadDefaultScene(int width, int height) {
  LoadedScene loaded = loadScene(std::string(GLOW_RESOURCE_DIR) + "/default.json");
  loaded.scene.render.width = width;
  loaded.scene.render.height = height;
  return loaded;
}

}  // namespace glow::test
