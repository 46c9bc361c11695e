// Typed discharge overrides (discharge/discharge_override.h): a struct of optionals that mirrors
// DischargeSettings' field list, compared with ==, applied without parsing, read and written
// through the same field list as the scene-wide section (io/discharge_preset.h).
#include "discharge/discharge_override.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "io/discharge_preset.h"
#include "io/preset.h"

namespace glow {
namespace {

DischargeOverride readOverride(const Json& json, const DischargeSettings& scene) {
  static const JsonSource source{"test.json"};
  ObjectReader reader(json, "$.meshes[0].discharge", source);
  return readDischargeOverride(reader, scene);
}

TEST(DischargeOverride, MirrorsEveryKeyOfTheSettings) {
  // zipFields throws when the two lists fall out of step (a key added to one only); every key
  // of DischargeSettings must be overridable, in the scene-wide reader's order.
  DischargeSettings settings;
  DischargeOverride override;
  std::vector<std::string> keys;
  EXPECT_NO_THROW(zipFields(settings, override, [&](const char* key, auto&, auto&, auto&&...) { keys.push_back(key); }));
  std::vector<std::string> expected;
  for (const FieldDoc& row : documentFields(DischargeSettings{})) expected.push_back(row.key.substr(0, row.key.find('.')));
  expected.erase(std::unique(expected.begin(), expected.end()), expected.end());
  EXPECT_EQ(keys, expected);
}

TEST(DischargeOverride, AppliesOnlyItsKeysAndComparesByValue) {
  DischargeSettings scene;
  scene.alpha0 = 7.0;
  scene.solver.steps = 32;
  DischargeOverride o;
  EXPECT_TRUE(o.empty());
  o.rootWidth = 2e-3;
  o.solver.integrator = Integrator::RK4;
  EXPECT_FALSE(o.empty());
  const DischargeSettings s = applyOverride(scene, o);
  EXPECT_EQ(s.rootWidth, 2e-3);
  EXPECT_EQ(s.solver.integrator, Integrator::RK4);
  EXPECT_EQ(s.alpha0, 7.0) << "a key the override does not set comes from the scene";
  EXPECT_EQ(s.solver.steps, 32) << "nested keys too";
  DischargeOverride same = o;
  EXPECT_EQ(same, o);
  same.rootWidth = 3e-3;
  EXPECT_NE(same, o);
  // The override between two settings is exactly what differs.
  EXPECT_EQ(overrideBetween(s, scene), o);
  EXPECT_TRUE(overrideBetween(scene, scene).empty());
}

TEST(DischargeOverride, ReadsValidatesAndWritesBackExactlyTheKeysWritten) {
  DischargeSettings scene;
  const Json written = {{"alpha0", 40.0}, {"solver", {{"steps", 64}}}, {"ion_density_profile", {{0.0, 1.0}, {1.0, 0.5}}}};
  const DischargeOverride o = readOverride(written, scene);
  EXPECT_EQ(o.alpha0, 40.0);
  EXPECT_EQ(o.solver.steps, 64);
  EXPECT_FALSE(o.solver.integrator.has_value());
  ASSERT_TRUE(o.ionDensityProfile.has_value());
  EXPECT_EQ(o.ionDensityProfile->size(), 2u);
  EXPECT_FALSE(o.gas.has_value());
  EXPECT_EQ(writeDischargeOverride(o), written);
  // Validated like the scene-wide section, the error naming the override's path.
  try {
    readOverride({{"root_width", -1.0}}, scene);
    FAIL();
  } catch (const GlowError& e) {
    EXPECT_NE(std::string(e.what()).find("$.meshes[0].discharge.root_width"), std::string::npos) << e.what();
  }
  EXPECT_THROW(readOverride({{"gas", "unobtainium"}}, scene), GlowError);
  EXPECT_THROW(readOverride({{"no_such_key", 1}}, scene), GlowError);
}

TEST(DischargeOverride, APresetRoundTripsItsOverrides) {
  const std::string text = R"({"format": "glow-preset", "version": 1,
    "meshes": [{"source": {"procedural": "cube"}, "discharge": {"gas": "argon", "saturation": 12}}],
    "strands": [{"points": [[0,0,0],[0,0,1],[0,0,2],[0,0,3]], "discharge": {"field": "uniform"}}]})";
  const Scene scene = parsePreset(text, "t.json", ".");
  EXPECT_EQ(scene.meshes[0].discharge_override.gas, "argon");
  EXPECT_EQ(scene.meshes[0].discharge_override.saturation, 12.0);
  EXPECT_EQ(scene.strands[0].discharge_override.field, FieldProfile::Uniform);
  const Json saved = presetToJson(scene);
  EXPECT_EQ(saved["meshes"][0]["discharge"], (Json{{"gas", "argon"}, {"saturation", 12.0}}));
  EXPECT_EQ(saved["strands"][0]["discharge"], (Json{{"field", "uniform"}}));
  EXPECT_EQ(parsePreset(presetToText(scene), "t.json", "."), scene);
}

}  // namespace
}  // namespace glow
