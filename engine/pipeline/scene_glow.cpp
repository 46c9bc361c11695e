#include "pipeline/scene_glow.h"

#include "io/discharge_preset.h"

namespace glow {

namespace {

// An override object applied onto `base` by the same reader that validated it at load time.
DischargeSettings applyOverride(const nlohmann::json& override, const DischargeSettings& base, const std::string& where) {
  if (override.empty()) return base;
  const JsonSource source{"scene"};
  ObjectReader reader(override, where, source);
  return readDischarge(reader, base);
}

}  // namespace

ResolvedDischarge resolveDischarge(const Scene& scene) {
  ResolvedDischarge r;
  for (size_t m = 0; m < scene.meshes.size(); ++m)
    r.mesh.push_back(applyOverride(scene.meshes[m].discharge_override, scene.discharge,
                                   "$.meshes[" + std::to_string(m) + "].discharge"));
  for (size_t i = 0; i < scene.strands.size(); ++i)
    r.explicitStrand.push_back(applyOverride(scene.strands[i].discharge_override, scene.discharge,
                                             "$.strands[" + std::to_string(i) + "].discharge"));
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

}  // namespace glow
