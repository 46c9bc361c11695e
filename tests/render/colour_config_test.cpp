// Issue 14's colour management (render/colour_config.h): the built-in config's displays and views
// as docs/handoff.md lists them, and a studio config through $OCIO replacing it, checked against
// the config's own analytic transform (a 2.2 gamma display), in process and through `glow render`.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "core/error.h"
#include "io/atomic_file.h"
#include "render/colour_config.h"
#include "render/image_output.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace glow {
namespace {

// A studio config of the smallest kind: a scene-linear space found through the scene_linear role
// (its name is none glow knows), one display with a 2.2 gamma view and a raw view.
constexpr const char* kStudioConfig = R"yaml(ocio_profile_version: 2
roles:
  scene_linear: studio linear
  default: studio linear
  data: Raw
file_rules:
  - !<Rule> {name: Default, colorspace: default}
displays:
  Studio Monitor:
    - !<View> {name: Gamma 2.2, colorspace: gamma 2.2 display}
    - !<View> {name: Raw, colorspace: Raw}
active_displays: []
active_views: []
colorspaces:
  - !<ColorSpace>
    name: studio linear
    encoding: scene-linear
  - !<ColorSpace>
    name: gamma 2.2 display
    from_scene_reference: !<ExponentTransform> {value: 2.2, direction: inverse}
  - !<ColorSpace>
    name: Raw
    isdata: true
)yaml";

std::string writeStudioConfig(const test::TempDir& dir) {
  std::ofstream(dir.file("studio.ocio")) << kStudioConfig;
  return dir.file("studio.ocio");
}

float gamma22(float v) { return std::pow(std::clamp(v, 0.0f, 1.0f), 1.0f / 2.2f); }

TEST(ColourConfig, TheBuiltInHasTheDocumentedDisplayAndViews) {
  const auto config = ColourConfig::builtin();
  EXPECT_EQ(config->origin(), "built-in");
  EXPECT_EQ(config->displays(), std::vector<std::string>{"sRGB"});
  EXPECT_EQ(config->views("sRGB"), (std::vector<std::string>{"ACES 1.0 - SDR Video", "Standard", "Raw"}));
  EXPECT_EQ(config->defaultView("sRGB"), "ACES 1.0 - SDR Video");
  EXPECT_EQ(config->workingSpace(), "Linear Rec.709 (sRGB)");
  EXPECT_EQ(config->srgbSpace(), "sRGB");
  // ACEScg's pure red in Rec.709: the first column of the ACES AP1 -> Rec.709 matrix.
  std::vector<float> red = {1.0f, 0.0f, 0.0f};
  config->toWorkingSpace("ACEScg", red);
  EXPECT_NEAR(red[0], 1.70505f, 2e-3f);
  EXPECT_NEAR(red[1], -0.13026f, 2e-3f);
  EXPECT_NEAR(red[2], -0.02400f, 2e-3f);
}

TEST(ColourConfig, AStudioConfigGivesItsOwnDisplaysAndViews) {
  test::TempDir dir;
  const auto config = ColourConfig::fromFile(writeStudioConfig(dir));
  EXPECT_EQ(config->displays(), std::vector<std::string>{"Studio Monitor"});
  EXPECT_EQ(config->views("Studio Monitor"), (std::vector<std::string>{"Gamma 2.2", "Raw"}));
  EXPECT_EQ(config->workingSpace(), "studio linear");  // through the scene_linear role
  const DisplayTransform view = config->displayTransform("", "");  // the config's defaults
  EXPECT_EQ(view.display(), "Studio Monitor");
  EXPECT_EQ(view.view(), "Gamma 2.2");
  std::vector<float> rgb = {0.5f, 0.25f, 2.0f, 0.0f, 0.01f, std::nanf("")};
  view.apply(rgb);
  const std::vector<float> expected = {gamma22(0.5f), gamma22(0.25f), 1.0f, 0.0f, gamma22(0.01f), 0.0f};
  for (size_t i = 0; i < rgb.size(); ++i) EXPECT_NEAR(rgb[i], expected[i], 1e-4f) << i;
  try {
    config->displayTransform("sRGB", "");
    FAIL() << "the built-in display was found in a studio config";
  } catch (const GlowError& e) {
    EXPECT_NE(std::string(e.what()).find("it has \"Studio Monitor\""), std::string::npos) << e.what();
  }
  EXPECT_THROW(ColourConfig::fromFile(dir.file("missing.ocio")), GlowError);
}

// `glow render` with $OCIO: the PNG is the EXR's Combined through the studio config's default
// view, to within 8-bit rounding; a view the config lacks is refused before rendering.
TEST(ColourConfig, RenderHonoursOcio) {
  test::TempDir dir;
  const std::string ocio = "OCIO=" + writeStudioConfig(dir) + " ";
  const std::string render = ocio + test::cli() + " render " + std::string(GLOW_RESOURCE_DIR) +
                             "/default.json --resolution 24x14 --spp 2 -o " + dir.file("r.exr");
  const auto r = test::runCommand(render + " --png " + dir.file("r.png") + " --quiet");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const ExrFilm exr = readExr(dir.file("r.exr"));  // Combined, the camera's exposure applied
  auto png = OIIO::ImageInput::open(dir.file("r.png"));
  ASSERT_TRUE(png);
  std::vector<unsigned char> pixels(24 * 14 * 3);
  ASSERT_TRUE(png->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, pixels.data()));
  ASSERT_EQ(exr.film.beauty.size(), pixels.size());
  int lit = 0;
  for (size_t i = 0; i < pixels.size(); ++i) {
    const float expected = 255.0f * gamma22(exr.film.beauty[i]);
    EXPECT_NEAR(pixels[i], expected, 0.51f + 255.0f * 1e-3f) << i;
    lit += pixels[i] > 8;
  }
  EXPECT_GT(lit, 10) << "the render is black: the comparison shows nothing";
  const auto wrongView = test::runCommand(render + " --png " + dir.file("w.png") + " --view \"ACES 1.0 - SDR Video\"");
  EXPECT_EQ(wrongView.exit_code, 1);
  EXPECT_NE(wrongView.output.find("it has \"Gamma 2.2\", \"Raw\""), std::string::npos) << wrongView.output;
  EXPECT_EQ(wrongView.output.find(" spp "), std::string::npos) << "rendered first: " << wrongView.output;
}

}  // namespace
}  // namespace glow
