// Preset edits through a JSON pointer (--set, the editor script's set, wedge points, Python's
// Scene.set): every error class of a preset load comes out of an edit too, with the edit named
// first and then the load's own JSON path and allowed range.
#include "io/preset_edit.h"

#include <gtest/gtest.h>

#include <fstream>

#include "io/atomic_file.h"
#include "support/test_paths.h"

namespace glow {
namespace {

using test::kDefaultPreset;

// Applying `assignment` ("POINTER=VALUE") to the default scene must fail with every needle in
// the message, the first being the --set label that names the pointer.
void expectEditError(const std::string& assignment, const std::vector<std::string>& needles) {
  const Scene scene = readPresetFile(kDefaultPreset);
  // An edit that does not parse is named as written; one that parses, as --set writes it back
  // (JSON values in nlohmann's compact form).
  std::string label = "--set " + assignment;
  try {
    const PresetEdit edit = parsePresetEdit(assignment);
    label = "--set " + edit.text();
    applyPresetEdits(scene, std::span<const PresetEdit>(&edit, 1));
    ADD_FAILURE() << "expected an error for --set " << assignment;
  } catch (const GlowError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(label, 0), 0u) << "the message does not start with " << label << ": " << what;
    for (const auto& n : needles) EXPECT_NE(what.find(n), std::string::npos) << "message: " << what << "\nmissing: " << n;
  }
}

Scene edited(const Scene& scene, const std::string& assignment) {
  const PresetEdit edit = parsePresetEdit(assignment);
  return applyPresetEdits(scene, std::span<const PresetEdit>(&edit, 1));
}

TEST(PresetEdit, SetsNumbersEnumsVectorsAndObjects) {
  const Scene base = readPresetFile(kDefaultPreset);
  EXPECT_EQ(edited(base, "/discharge/alpha0=30").discharge.alpha0, 30.0);
  EXPECT_EQ(edited(base, "/discharge/solver/integrator=rk4").discharge.solver.integrator, Integrator::RK4);
  EXPECT_EQ(edited(base, "/discharge/solver/integrator=\"rk4\"").discharge.solver.integrator, Integrator::RK4);
  EXPECT_EQ(edited(base, "/camera/position=[1, 2, 3]").camera.position, Vec3(1, 2, 3));
  EXPECT_EQ(edited(base, "/render/denoise=true").render.denoise, true);
  EXPECT_EQ(edited(base, "/render/seed=12").render.seed, 12u);
  // A key the writer leaves out when empty can be set, and is validated where it lands.
  const Scene mesh = edited(base, "/meshes/1/discharge/alpha0=10");
  EXPECT_EQ(mesh.meshes[1].discharge_override.alpha0, 10.0);
  // Everything else stays as it was.
  Json a = presetToJson(base), b = presetToJson(edited(base, "/discharge/alpha0=30"));
  b["discharge"]["alpha0"] = a["discharge"]["alpha0"];
  EXPECT_EQ(a, b);
  EXPECT_EQ(edited(base, "/discharge/alpha0=30").base_dir, base.base_dir);
}

TEST(PresetEdit, ValueTextIsJsonOrABareWord) {
  EXPECT_EQ(parseEditValue("30", "x"), Json(30));
  EXPECT_EQ(parseEditValue("1e-3", "x"), Json(1e-3));
  EXPECT_EQ(parseEditValue("euler", "x"), Json("euler"));
  EXPECT_EQ(parseEditValue("3d/gear.obj", "x"), Json("3d/gear.obj"));
  EXPECT_EQ(parseEditValue("[0, 1, 2]", "x"), Json::array({0, 1, 2}));
  EXPECT_THROW(parseEditValue("", "x"), GlowError);
  // text() writes what parsePresetEdit reads back as the same edit.
  for (const Json& v : {Json("rk4"), Json("30"), Json("[1"), Json(" padded"), Json(30), Json(0.1), Json::array({1, 2})}) {
    const PresetEdit e{"/a/b", v};
    EXPECT_EQ(parsePresetEdit(e.text()).value, v) << e.text();
  }
}

TEST(PresetEdit, DifferencesReplayedGiveTheOtherPreset) {
  const Scene a = readPresetFile(kDefaultPreset);
  Scene b = a;
  b.discharge.alpha0 = 42.0;
  b.camera.position = {1, 2, 3};
  b.meshes[2].strands.count = 17;
  b.meshes[1].discharge_override.alpha0 = 5.0;
  b.strands[0].curve.p[2] = {0.1, 0.2, 0.3};
  const std::vector<PresetEdit> edits = presetDifferences(presetToJson(a), presetToJson(b));
  std::vector<std::string> pointers;
  for (const PresetEdit& e : edits) pointers.push_back(e.pointer);
  EXPECT_EQ(pointers, (std::vector<std::string>{"/camera/position", "/discharge/alpha0", "/meshes/1/discharge",
                                                "/meshes/2/strands/count", "/strands/0/points"}));
  EXPECT_EQ(presetToJson(applyPresetEdits(a, edits)), presetToJson(b));
  EXPECT_TRUE(presetDifferences(presetToJson(a), presetToJson(a)).empty());
  // A mesh more or less: the mesh list as a whole.
  Scene c = a;
  c.meshes.pop_back();
  const std::vector<PresetEdit> fewer = presetDifferences(presetToJson(a), presetToJson(c));
  ASSERT_EQ(fewer.size(), 1u);
  EXPECT_EQ(fewer[0].pointer, "/meshes");
  EXPECT_EQ(presetToJson(applyPresetEdits(a, fewer)), presetToJson(c));
  // A removed override: the enclosing object.
  const std::vector<PresetEdit> back = presetDifferences(presetToJson(b), presetToJson(a));
  EXPECT_EQ(presetToJson(applyPresetEdits(b, back)), presetToJson(a));
}

// The load's error classes (tests/io/preset_test.cpp), each through an edit.
TEST(PresetEditErrors, InvalidJson) { expectEditError("/camera/position=[0, 1", {":1:", "invalid JSON"}); }

TEST(PresetEditErrors, UnknownKeyNamesItsPathAndTheAllowedKeys) {
  expectEditError("/camera/fov=40", {"$.camera.fov", "unknown key", "fov_deg"});
  expectEditError("/dischrge/alpha0=3", {"$.dischrge", "unknown key", "discharge"});
  expectEditError("/meshes/1/strands/cuont=3", {"$.meshes[1].strands.cuont", "count"});
}

TEST(PresetEditErrors, WrongType) {
  expectEditError("/render/spp=many", {"$.render.spp", "expected an integer", "\"many\""});
  expectEditError("/render/spp=2.5", {"$.render.spp", "expected an integer"});
  expectEditError("/camera/position=[0, 1]", {"$.camera.position", "array of 3 numbers"});
  expectEditError("/meshes=3", {"$.meshes", "expected an array"});
}

TEST(PresetEditErrors, NonFiniteNumbers) {
  expectEditError("/camera/fov_deg=1e999", {"must be finite", "1e999"});
  expectEditError("/camera/fov_deg=nan", {"$.camera.fov_deg", "expected a number"});
}

TEST(PresetEditErrors, OutOfRangeNamesTheAllowedRange) {
  expectEditError("/meshes/1/strands/threshold=-1", {"$.meshes[1].strands.threshold", "outside the allowed range", "[0, 1000]"});
  expectEditError("/meshes/1/transform/scale=[1, 0, 1]", {"$.meshes[1].transform.scale[1]"});
  expectEditError("/discharge/alpha0=-5", {"$.discharge.alpha0", "outside the allowed range"});
}

TEST(PresetEditErrors, UnknownChoicesListTheAllowedOnes) {
  expectEditError("/camera/projection=fisheye", {"$.camera.projection", "\"pinhole\""});
  expectEditError("/discharge/solver/integrator=rk5", {"$.discharge.solver.integrator", "\"rk4\""});
  expectEditError("/meshes/1/material/metal=unobtainium", {"$.meshes[1].material.metal", "copper"});
}

TEST(PresetEditErrors, StructureFormatAndGeometry) {
  expectEditError("/meshes/1/source={}", {"$.meshes[1].source", "\"procedural\": KIND"});
  expectEditError("/format=something", {"$.format", "glow-preset"});
  expectEditError("/version=7", {"$.version", "version 7"});
  expectEditError("/strands/0/points=[[0,0,0],[1,0,0],[2,0,0]]", {"$.strands[0].points", "4 control points"});
  expectEditError("/camera/target=[0, 2.2, 6.5]", {"$.camera", "coincide"});
}

TEST(PresetEditErrors, PointersThatNameNothing) {
  expectEditError("discharge/alpha0=3", {"not a JSON pointer"});
  expectEditError("/meshes/9/name=x", {"/meshes has", "elements", "no /meshes/9"});
  expectEditError("/meshes/one/name=x", {"is an array", "\"one\" is not an index"});
  expectEditError("/discharge/alpha0/x=1", {"/discharge/alpha0 is a number"});
  expectEditError("/discharge/alpha0", {"expected POINTER=VALUE"});
}

TEST(PresetEditErrors, MeshFilesNameTheEdit) {
  test::TempDir dir;
  std::ofstream(dir.file("bad.obj")) << "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n";
  const std::vector<PresetEdit> missing = {parsePresetEdit("/meshes/1/source={\"file\": \"nowhere.obj\"}")};
  try {
    loadScene(kDefaultPreset, missing);
    ADD_FAILURE() << "expected an error";
  } catch (const GlowError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("--set /meshes/1/source=", 0), 0u) << what;
    EXPECT_NE(what.find("$.meshes[1].source"), std::string::npos) << what;
    EXPECT_NE(what.find("nowhere.obj: mesh file not found"), std::string::npos) << what;
  }
  const std::vector<PresetEdit> malformed = {parsePresetEdit("/meshes/1/source/file=" + dir.file("bad.obj"))};
  try {
    loadScene(kDefaultPreset, malformed);
    ADD_FAILURE() << "expected an error";
  } catch (const GlowError& e) {
    // A source switched from procedural to a file keeps the procedural keys: the load says so.
    EXPECT_NE(std::string(e.what()).find("--set /meshes/1/source/file="), std::string::npos) << e.what();
  }
  const std::vector<PresetEdit> bad = {parsePresetEdit("/meshes/1/source={\"file\": \"" + dir.file("bad.obj") + "\"}")};
  try {
    loadScene(kDefaultPreset, bad);
    ADD_FAILURE() << "expected an error";
  } catch (const GlowError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.obj:4: vertex index 9 is out of range"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace glow
