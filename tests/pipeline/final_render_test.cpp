// One final-render path (pipeline/final_render.h): `glow render`, the editor's Export EXR and
// its Save Viewport Film write the same channels and the same metadata keys through the one EXR
// writer, the CLI and the export render the same pixels for the same preset, and a denoiser that
// fails leaves the EXR written without the denoised image.
#include "pipeline/final_render.h"

#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <chrono>
#include <fstream>
#include <map>
#include <thread>

#include "editor/export_job.h"
#include "io/preset.h"
#include "pipeline/live_session.h"
#include "pipeline/stage_cache.h"
#include "render/oidn_denoiser.h"
#include "support/eventually.h"
#include "support/exr_compare.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace glow {
namespace {

struct ExrContents {
  std::vector<std::string> channels;
  std::map<std::string, std::string> glowAttributes;  // name -> value, "glow:" keys
  std::vector<float> pixels;
};

ExrContents readBack(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  ExrContents c;
  const OIIO::ImageSpec& spec = in->spec();
  c.channels = spec.channelnames;
  for (const auto& p : spec.extra_attribs)
    if (p.name().string().rfind("glow:", 0) == 0) c.glowAttributes[p.name().string()] = p.get_string();
  c.pixels.resize(size_t(spec.width) * spec.height * spec.nchannels);
  in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, c.pixels.data());
  return c;
}

std::vector<std::string> keys(const ExrContents& c) {
  std::vector<std::string> k;
  for (const auto& [name, value] : c.glowAttributes)
    if (name != "glow:render_seconds") k.push_back(name);
  return k;
}

// A small version of the default scene, saved as a preset the CLI can read.
// Uniform sampling unless asked: the viewport's adaptive rounds are its pass size, a final
// render's growing ones (finalRoundSamples), so only uniform films are the same in all three.
Scene smallDefaultScene(const test::TempDir& dir, bool adaptive = false, int64_t spp = 3) {
  Scene scene = readPresetFile(std::string(GLOW_RESOURCE_DIR) + "/default.json");
  scene.render.width = 48;
  scene.render.height = 27;
  scene.render.spp = spp;
  scene.render.denoise = true;
  scene.render.adaptive = adaptive;
  return savePreset(scene, dir.file("small.json"));
}

using test::eventually;

TEST(FinalRender, TheCliTheEditorsExportAndTheViewportFilmWriteTheSameEXR) {
  test::TempDir dir;
  const Scene scene = smallDefaultScene(dir);
  const auto cli = test::runCommand(test::cli() + " render " + dir.file("small.json") + " -o " + dir.file("cli.exr"));
  ASSERT_EQ(cli.exit_code, 0) << cli.output;

  // The editor's export: the live stages at the export's size, through ExportJob.
  StageCache cache;
  const auto stages = cache.update(scene);
  ui::ExportJob job;
  ASSERT_TRUE(job.start(stages, ui::ExportRequest{dir.file("export.exr"), 48, 27, 3, true}));
  std::optional<ui::ExportOutcome> outcome;
  ASSERT_TRUE(eventually([&] { return (outcome = job.takeResult()).has_value(); }));
  ASSERT_EQ(outcome->kind, ui::ExportOutcome::Kind::Written) << outcome->message;

  // The viewport's film after 3 passes, saved as it is.
  LiveSession session(LiveSettings{.previewDivisor = 4, .samplesPerPass = 1, .maxSamples = 3, .denoise = true});
  const uint64_t g = session.submit(scene);
  std::shared_ptr<const LiveFrame> frame;
  ASSERT_TRUE(eventually([&] {
    frame = session.latestFrame();
    return frame && frame->generation == g && !frame->preview && frame->samplesPerPixel == 3;
  }));
  ASSERT_TRUE(job.startFilm(frame, dir.file("film.exr")));
  ASSERT_TRUE(eventually([&] { return (outcome = job.takeResult()).has_value(); }));
  ASSERT_EQ(outcome->kind, ui::ExportOutcome::Kind::Written) << outcome->message;

  const ExrContents a = readBack(dir.file("cli.exr")), b = readBack(dir.file("export.exr")), c = readBack(dir.file("film.exr"));
  EXPECT_EQ(a.channels, b.channels);
  EXPECT_EQ(a.channels, c.channels);
  // Denoised: Combined is the denoised image and the raw beauty is Noisy Image (Cycles' passes).
  EXPECT_NE(std::find(a.channels.begin(), a.channels.end(), "ViewLayer.Noisy Image.R"), a.channels.end());
  EXPECT_EQ(keys(a), keys(b));
  EXPECT_EQ(keys(a), keys(c));
  EXPECT_EQ(a.glowAttributes.at("glow:spp"), "3");
  EXPECT_EQ(c.glowAttributes.at("glow:spp"), "3");
  EXPECT_EQ(a.glowAttributes.at("glow:preset"), b.glowAttributes.at("glow:preset"));
  // One renderer, one seed: the same pixels from the command line and from the editor, and from
  // the viewport, whose passes add samples in the same order.
  EXPECT_EQ(a.pixels, b.pixels);
  EXPECT_EQ(a.pixels, c.pixels);
}

