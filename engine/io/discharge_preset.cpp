#include "io/discharge_preset.h"

#include <algorithm>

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

// "colour": [r, g, b] linear sRGB, or null for the gas's; absent: `base`'s.
std::optional<Vec3> readColour(ObjectReader& reader, const std::optional<Vec3>& base) {
  const Json* value = reader.optional("colour");
  if (!value) return base;
  if (value->is_null()) return std::nullopt;
  const Vec3 c = readVec3(*value, reader.pathOf("colour"), Range{0.0, kColourComponentMax}, reader.source());
  if (!(std::max({c.x, c.y, c.z}) > 0.0))
    reader.fail("colour", "a colour needs a component above 0 (its scale does not matter: the brightness is the physics'); "
                          "null for the gas's colour");
  return c;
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
  s.colour = readColour(reader, base.colour);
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
  if (s.colour) out["colour"] = toJson(*s.colour);
  return out;
}

DischargeOverride readDischargeOverride(ObjectReader& reader, const DischargeSettings& scene) {
  const DischargeSettings resolved = readDischarge(reader, scene);
  DischargeOverride o;
  recordPresentFields(reader, resolved, o);
  if (reader.has("ion_density_profile")) o.ionDensityProfile = resolved.ionDensityProfile;
  if (reader.has("colour")) o.colour = resolved.colour;
  return o;
}

Json writeDischargeOverride(const DischargeOverride& o) {
  Json out = Json::object();
  writeOverrides<DischargeSettings>(o, out);
  if (o.ionDensityProfile) out["ion_density_profile"] = profileJson(*o.ionDensityProfile);
  if (o.colour) out["colour"] = *o.colour ? toJson(**o.colour) : Json(nullptr);
  return out;
}

}  // namespace glow
