// The preset's discharge section (engine/io/discharge_preset.cpp): every key round-trips, and
// strict errors name the JSON path.
#include <gtest/gtest.h>

#include "io/discharge_preset.h"

namespace glow {
namespace {

DischargeSettings parse(const Json& json, const DischargeSettings& base = {}) {
  static const JsonSource source{"test.json"};
  ObjectReader reader(json, "$.discharge", source);
  return readDischarge(reader, base);
}

std::string errorOf(const Json& json) {
  try {
    parse(json);
  } catch (const GlowError& e) {
    return e.what();
  }
  return "";
}

TEST(DischargePreset, EmptySectionGivesTheDefaults) {
  const DischargeSettings s = parse(Json::object());
  EXPECT_EQ(writeDischarge(s), writeDischarge(DischargeSettings{}));
}

TEST(DischargePreset, EveryKeyRoundTrips) {
  DischargeSettings s;
  s.gas = "argon";
  s.ionization = IonizationSource::Direct;
  s.pressure = 500.0;
  s.rootField = 2e5;
  s.alpha0 = 123.0;
  s.kappa = 0.5;
  s.eta = 3.0;
  s.beta = 1e-12;
  s.ionDensity = 1e16;
  s.ionDensityProfile = {{0.0, 1.0}, {0.5, 2.0}, {1.0, 0.0}};
  s.diffusion = 0.3;
  s.driftSpeed = 2e4;
  s.field = FieldProfile::Uniform;
  s.falloffLength = 0.5;
  s.rootCurrent = 7.0;
  s.rootWidth = 2e-3;
  s.cutoff = 1e-4;
  s.saturation = 15.0;
  s.intensityScale = 2.0;
  s.solver = {Integrator::RK4, 100, 1e-8, 1e-3, EvaluationMode::PointWise, StabilityPolicy::Raw};
  s.colour = Vec3(2.0, 0.5, 0.0);
  const Json json = writeDischarge(s);
  EXPECT_EQ(writeDischarge(parse(json)), json);
  EXPECT_EQ(parse(json).ionDensityProfile, s.ionDensityProfile);
  EXPECT_EQ(parse(json).colour, s.colour);
}

TEST(DischargePreset, OverrideKeepsTheBaseForAbsentKeys) {
  DischargeSettings scene;
  scene.gas = "xenon";
  scene.solver.steps = 77;
  const DischargeSettings o = parse(Json{{"eta", 5.0}, {"solver", {{"integrator", "rk45"}}}}, scene);
  EXPECT_EQ(o.gas, "xenon");
  EXPECT_EQ(o.eta, 5.0);
  EXPECT_EQ(o.solver.steps, 77);
  EXPECT_EQ(o.solver.integrator, Integrator::DormandPrince45);
}

TEST(DischargePreset, StrictErrorsNameThePath) {
  EXPECT_NE(errorOf(Json{{"bogus", 1}}).find("$.discharge.bogus"), std::string::npos);
  EXPECT_NE(errorOf(Json{{"cutoff", 2.0}}).find("$.discharge.cutoff"), std::string::npos);
  EXPECT_NE(errorOf(Json{{"gas", "unobtainium"}}).find("known gases"), std::string::npos);
  EXPECT_NE(errorOf(Json{{"solver", {{"integrator", "leapfrog"}}}}).find("$.discharge.solver.integrator"),
            std::string::npos);
  EXPECT_NE(errorOf(Json{{"solver", {{"steps", 0}}}}).find("steps"), std::string::npos);
  EXPECT_NE(errorOf(Json{{"ion_density_profile", {{0.5, 1.0}, {0.2, 1.0}}}}).find("increase"),
            std::string::npos);
  EXPECT_NE(errorOf(Json{{"drift_speed", 0.0}}).find("drift_speed"), std::string::npos);
}

// discharge.colour (issue 15): an artist's colour instead of the gas's, optional; an override
// may set one or go back to the gas's with null; a colour without any component above zero, or
// out of range, is refused with its path.
TEST(DischargePreset, TheColourIsOptionalAnOverrideCanSetOrClearItAndBlackIsRefused) {
  EXPECT_FALSE(parse(Json::object()).colour) << "absent: the gas's colour";
  EXPECT_FALSE(writeDischarge(DischargeSettings{}).contains("colour")) << "and not written";
  EXPECT_EQ(parse(Json{{"colour", {0.2, 0.4, 1.0}}}).colour, Vec3(0.2, 0.4, 1.0));
  EXPECT_FALSE(parse(Json{{"colour", nullptr}}).colour);
  const std::string black = errorOf(Json{{"colour", {0.0, 0.0, 0.0}}});
  EXPECT_NE(black.find("$.discharge.colour"), std::string::npos) << black;
  EXPECT_NE(black.find("a component above 0"), std::string::npos) << black;
  const std::string negative = errorOf(Json{{"colour", {1.0, -1.0, 0.0}}});
  EXPECT_NE(negative.find("$.discharge.colour[1]"), std::string::npos) << negative;
  EXPECT_NE(errorOf(Json{{"colour", "red"}}).find("$.discharge.colour"), std::string::npos);

  DischargeSettings scene;
  scene.colour = Vec3(1.0, 0.0, 0.0);
  static const JsonSource source{"test.json"};
  auto overrideOf = [&](const Json& json) {
    ObjectReader reader(json, "$.meshes[0].discharge", source);
    return readDischargeOverride(reader, scene);
  };
  const DischargeOverride keeps = overrideOf(Json::object());
  EXPECT_TRUE(keeps.empty());
  EXPECT_EQ(applyOverride(scene, keeps).colour, scene.colour);
  const DischargeOverride clears = overrideOf(Json{{"colour", nullptr}});
  EXPECT_FALSE(clears.empty());
  EXPECT_FALSE(applyOverride(scene, clears).colour) << "null in an override: back to the gas's colour";
  EXPECT_EQ(writeDischargeOverride(clears), (Json{{"colour", nullptr}}));
  const DischargeOverride blue = overrideOf(Json{{"colour", {0.0, 0.0, 3.0}}});
  EXPECT_EQ(applyOverride(scene, blue).colour, Vec3(0.0, 0.0, 3.0));
  // overrideBetween finds the colour as the one difference, both ways.
  EXPECT_EQ(overrideBetween(applyOverride(scene, blue), scene), blue);
  EXPECT_EQ(overrideBetween(applyOverride(scene, clears), scene), clears);
}

}  // namespace
}  // namespace glow
