#include "discharge/discharge_override.h"

namespace glow {

bool DischargeOverride::empty() const {
  return noOverrides<DischargeSettings>(*this) && !ionDensityProfile;
}

DischargeSettings applyOverride(const DischargeSettings& scene, const DischargeOverride& override) {
  DischargeSettings s = applyOverrides(scene, override);
  if (override.ionDensityProfile) s.ionDensityProfile = *override.ionDensityProfile;
  return s;
}

DischargeOverride overrideBetween(const DischargeSettings& resolved, const DischargeSettings& scene) {
  DischargeOverride o = overridesBetween<DischargeOverride>(resolved, scene);
  if (resolved.ionDensityProfile != scene.ionDensityProfile) o.ionDensityProfile = resolved.ionDensityProfile;
  return o;
}

}  // namespace glow
