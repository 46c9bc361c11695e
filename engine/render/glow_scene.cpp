#include "render/glow_scene.h"

#include "pipeline/scene_glow.h"
#include "strands/strand_set.h"

namespace glow {

GlowField makeGlowField(const Scene& scene, const SceneGeometry& geometry, std::vector<std::string>* messages) {
  const StrandSet strands = generateSceneStrands(scene, geometry);
  if (messages) messages->insert(messages->end(), strands.messages.begin(), strands.messages.end());
  return GlowField(glowStrandInputs(strands, resolveDischarge(scene)));
}

}  // namespace glow
