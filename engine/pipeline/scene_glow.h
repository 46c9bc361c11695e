#pragma once
// From the scene's strands to the discharge solver's inputs: each strand's curve with its
// discharge settings resolved (scene section, then the mesh's override, then the explicit
// strand's override; MODEL.md section 2 "per scene with a per-mesh or per-strand override").
#include <string>
#include <vector>

#include "discharge/glow_field.h"
#include "scene/scene.h"
#include "strands/strand_set.h"

namespace glow {

// The settings of every mesh (index m) and every explicit strand (index i), resolved once.
struct ResolvedDischarge {
  std::vector<DischargeSettings> mesh;
  std::vector<DischargeSettings> explicitStrand;
};
ResolvedDischarge resolveDischarge(const Scene& scene);

std::vector<GlowStrandInput> glowStrandInputs(const StrandSet& strands, const ResolvedDischarge& discharge);

// The settings of each strand in StrandSet order (what GlowField::resolve takes).
std::vector<DischargeSettings> strandSettings(const StrandSet& strands, const ResolvedDischarge& discharge);

// The glow of a Scene in one call (Scene -> StrandSet -> GlowField), for one-shot users such as
// the tests and benchmarks; the editor and `glow render` go through StageCache, which runs the
// same stages with caching. Skipped strands and fallbacks are appended to `messages` when given.
GlowField makeGlowField(const Scene& scene, const SceneGeometry& geometry, std::vector<std::string>* messages = nullptr);

}  // namespace glow
