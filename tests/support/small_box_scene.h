#pragma once
// The smallest scene with strands, for the tests of stages and threads that need a scene but not
// a particular look: a chamfered box growing `strands` strands of `length`, seen from the front
// at width x height with two bounces.
#include <cstdint>

#include "scene/scene.h"

namespace glow::test {

inline Scene smallBoxScene(int width, int height, int64_t strands, double length) {
  Scene s;
  s.render.width = width;
  s.render.height = height;
  s.render.max_depth = 2;
  SceneMesh box;
  box.source = ProceduralMesh{ChamferedBoxMesh{}};
  box.strands.count = strands;
  box.strands.length = length;
  s.meshes.push_back(box);
  s.camera.position = {0, 0.5, 3};
  s.camera.target = {0, 0, 0};
  return s;
}

}  // namespace glow::test
