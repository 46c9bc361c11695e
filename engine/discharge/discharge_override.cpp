#include "discharge/discharge_override.h"

namespace glow {

bool DischargeOverride::empty() const {
  return noOverrides<DischargeSettings>(*this) && !ionDensityProfile && !colour;
}

DischargeSettings applyOverride(const DischargeSettings& scene, const DischargeOverride& override) {
  DischargeSettings s = applyOverrides(scene, override);
  if (override.ionDensityProfile) s.ionDensityProfile = *override.ionDensityProfile;
  if (override.colour) s.colour = *override.colour;
  return s;
}

DischargeOverride overrideBetween(const DischargeSettings& resolved, const DischargeSettings& scene) {
  DischargeOverride o = overridesBetween<DischargeOverride>(resolved, scene);
  if (resolved.ionDensityProfile != scene.ionDensityProfile) o.ionDensityProfile = resolved.ionDensityProfile;
  if (resolved.colour != scene.colour) o.colour = resolved.colour;
  return o;
}

}  // namespace glow
