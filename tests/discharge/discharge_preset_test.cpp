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
  const Json json = writeDischarge(s);
  EXPECT_EQ(writeDischarge(parse(json)), json);
  EXPECT_EQ(parse(json).ionDensityProfile, s.ionDensityProfile);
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

}  // namespace
}  // namespace glow
