#include "discharge/discharge_settings.h"

#include <algorithm>

namespace glow {

const char* unusedBecause(const DischargeSettings& s, std::string_view key) {
  if (key.starts_with("solver/")) return unusedBecause(s.solver, key.substr(7));
  const bool townsend = s.ionization == IonizationSource::Townsend;
  if (townsend && (key == "alpha0" || key == "kappa" || key == "eta"))
    return "ionization is townsend: alpha0, kappa and eta come from the gas's A, B and attachment at the pressure "
           "and root field (set ionization to direct to give them)";
  if (!townsend && (key == "pressure" || key == "root_field"))
    return "ionization is direct: only townsend ionisation reads the pressure and the root field";
  if (s.field == FieldProfile::Uniform && key == "falloff_length")
    return "field is uniform: only the tip field falls off";
  return nullptr;
}

}  // namespace glow

namespace glow {

Vec3 emissionColour(const DischargeSettings& settings, const Vec3& gasColour) {
  if (!settings.colour) return gasColour;
  const Vec3& c = *settings.colour;
  const double peak = std::max({c.x, c.y, c.z});
  return peak > 0.0 ? c / peak : gasColour;  // readDischarge refuses an all-zero colour
}

}  // namespace glow
