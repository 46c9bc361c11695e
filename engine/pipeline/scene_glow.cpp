#include "pipeline/scene_glow.h"

#include "discharge/discharge_override.h"

namespace glow {

ResolvedDischarge resolveDischarge(const Scene& scene) {
  ResolvedDischarge r;
  for (size_t m = 0; m < scene.meshes.size(); ++m)
    r.mesh.push_back(applyOverride(scene.discharge, scene.meshes[m].discharge_override));
  for (size_t i = 0; i < scene.strands.size(); ++i)
    r.explicitStrand.push_back(applyOverride(scene.discharge, scene.strands[i].discharge_override));
  return r;
}

std::vector<DischargeSettings> strandSettings(const StrandSet& set, const ResolvedDischarge& d) {
  // Refused before a copy of the settings exists for every strand (10^7 strands: gigabytes).
  GlowField::requireMemoryFor(set.strands, [&](const Strand& s) -> const DischargeSettings& {
    return s.mesh >= 0 ? d.mesh[s.mesh] : d.explicitStrand[s.explicit_index];
  });
  std::vector<DischargeSettings> out;
  out.reserve(set.strands.size());
  for (const Strand& s : set.strands) out.push_back(s.mesh >= 0 ? d.mesh[s.mesh] : d.explicitStrand[s.explicit_index]);
  return out;
}

std::vector<GlowStrandInput> glowStrandInputs(const StrandSet& set, const ResolvedDischarge& d) {
  const std::vector<DischargeSettings> settings = strandSettings(set, d);
  std::vector<GlowStrandInput> out;
  out.reserve(set.strands.size());
  for (size_t i = 0; i < set.strands.size(); ++i) out.push_back({set.strands[i].curve, settings[i]});
  return out;
}

GlowField makeGlowField(const Scene& scene, const SceneGeometry& geometry, std::vector<std::string>* messages) {
  const StrandSet strands = generateSceneStrands(scene, geometry);
  if (messages) messages->insert(messages->end(), strands.messages.begin(), strands.messages.end());
  return GlowField(glowStrandInputs(strands, resolveDischarge(scene)));
}

}  // namespace glow
