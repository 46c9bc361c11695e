// `--set /json/pointer=VALUE` on the subcommands that read a preset: the edit takes effect, edits
// apply in order, the subcommand's own options win, and a bad edit is the load's error with the
// edit named (tests/io/preset_edit_test.cpp has every error class).
#include <gtest/gtest.h>

#include "io/atomic_file.h"
#include "io/preset.h"
#include "render/image_output.h"
#include "support/run_command.h"
#include "support/test_paths.h"
#include "support/wedge_scene.h"

namespace glow {
namespace {

TEST(SetOption, EditsThePresetOfEverySubcommand) {
  test::TempDir dir;
  const std::string preset = test::writeSmallGlowPreset(dir.file("scene.json"));
  // render: two edits in order, the later winning; --spp beats /render/spp.
  auto r = test::runCommand(test::cli() + " render " + preset + " --set /render/width=20 --set /render/height=8 " +
                            "--set /render/width=24 --set /render/spp=5 --spp 1 -o " + dir.file("a.exr"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const ExrFilm exr = readExr(dir.file("a.exr"));
  EXPECT_EQ(exr.film.width, 24);
  EXPECT_EQ(exr.film.height, 8);
  EXPECT_EQ(exr.attribute("glow:spp"), "1");
  EXPECT_EQ(parsePreset(exr.presetJson, "exr", ".").render.width, 24);
  // solve: the integrator column.
  r = test::runCommand(test::cli() + " solve " + preset + " --set /discharge/solver/integrator=rk4 --out " +
                       dir.file("p.csv"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const std::string csv = readTextFile(dir.file("p.csv"));
  EXPECT_NE(csv.find(",rk4,"), std::string::npos);
  EXPECT_EQ(csv.find(",euler,"), std::string::npos);
  // strands: a strand count.
  r = test::runCommand(test::cli() + " strands " + preset + " --set /meshes/1/strands/count=7 --out " + dir.file("s.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(Json::parse(readTextFile(dir.file("s.json")))["strands"].size(), 7u);
  // wedge: the base every point starts from.
  r = test::runCommand(test::cli() + " wedge " + preset + " --set /render/seed=11 --vary /discharge/alpha0=5 " +
                       "--resolution 8x4 --spp 1 -o " + dir.file("w"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(parsePreset(readExr(dir.file("w/point-0000.exr")).presetJson, "exr", ".").render.seed, 11u);
}

TEST(SetOption, ABadEditIsTheLoadsErrorNamingThePointer) {
  test::TempDir dir;
  const std::string preset = test::writeSmallGlowPreset(dir.file("scene.json"));
  for (const std::string& command : {"render " + preset + " -o " + dir.file("a.exr"), "solve " + preset + " --out " + dir.file("p.csv"),
                                    "strands " + preset + " --out " + dir.file("s.json"),
                                    "wedge " + preset + " --vary /render/seed=1,2 -o " + dir.file("w")}) {
    auto r = test::runCommand(test::cli() + " " + command + " --set /discharge/alpha0=-1");
    EXPECT_EQ(r.exit_code, 1) << command << "\n" << r.output;
    EXPECT_NE(r.output.find("glow: error: --set /discharge/alpha0=-1: $.discharge.alpha0: value -1 is outside the "
                            "allowed range [0, 1e+15]"),
              std::string::npos)
        << command << "\n" << r.output;
    r = test::runCommand(test::cli() + " " + command + " --set /camera/fov=40");
    EXPECT_NE(r.output.find("--set /camera/fov=40: $.camera.fov: unknown key"), std::string::npos) << r.output;
    r = test::runCommand(test::cli() + " " + command + " --set /meshes/1/source/file=none.obj");
    EXPECT_NE(r.output.find("--set /meshes/1/source/file=none.obj"), std::string::npos) << r.output;
  }
  EXPECT_FALSE(std::filesystem::exists(dir.file("a.exr")));
  EXPECT_FALSE(std::filesystem::exists(dir.file("p.csv")));
}

}  // namespace
}  // namespace glow
