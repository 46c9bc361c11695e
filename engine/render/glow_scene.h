#pragma once
// The glow of a Scene (DESIGN.md data flow: Scene -> StrandSet -> GlowField): every strand with
// its discharge settings resolved (the scene's "discharge" section, then the mesh's or the
// explicit strand's override on top), solved into a GlowField.
#include <string>
#include <vector>

#include "discharge/glow_field.h"
#include "scene/scene.h"
#include "strands/strand_set.h"

namespace glow {

// One input per strand of `strands`, in order. Throws GlowError if an override is invalid
// (it was validated when the preset was read, so only a hand-built Scene can get here).
std::vector<GlowStrandInput> glowStrandInputs(const Scene& scene, const StrandSet& strands);

// generateSceneStrands + glowStrandInputs + GlowField. Skipped strands and fallbacks are
// appended to `messages` when given.
GlowField makeGlowField(const Scene& scene, const SceneGeometry& geometry, std::vector<std::string>* messages = nullptr);

}  // namespace glow
