#include "io/discharge_preset.h"

#include "core/field_visitors.h"
#include "discharge/gas.h"

namespace glow {

namespace {

const Range kProfileFactor{0.0, 1e6};

// [[u, factor], ...] with u strictly increasing in [0, 1].
std::vector<IonDensityKnot> readProfile(ObjectReader& reader, const std::vector<IonDensityKnot>& base) {
  if (!reader.has("ion_density_profile")) {
    reader.markKnown("ion_density_profile");
    return base;
  }
  const Json& array = reader.array("ion_density_profile");
  const std::string path = reader.pathOf("ion_density_profile");
  std::vector<IonDensityKnot> knots;
  for (size_t i = 0; i < array.size(); ++i) {
    const std::string where = path + "[" + std::to_string(i) + "]";
    const Json& knot = array[i];
    if (!knot.is_array() || knot.size() != 2)
      failAt(reader.source(), where, "expected [u, factor] with u = s / L in [0, 1]");
    const double u = readNumber(knot[0], where + "[0]", Range{0.0, 1.0}, reader.source());
    const double factor = readNumber(knot[1], where + "[1]", kProfileFactor, reader.source());
    if (!knots.empty() && !(u > knots.back().u))
      failAt(reader.source(), where + "[0]", "u must increase strictly along the profile");
    knots.push_back({u, factor});
  }
  return knots;
}

void checkGasName(ObjectReader& reader, const std::string& name) {
  const GasLibrary& gases = GasLibrary::builtin();
  if (gases.tryFind(name)) return;
  std::string known;
  for (const Gas& g : gases.gases()) known += (known.empty() ? "" : ", ") + ("\"" + g.name + "\"");
  reader.fail("gas", "unknown gas \"" + name + "\"; known gases are " + known);
}

}  // namespace

DischargeSettings readDischarge(ObjectReader& reader, const DischargeSettings& base) {
  DischargeSettings s = base;
  readFields(reader, s);
  checkGasName(reader, s.gas);
  s.ionDensityProfile = readProfile(reader, base.ionDensityProfile);
  reader.finish();
  return s;
}

namespace {

Json profileJson(const std::vector<IonDensityKnot>& knots) {
  Json profile = Json::array();
  for (const IonDensityKnot& k : knots) profile.push_back(Json::array({k.u, k.factor}));
  return profile;
}

}  // namespace

Json writeDischarge(const DischargeSettings& s) {
  Json out = Json::object();
  writeFields(s, out);
  out["ion_density_profile"] = profileJson(s.ionDensityProfile);
  return out;
}

DischargeOverride readDischargeOverride(ObjectReader& reader, const DischargeSettings& scene) {
  const DischargeSettings resolved = readDischarge(reader, scene);
  DischargeOverride o;
  recordPresentFields(reader, resolved, o);
  if (reader.has("ion_density_profile")) o.ionDensityProfile = resolved.ionDensityProfile;
  return o;
}

Json writeDischargeOverride(const DischargeOverride& o) {
  Json out = Json::object();
  writeOverrides<DischargeSettings>(o, out);
  if (o.ionDensityProfile) out["ion_density_profile"] = profileJson(*o.ionDensityProfile);
  return out;
}

}  // namespace glow