// Denoised too: the CLI denoises on its main thread, whose TBB arena Embree's scene build left
// with subnormals flushed, the export on a thread of its own (core/float_environment.h).
TEST(FinalRender, TheCliAndTheEditorsExportSampleAdaptivelyTheSame) {
  test::TempDir dir;
  const Scene scene = smallDefaultScene(dir, /*adaptive=*/true, /*spp=*/10);
  const auto cli = test::runCommand(test::cli() + " render " + dir.file("small.json") + " -o " + dir.file("cli.exr"));
  ASSERT_EQ(cli.exit_code, 0) << cli.output;
  StageCache cache;
  ui::ExportJob job;
  ASSERT_TRUE(job.start(cache.update(scene), ui::ExportRequest{dir.file("export.exr"), 48, 27, 10, true}));
  std::optional<ui::ExportOutcome> outcome;
  ASSERT_TRUE(eventually([&] { return (outcome = job.takeResult()).has_value(); }));
  ASSERT_EQ(outcome->kind, ui::ExportOutcome::Kind::Written) << outcome->message;
  EXPECT_EQ(readBack(dir.file("cli.exr")).glowAttributes.at("glow:spp"), "10");
  EXPECT_EQ(test::channelDifference(dir.file("cli.exr"), dir.file("export.exr")), "");
}

TEST(FinalRender, ADenoiserThatFailsLeavesTheRenderWritten) {
  if (openImageDenoiseAvailable()) GTEST_SKIP() << "this build has Open Image Denoise: it does not fail";
  test::TempDir dir;
  Scene scene = smallDefaultScene(dir);
  scene.render.denoiser = DenoiserKind::OpenImageDenoise;  // fails at run time in this build
  StageCache cache;
  const auto stages = cache.update(scene);
  ui::ExportJob job;
  ASSERT_TRUE(job.start(stages, ui::ExportRequest{dir.file("export.exr"), 48, 27, 2, true}));
  std::optional<ui::ExportOutcome> outcome;
  ASSERT_TRUE(eventually([&] { return (outcome = job.takeResult()).has_value(); }));
  EXPECT_EQ(outcome->kind, ui::ExportOutcome::Kind::WrittenWithWarning) << outcome->message;
  EXPECT_NE(outcome->message.find("without the denoised image"), std::string::npos) << outcome->message;
  const ExrContents e = readBack(dir.file("export.exr"));
  EXPECT_EQ(std::find(e.channels.begin(), e.channels.end(), "ViewLayer.Noisy Image.R"), e.channels.end());
  EXPECT_NE(std::find(e.channels.begin(), e.channels.end(), "ViewLayer.Combined.R"), e.channels.end());
  EXPECT_EQ(e.glowAttributes.at("glow:denoiser"), "none");
  EXPECT_NE(e.glowAttributes.at("glow:denoise_error").find("Open Image Denoise"), std::string::npos);
  EXPECT_EQ(e.glowAttributes.at("glow:spp"), "2");
}

}  // namespace
}  // namespace glow
