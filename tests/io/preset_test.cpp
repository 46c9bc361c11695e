// Presets: strict loading with errors that name the place, atomic saves, exact round trips.
#include "io/preset.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "io/atomic_file.h"
#include "io/mesh_file.h"
#include "support/test_paths.h"

namespace glow {
namespace {

using test::kDefaultPreset;

std::string minimalPreset(const std::string& extra) {
  return R"({"format": "glow-preset", "version": 1)" + (extra.empty() ? "" : ", " + extra) + "}";
}

// Parsing `text` must fail with a message containing every one of `needles`.
void expectError(const std::string& text, const std::vector<std::string>& needles) {
  try {
    parsePreset(text, "test.json", ".");
    ADD_FAILURE() << "expected an error for: " << text;
  } catch (const GlowError& e) {
    for (const auto& n : needles) EXPECT_NE(std::string(e.what()).find(n), std::string::npos) << "message: " << e.what() << "\nmissing: " << n;
  }
}


TEST(Preset, DefaultSceneLoadsWithAllItsMeshes) {
  const LoadedScene loaded = loadScene(kDefaultPreset);
  ASSERT_EQ(loaded.geometry.meshes.size(), loaded.scene.meshes.size());
  EXPECT_GE(loaded.scene.meshes.size(), 4u);
  for (const auto& m : loaded.geometry.meshes) EXPECT_FALSE(m->triangles.empty());
}

TEST(Preset, LoadSaveLoadRoundTripsExactly) {
  test::TempDir dir;
  const Scene first = readPresetFile(kDefaultPreset);
  const Scene saved = savePreset(first, dir.file("copy.json"));
  const Scene second = readPresetFile(dir.file("copy.json"));
  EXPECT_EQ(presetToJson(first), presetToJson(second));
  EXPECT_EQ(presetToText(saved), readTextFile(dir.file("copy.json")));
  // And once more through text, byte for byte.
  savePreset(second, dir.file("again.json"));
  EXPECT_EQ(readTextFile(dir.file("copy.json")), readTextFile(dir.file("again.json")));
}

TEST(Preset, SaveAsElsewhereKeepsMeshPathsPointingAtTheSameFiles) {
  test::TempDir dir;
  std::filesystem::create_directories(dir.path / "a" / "meshes");
  std::filesystem::create_directories(dir.path / "b" / "deeper");
  test::writeTextFile(dir.file("a/meshes/tri.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  test::writeTextFile(dir.file("a/scene.json"), minimalPreset(R"("meshes": [{"source": {"file": "meshes/tri.obj"}}])"));
  const LoadedScene a = loadScene(dir.file("a/scene.json"));
  savePreset(a.scene, dir.file("b/deeper/scene.json"));
  const LoadedScene b = loadScene(dir.file("b/deeper/scene.json"));
  EXPECT_EQ(std::get<MeshFile>(b.scene.meshes[0].source).path, "../../a/meshes/tri.obj");
  EXPECT_EQ(b.geometry.meshes[0]->positions, a.geometry.meshes[0]->positions);
}

TEST(PresetErrors, InvalidJsonNamesFileLineAndColumn) {
  expectError("{\n  \"format\": \"glow-preset\",\n  \"version\": 1,,\n}", {"test.json:3:", "invalid JSON"});
}

TEST(PresetErrors, UnknownKeyNamesItsPathAndTheAllowedKeys) {
  expectError(minimalPreset(R"("camera": {"fov": 40})"), {"test.json", "$.camera.fov", "unknown key", "fov_deg"});
  expectError(minimalPreset(R"("meshes": [{"source": {"procedural": "cube"}, "strands": {"cuont": 3}}])"), {"$.meshes[0].strands.cuont", "count"});
}

TEST(PresetErrors, WrongTypeNamesThePath) {
  expectError(minimalPreset(R"("render": {"spp": "many"})"), {"$.render.spp", "expected an integer", "\"many\""});
  expectError(minimalPreset(R"("camera": {"position": [0, 1]})"), {"$.camera.position", "array of 3 numbers"});
  expectError(minimalPreset(R"("meshes": {})"), {"$.meshes", "expected an array"});
}

TEST(PresetErrors, NonFiniteNumbersAreRejected) {
  // JSON has no NaN literal; an overflowing literal is the way Inf reaches a parser.
  expectError(minimalPreset(R"("camera": {"fov_deg": 1e999})"), {"test.json", "must be finite", "1e999"});
  expectError(minimalPreset(R"("camera": {"fov_deg": NaN})"), {"test.json:1:", "invalid JSON"});
}

TEST(PresetErrors, OutOfRangeValuesNameTheAllowedRange) {
  expectError(minimalPreset(R"("meshes": [{"source": {"procedural": "cube"}, "strands": {"threshold": -1}}])"),
              {"$.meshes[0].strands.threshold", "outside the allowed range", "[0, 1000]"});
  expectError(minimalPreset(R"("meshes": [{"source": {"procedural": "cube"}, "transform": {"scale": [1, 0, 1]}}])"), {"$.meshes[0].transform.scale[1]"});
}

TEST(PresetErrors, UnknownChoicesListTheAllowedOnes) {
  expectError(minimalPreset(R"("camera": {"projection": "fisheye"})"), {"$.camera.projection", "\"pinhole\""});
  expectError(minimalPreset(R"("meshes": [{"source": {"procedural": "teapot"}}])"), {"$.meshes[0].source.procedural", "\"gear\""});
  expectError(minimalPreset(R"("meshes": [{"source": {"procedural": "cube"}, "material": {"type": "conductor", "metal": "unobtainium"}}])"),
              {"$.meshes[0].material.metal", "copper"});
}

TEST(PresetErrors, MeshWithoutSourceIsAnError) {
  expectError(minimalPreset(R"("meshes": [{"name": "x"}])"), {"$.meshes[0].source", "\"procedural\": KIND"});
}

TEST(PresetErrors, FormatAndVersionAreChecked) {
  expectError(R"({"format": "something", "version": 1})", {"$.format", "glow-preset"});
  expectError(R"({"format": "glow-preset", "version": 7})", {"$.version", "version 7"});
}

TEST(PresetErrors, ExplicitStrandsNeedFourDistinctControlPoints) {
  expectError(minimalPreset(R"("strands": [{"points": [[0,0,0],[1,0,0],[2,0,0]]}])"), {"$.strands[0].points", "4 control points"});
  expectError(minimalPreset(R"("strands": [{"points": [[1,1,1],[1,1,1],[1,1,1],[1,1,1]]}])"), {"$.strands[0].points", "no length"});
}

TEST(PresetErrors, MissingMeshFileNamesTheSourceAndTheFile) {
  test::TempDir dir;
  test::writeTextFile(dir.file("scene.json"), minimalPreset(R"("meshes": [{"source": {"file": "nowhere.obj"}}])"));
  try {
    loadScene(dir.file("scene.json"));
    ADD_FAILURE() << "expected an error";
  } catch (const GlowError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("$.meshes[0].source"), std::string::npos) << what;
    EXPECT_NE(what.find("nowhere.obj: mesh file not found"), std::string::npos) << what;
  }
}

TEST(PresetErrors, MalformedMeshFileNamesItsLine) {
  test::TempDir dir;
  test::writeTextFile(dir.file("bad.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n");
  test::writeTextFile(dir.file("bad2.obj"), "v 0 0 0\nv 1 zero 0\n");
  test::writeTextFile(dir.file("bad.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n");
  test::writeTextFile(dir.file("bad.xyz"), "");
  auto message = [](const std::string& path) {
    try {
      loadMeshFile(path);
    } catch (const GlowError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(dir.file("bad.obj")).find("bad.obj:4: vertex index 9 is out of range"), std::string::npos);
  EXPECT_NE(message(dir.file("bad2.obj")).find("bad2.obj:2: expected a number, got \"zero\""), std::string::npos);
  EXPECT_NE(message(dir.file("bad.off")).find("bad.off:6: vertex index 3 is out of range"), std::string::npos);
  EXPECT_NE(message(dir.file("bad.xyz")).find("unsupported mesh format"), std::string::npos);
}

TEST(AtomicSave, AFailedWriteLeavesTheOldFileAndNoTemporaryFile) {
  test::TempDir dir;
  const std::string path = dir.file("scene.json");
  test::writeTextFile(path, "old contents");
  EXPECT_THROW(writeFileAtomically(path, [](std::ostream& out) {
                 out << "half of the new";
                 throw GlowError("interrupted");
               }),
               GlowError);
  EXPECT_EQ(readTextFile(path), "old contents");
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path), {}), 1);
}

TEST(AtomicSave, UnwritablePathIsAClearError) {
  try {
    savePreset(readPresetFile(kDefaultPreset), "/nonexistent-dir/scene.json");
    ADD_FAILURE() << "expected an error";
  } catch (const GlowError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/scene.json: the folder /nonexistent-dir does not exist"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace glow
