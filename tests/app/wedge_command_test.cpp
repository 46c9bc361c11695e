// `glow wedge` and `glow wedge-merge`, run as a user runs them: every point's EXR with its whole
// preset, wedge.json, the contact sheet; shards that merge into the unsharded wedge bit for bit;
// a missing shard named; a bad value refused before anything renders.
#include <gtest/gtest.h>

#include <algorithm>

#include <OpenImageIO/imageio.h>

#include <filesystem>

#include "io/atomic_file.h"
#include "io/preset.h"
#include "render/image_output.h"
#include "support/run_command.h"
#include "support/test_paths.h"
#include "support/wedge_scene.h"

namespace glow {
namespace {

namespace fs = std::filesystem;

const std::string kAxes = " --vary /discharge/alpha0=20,60,180 --vary /discharge/solver/integrator=euler,rk4";

std::string wedge(const std::string& preset, const std::string& extra) {
  return test::cli() + " wedge " + preset + kAxes + " --resolution 32x18 --spp 2 " + extra;
}

Json readJson(const std::string& path) { return Json::parse(readTextFile(path)); }

// wedge.json without what depends on the run: times, and which stages a point could reuse
// (a shard starts from an empty cache).
Json withoutRunDetails(Json manifest) {
  for (Json& p : manifest["points"]) {
    p.erase("seconds");
    p.erase("stages");
    p["solver"].erase("solve_ms");
  }
  return manifest;
}

TEST(WedgeCommand, ProductWritesEveryPointTheManifestAndTheSheet) {
  test::TempDir dir;
  const std::string preset = test::writeSmallGlowPreset(dir.file("scene.json"));
  const auto r = test::runCommand(wedge(preset, "-o " + dir.file("w")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Json m = readJson(dir.file("w/wedge.json"));
  EXPECT_EQ(m["plan"]["point_count"], 6);
  EXPECT_EQ(m["plan"]["combination"], "product");
  ASSERT_EQ(m["plan"]["axes"].size(), 2u);
  EXPECT_EQ(m["plan"]["axes"][0]["pointer"], "/discharge/alpha0");
  EXPECT_EQ(m["plan"]["axes"][1]["values"], Json::array({"euler", "rk4"}));
  ASSERT_EQ(m["points"].size(), 6u);
  double previousPower = 0.0;
  for (size_t i = 0; i < 6; ++i) {
    const Json& p = m["points"][i];
    EXPECT_EQ(p["index"], i);
    EXPECT_EQ(p["file"], "point-000" + std::to_string(i) + ".exr");
    EXPECT_EQ(p["spp"], 2);
    EXPECT_EQ(p["samples"], 32 * 18 * 2);
    EXPECT_EQ(p["edits"]["/discharge/alpha0"], m["plan"]["axes"][0]["values"][i / 2]);
    EXPECT_EQ(p["edits"]["/discharge/solver/integrator"], m["plan"]["axes"][1]["values"][i % 2]);
    EXPECT_EQ(p["label"], "alpha0=" + m["plan"]["axes"][0]["values"][i / 2].dump() + "  integrator=" +
                              m["plan"]["axes"][1]["values"][i % 2].get<std::string>());
    EXPECT_GT(p["solver"]["strands"].get<int>(), 0);
    EXPECT_TRUE(p["solver"].contains("flags"));
    EXPECT_TRUE(p["seconds"].is_number());
    // Every point re-solves; only the first builds strands and the BVH.
    EXPECT_EQ(p["stages"]["glow"], "solved");
    EXPECT_EQ(p["stages"]["strands"], i == 0 ? "built" : "reused");
    EXPECT_EQ(p["stages"]["surfaces"], i == 0 ? "built" : "reused");
    // More ionisation, more light: the solve's total power grows with alpha0.
    if (i % 2 == 1) {
      const double power = p["solver"]["total_power"];
      EXPECT_GT(power, previousPower);
      previousPower = power;
    }
    // The EXR carries the point's whole preset.
    const ExrFilm exr = readExr(dir.file("w/" + p["file"].get<std::string>()));
    EXPECT_EQ(exr.film.width, 32);
    const Scene s = parsePreset(exr.presetJson, "exr", ".");
    EXPECT_EQ(s.discharge.alpha0, p["edits"]["/discharge/alpha0"].get<double>());
    EXPECT_EQ(presetToJson(s)["discharge"]["solver"]["integrator"], p["edits"]["/discharge/solver/integrator"]);
    EXPECT_EQ(s.render.width, 32);
    EXPECT_EQ(exr.attribute("glow:wedge_point"), std::to_string(i));
  }
  // The sheet: a header, 2 columns (integrator) of 3 rows (alpha0), each cell 32x18 + its label.
  auto in = OIIO::ImageInput::open(dir.file("w/sheet.png"));
  ASSERT_TRUE(in);
  EXPECT_GE(in->spec().width, 2 * 96);
  EXPECT_GE(in->spec().height, 3 * 18 + 60);
  EXPECT_EQ(in->spec().nchannels, 3);
}

// A preset that denoises gives denoised points, written as glow render writes them: Combined the
// denoised image, Noisy Image the raw one, glow:denoiser saying which denoiser.
TEST(WedgeCommand, ADenoisingPresetGivesDenoisedPoints) {
  test::TempDir dir;
  const std::string preset = test::writeSmallGlowPreset(dir.file("scene.json"));
  const auto r = test::runCommand(wedge(preset, "--set /render/denoise=true -o " + dir.file("w")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (int i = 0; i < 6; ++i) {
    const ExrFilm point = readExr(dir.file("w/point-000" + std::to_string(i) + ".exr"));
    EXPECT_EQ(point.attribute("glow:denoiser"), "builtin") << i;
    ASSERT_EQ(point.denoised.size(), point.film.beauty.size()) << i;
    EXPECT_FALSE(std::equal(point.denoised.begin(), point.denoised.end(), point.film.beauty.begin()))
        << "point " << i << " was not denoised";
  }
}

TEST(WedgeCommand, ZipPairsTheValuesAndLinLogExpand) {
  test::TempDir dir;
  const std::string preset = test::writeSmallGlowPreset(dir.file("scene.json"));
  const auto r = test::runCommand(test::cli() + " wedge " + preset +
                                  " --vary /discharge/alpha0=log:10:1000:3 --vary /camera/exposure_ev=lin:-1:1:3 --zip "
                                  "--resolution 16x9 --spp 1 -o " + dir.file("z"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const Json m = readJson(dir.file("z/wedge.json"));
  ASSERT_EQ(m["points"].size(), 3u);
  const std::vector<std::pair<double, double>> expected = {{10, -1}, {100, 0}, {1000, 1}};
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_DOUBLE_EQ(m["points"][i]["edits"]["/discharge/alpha0"].get<double>(), expected[i].first);
    EXPECT_DOUBLE_EQ(m["points"][i]["edits"]["/camera/exposure_ev"].get<double>(), expected[i].second);
  }
  EXPECT_TRUE(fs::exists(dir.file("z/sheet.png")));
}

TEST(WedgeCommand, ShardsMergeIntoTheUnshardedWedgeBitForBit) {
  test::TempDir dir;
  const std::string preset = test::writeSmallGlowPreset(dir.file("scene.json"));
  auto r = test::runCommand(wedge(preset, "-o " + dir.file("whole")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Shards 0 and 1 in one directory, 2 and 3 in another, merged into a third.
  for (int i = 0; i < 4; ++i) {
    r = test::runCommand(wedge(preset, "--shard " + std::to_string(i) + "/4 --threads " + std::to_string(1 + i % 2) +
                                           " -o " + dir.file(i < 2 ? "a" : "b")));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  EXPECT_TRUE(fs::exists(dir.file("a/wedge-shard-1-of-4.json")));
  EXPECT_FALSE(fs::exists(dir.file("a/wedge.json")));
  r = test::runCommand(test::cli() + " wedge-merge " + dir.file("a") + " " + dir.file("b") + " -o " + dir.file("merged"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (int i = 0; i < 6; ++i) {
    const std::string name = "point-000" + std::to_string(i) + ".exr";
    EXPECT_EQ(readTextFile(dir.file("whole/" + name)), readTextFile(dir.file("merged/" + name))) << name;
  }
  EXPECT_EQ(readTextFile(dir.file("whole/sheet.png")), readTextFile(dir.file("merged/sheet.png")));
  EXPECT_EQ(withoutRunDetails(readJson(dir.file("whole/wedge.json"))),
            withoutRunDetails(readJson(dir.file("merged/wedge.json"))));
  // All shards in one directory merge in place too.
  for (int i = 0; i < 2; ++i)
    ASSERT_EQ(test::runCommand(wedge(preset, "--shard " + std::to_string(i) + "/2 -o " + dir.file("c"))).exit_code, 0);
  r = test::runCommand(test::cli() + " wedge-merge " + dir.file("c"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(readTextFile(dir.file("whole/sheet.png")), readTextFile(dir.file("c/sheet.png")));
}

TEST(WedgeCommand, AMissingShardIsNamed) {
  test::TempDir dir;
  const std::string preset = test::writeSmallGlowPreset(dir.file("scene.json"));
  for (int i : {0, 1, 3})
    ASSERT_EQ(test::runCommand(wedge(preset, "--shard " + std::to_string(i) + "/4 -o " + dir.file("w"))).exit_code, 0);
  auto r = test::runCommand(test::cli() + " wedge-merge " + dir.file("w"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  // Shard 2 of 4 renders points 2 (alpha0=60, euler) only.
  EXPECT_NE(r.output.find("1 of 6 points missing"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("point 2 (alpha0=60  integrator=euler): point-0002.exr is missing"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("shard 2/4 renders it (wedge-shard-2-of-4.json)"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir.file("w/sheet.png")));
  // A shard of another wedge is not mixed in.
  ASSERT_EQ(test::runCommand(wedge(preset, "--shard 2/4 --set /render/seed=9 -o " + dir.file("w"))).exit_code, 0);
  r = test::runCommand(test::cli() + " wedge-merge " + dir.file("w"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("belongs to a different wedge"), std::string::npos) << r.output;
  r = test::runCommand(test::cli() + " wedge-merge " + dir.file("nothing-here"));
  EXPECT_EQ(r.exit_code, 1);
}

TEST(WedgeCommand, ABadValueIsRefusedBeforeAnythingRenders) {
  test::TempDir dir;
  const std::string preset = test::writeSmallGlowPreset(dir.file("scene.json"));
  auto r = test::runCommand(test::cli() + " wedge " + preset + " --vary /discharge/alpha0=10,-5 -o " + dir.file("w"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--vary /discharge/alpha0=-5 (point 1): $.discharge.alpha0: value -5 is outside the allowed range"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir.file("w/point-0000.exr")));
  r = test::runCommand(test::cli() + " wedge " + preset + " --vary /discharge/solver/integrator=euler,rk5 -o " + dir.file("w"));
  EXPECT_NE(r.output.find("\"rk5\" is not one of"), std::string::npos) << r.output;
  r = test::runCommand(test::cli() + " wedge " + preset + " --vary /discharge/alpha0=1,2 --shard 2/2 -o " + dir.file("w"));
  EXPECT_NE(r.output.find("--shard"), std::string::npos) << r.output;
  r = test::runCommand(test::cli() + " wedge " + preset + " -o " + dir.file("w"));
  EXPECT_EQ(r.exit_code, 2) << r.output;  // --vary is required
}

}  // namespace
}  // namespace glow
