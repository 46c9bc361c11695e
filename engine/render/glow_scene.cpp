#include "render/glow_scene.h"

#include "io/discharge_preset.h"

namespace glow {

namespace {

DischargeSettings withOverride(const DischargeSettings& base, const Json& override, const std::string& where) {
  if (override.empty()) return base;
  const JsonSource source{"scene"};
  ObjectReader reader(override, where, source);
  return readDischarge(reader, base);
}

}  // namespace

std::vector<GlowStrandInput> glowStrandInputs(const Scene& scene, const StrandSet& strands) {
  // Resolve each mesh's and each explicit strand's settings once, not once per strand.
  std::vector<DischargeSettings> meshSettings;
  meshSettings.reserve(scene.meshes.size());
  for (size_t m = 0; m < scene.meshes.size(); ++m)
    meshSettings.push_back(withOverride(scene.discharge, scene.meshes[m].discharge_override,
                                        "$.meshes[" + std::to_string(m) + "].discharge"));
  std::vector<GlowStrandInput> inputs;
  inputs.reserve(strands.strands.size());
  for (const Strand& s : strands.strands) {
    if (s.mesh >= 0) {
      inputs.push_back({s.curve, meshSettings[static_cast<size_t>(s.mesh)]});
    } else {
      const ExplicitStrand& e = scene.strands[static_cast<size_t>(s.explicit_index)];
      inputs.push_back({s.curve, withOverride(scene.discharge, e.discharge_override,
                                              "$.strands[" + std::to_string(s.explicit_index) + "].discharge")});
    }
  }
  return inputs;
}

GlowField makeGlowField(const Scene& scene, const SceneGeometry& geometry, std::vector<std::string>* messages) {
  const StrandSet strands = generateSceneStrands(scene, geometry);
  if (messages) messages->insert(messages->end(), strands.messages.begin(), strands.messages.end());
  return GlowField(glowStrandInputs(scene, strands));
}

}  // namespace glow
