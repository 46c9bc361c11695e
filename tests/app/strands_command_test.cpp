// `glow strands`: the file formats it promises and its errors, run as a user would run it.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace glow {
namespace {

TEST(StrandsCommand, WritesStrandsJsonAndHeatmapForAPreset) {
  test::TempDir dir;
  const std::string preset = std::string(GLOW_RESOURCE_DIR) + "/default.json";
  const auto r = test::runCommand(test::cli() + " strands " + preset + " --count 40 --seed 3 --out " +
                                  dir.file("s.json") + " --heatmap " + dir.file("h.ply"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(readTextFile(dir.file("s.json")));
  ASSERT_TRUE(j["strands"].is_array());
  size_t generated = 0;
  for (const auto& s : j["strands"]) {
    ASSERT_EQ(s["points"].size(), 4u);
    for (const auto& p : s["points"]) ASSERT_EQ(p.size(), 3u);
    if (s["mesh"].get<int>() >= 0) {
      ++generated;
      EXPECT_TRUE(s["root"].is_number_unsigned());
    }
  }
  EXPECT_EQ(generated, 3u * 40u);  // the default scene has three meshes with strands
  const std::string ply = readTextFile(dir.file("h.ply"));
  EXPECT_EQ(ply.rfind("ply\nformat ascii 1.0", 0), 0u);
  EXPECT_NE(ply.find("property float sharpness"), std::string::npos);
}

TEST(StrandsCommand, FandiskFromTheCommandLine) {
  const std::string mesh = test::sharedMesh("fandisk.obj");
  GLOW_REQUIRE_SHARED_MESH(mesh);
  test::TempDir dir;
  const auto r = test::runCommand(test::cli() + " strands " + mesh + " --count 2000 --threshold 1 --length 0.5 " +
                                  "--jitter 0.1 --seed 4 --out " + dir.file("s.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto j = nlohmann::json::parse(readTextFile(dir.file("s.json")));
  EXPECT_EQ(j["strands"].size(), 2000u);
}

TEST(StrandsCommand, BadInputIsAClearErrorAndWritesNothing) {
  test::TempDir dir;
  const auto missing = test::runCommand(test::cli() + " strands " + dir.file("none.obj") + " --out " + dir.file("s.json"));
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_NE(missing.output.find("none.obj: mesh file not found"), std::string::npos) << missing.output;
  const auto range = test::runCommand(test::cli() + " strands x.obj --threshold -2 --out " + dir.file("s.json"));
  EXPECT_NE(range.exit_code, 0);
  EXPECT_NE(range.output.find("--threshold"), std::string::npos) << range.output;
  EXPECT_FALSE(std::filesystem::exists(dir.file("s.json")));
  const auto help = test::runCommand(test::cli() + " strands --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.output.find("--heatmap"), std::string::npos);
}

}  // namespace
}  // namespace glow
