#pragma once
// A small glowing scene for the command-line tests of wedges, tiles and --set: a chamfered box
// growing strands over a floor, 48x27, fast to solve and render.
#include <string>

#include "io/preset.h"

namespace glow::test {

inline Scene smallGlowPresetScene() {
  Scene s;
  s.render.width = 48;
  s.render.height = 27;
  s.render.max_depth = 3;
  s.render.spp = 2;
  s.render.seed = 5;
  SceneMesh floor;
  floor.name = "floor";
  floor.source = ProceduralMesh{PlaneMesh{}};
  floor.transform.translate = {0, -0.6, 0};
  s.meshes.push_back(floor);
  SceneMesh box;
  box.name = "box";
  box.source = ProceduralMesh{ChamferedBoxMesh{}};
  box.material = ConductorMaterial{};
  box.strands.count = 40;
  box.strands.length = 0.3;
  s.meshes.push_back(box);
  s.camera.position = {0, 0.8, 3.2};
  s.camera.target = {0, 0, 0};
  s.environment.color = {0.02, 0.02, 0.03};
  s.discharge.alpha0 = 100.0;
  s.discharge.ionization = IonizationSource::Direct;  // alpha0 as given (default.json's too)
  s.discharge.intensityScale = 3e-11;
  return s;
}

// Saves it as `path` and returns the path.
inline std::string writeSmallGlowPreset(const std::string& path) {
  savePreset(smallGlowPresetScene(), path);
  return path;
}

}  // namespace glow::test
