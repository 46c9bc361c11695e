// `glow render --region / --tile` and `glow merge`: tiles rendered apart merge into the same
// frame, bit for bit on every channel (the denoised image included), as one whole-frame render;
// tiles that do not fit together are refused with what is wrong.
#include <gtest/gtest.h>

#include "io/atomic_file.h"
#include "render/image_output.h"
#include "support/exr_compare.h"
#include "support/run_command.h"
#include "support/test_paths.h"
#include "support/wedge_scene.h"

namespace glow {
namespace {

std::string render(const std::string& preset, const std::string& extra, int spp = 3) {
  return test::cli() + " render " + preset + " --spp " + std::to_string(spp) +
         " --set /camera/exposure_ev=0.7 --set /render/adaptive=false " + extra;  // tiles never adapt
}

TEST(TileMerge, RegionsMergeIntoTheWholeFrameBitForBitOnEveryChannel) {
  test::TempDir dir;
  const std::string preset = test::writeSmallGlowPreset(dir.file("scene.json"));
  auto r = test::runCommand(render(preset, "--denoise -o " + dir.file("whole.exr")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  // Three irregular regions that cover the 48x27 frame once.
  const std::vector<std::string> regions = {"0,0,20,27", "20,0,48,10", "20,10,48,27"};
  std::string tiles;
  for (size_t i = 0; i < regions.size(); ++i) {
    const std::string tile = dir.file("tile" + std::to_string(i) + ".exr");
    r = test::runCommand(render(preset, "--threads " + std::to_string(1 + i % 2) + " --region " + regions[i] + " -o " + tile));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    tiles += " " + tile;
  }
  const ExrFilm tile = readExr(dir.file("tile1.exr"));
  EXPECT_EQ(tile.film.width, 28);
  EXPECT_EQ(tile.film.height, 10);
  EXPECT_EQ(tile.window, (ExrWindow{20, 0, 48, 27}));
  r = test::runCommand(test::cli() + " merge" + tiles + " --denoise -o " + dir.file("merged.exr"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(test::channelDifference(dir.file("whole.exr"), dir.file("merged.exr")), "");
  const test::ExrChannels merged = test::readChannels(dir.file("merged.exr"));
  EXPECT_EQ(merged.channels.size(), test::readChannels(dir.file("whole.exr")).channels.size());
  // Denoised: Combined is the denoised image and the raw one is kept as Noisy Image, as Cycles does.
  EXPECT_EQ(merged.channels.count(std::string(kExrLayer) + ".Noisy Image.R"), 1u);
  EXPECT_EQ(readExr(dir.file("merged.exr")).presetJson, readExr(dir.file("whole.exr")).presetJson);
}

TEST(TileMerge, TileShardsMergeIntoTheWholeFrame) {
  test::TempDir dir;
  const std::string preset = test::writeSmallGlowPreset(dir.file("scene.json"));
  auto r = test::runCommand(render(preset, "-o " + dir.file("whole.exr")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  std::string tiles;
  for (int i = 0; i < 4; ++i) {
    const std::string tile = dir.file("tile" + std::to_string(i) + ".exr");
    r = test::runCommand(render(preset, "--tile " + std::to_string(i) + "/4 -o " + tile));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    tiles = " " + tile + tiles;  // any order
  }
  r = test::runCommand(test::cli() + " merge" + tiles + " -o " + dir.file("merged.exr") + " --png " + dir.file("m.png"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(test::channelDifference(dir.file("whole.exr"), dir.file("merged.exr")), "");
  EXPECT_TRUE(std::filesystem::exists(dir.file("m.png")));
}

TEST(TileMerge, TilesThatDoNotMakeOneFrameAreRefused) {
  test::TempDir dir;
  const std::string preset = test::writeSmallGlowPreset(dir.file("scene.json"));
  auto tile = [&](const std::string& name, const std::string& options, int spp = 3) {
    const auto r = test::runCommand(render(preset, options + " -o " + dir.file(name), spp));
    EXPECT_EQ(r.exit_code, 0) << r.output;
    return " " + dir.file(name);
  };
  const std::string top = tile("top.exr", "--region 0,0,48,14"), bottom = tile("bottom.exr", "--region 0,14,48,27");
  const std::string overlapping = tile("over.exr", "--region 0,10,48,20");
  const std::string otherSpp = tile("spp.exr", "--region 0,14,48,27", 1);
  const std::string otherPreset = tile("alpha.exr", "--region 0,14,48,27 --set /discharge/alpha0=7");
  const std::string whole = tile("whole.exr", "");
  auto merge = [&](const std::string& tiles) {
    return test::runCommand(test::cli() + " merge" + tiles + " -o " + dir.file("m.exr"));
  };
  auto r = merge(top);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("do not cover the 48x27 frame"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("first at (0, 14)"), std::string::npos) << r.output;
  r = merge(top + bottom + overlapping);
  EXPECT_NE(r.output.find("overlap"), std::string::npos) << r.output;
  r = merge(top + otherSpp);
  EXPECT_NE(r.output.find("spp"), std::string::npos) << r.output;
  r = merge(top + otherPreset);
  EXPECT_NE(r.output.find("different preset"), std::string::npos) << r.output;
  r = merge(whole);
  EXPECT_NE(r.output.find("is not a tile"), std::string::npos) << r.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("m.exr")));
  r = test::runCommand(render(preset, "--region 0,0,60,10 -o " + dir.file("bad.exr")));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.output.find("--region"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("X1 <= 48"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace glow
