#pragma once
// The glow of a Scene in one call (DESIGN.md data flow: Scene -> StrandSet -> GlowField), for
// one-shot users such as `glow render` and the tests; the editor goes through StageCache, which
// runs the same stages with caching.
#include <string>
#include <vector>

#include "discharge/glow_field.h"
#include "scene/scene.h"

namespace glow {

// generateSceneStrands, the resolved discharge settings (pipeline/scene_glow.h) and the solve.
// Skipped strands and fallbacks are appended to `messages` when given.
GlowField makeGlowField(const Scene& scene, const SceneGeometry& geometry, std::vector<std::string>* messages = nullptr);

}  // namespace glow
