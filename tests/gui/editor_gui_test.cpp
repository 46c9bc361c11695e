// The real editor window under Xvfb, driven by a script (issue: "a GUI test that runs the real
// window under Xvfb in CI"): the default scene shows the gas's glow, an alpha change changes the
// image, a material change does not re-solve strands, and save -> quit -> open restores the image.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/script_log.h"
#include "io/atomic_file.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace glow {
namespace {

struct Screenshot {
  int width = 0, height = 0;
  std::vector<uint8_t> rgb;
  const uint8_t* at(int x, int y) const { return &rgb[(static_cast<size_t>(y) * width + x) * 3]; }
};

Screenshot readPng(const std::string& path) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  Screenshot s;
  s.width = in->spec().width;
  s.height = in->spec().height;
  s.rgb.resize(static_cast<size_t>(s.width) * s.height * 3);
  in->read_image(0, 0, 0, 3, OIIO::TypeDesc::UINT8, s.rgb.data());
  return s;
}

// The viewport's image area of a 1600x900 window (outliner 240 px, properties 380 px).
struct Region {
  int x0 = 300, y0 = 120, x1 = 1160, y1 = 760;
};

// Pixels of neon's red-orange, clearly above the dark background.
size_t glowPixels(const Screenshot& s, Region r = {}) {
  size_t n = 0;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x) {
      const uint8_t* p = s.at(x, y);
      if (p[0] > 90 && p[0] > 1.4 * p[1] && p[0] > 1.8 * p[2]) ++n;
    }
  return n;
}

double meanAbsoluteDifference(const Screenshot& a, const Screenshot& b, Region r = {}) {
  double sum = 0.0;
  for (int y = r.y0; y < r.y1; ++y)
    for (int x = r.x0; x < r.x1; ++x)
      for (int c = 0; c < 3; ++c) sum += std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c]));
  return sum / (3.0 * (r.x1 - r.x0) * (r.y1 - r.y0));
}

using test::logLines;

// Under the sanitizer build the editor runs without LeakSanitizer: Mesa's OpenGL and X11 keep
// allocations until exit that are not Glow's. Glow's own code is leak-checked by every other test.
test::CommandResult runEditor(const std::string& args) {
  return test::runCommand("ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 xvfb-run -a -s '-screen 0 1600x900x24' " +
                          std::string(GLOW_EDITOR_PATH) + " --size 1600x900 --no-recovery " + args);
}

TEST(EditorGui, ScriptedSessionOnTheDefaultScene) {
  ASSERT_EQ(test::runCommand("command -v xvfb-run").exit_code, 0) << "xvfb-run is required (package xvfb)";
  test::TempDir dir;
  const std::string script = dir.file("session.script");
  // A 480x270 film keeps the run short (also under the sanitizers); the window stays 1600x900.
  std::ofstream(script) << "overlay off\n"
                           "set /render/width 480\n"
                           "set /render/height 270\n"
                           "max_samples 4\n"
                           "wait_passes 4\n"
                           "reset_frame_times\n"
                           "screenshot " << dir.file("a.png") << "\n"
                           "log base\n"
                           "set /discharge/alpha0 40\n"
                           "wait_passes 4\n"
                           "screenshot " << dir.file("b.png") << "\n"
                           "log alpha\n"
                           "set /meshes/1/material/roughness 0.7\n"
                           "wait_passes 4\n"
                           "log material\n"
                           "undo\n"
                           "wait_passes 4\n"
                           "screenshot " << dir.file("c.png") << "\n"
                           "save " << dir.file("saved.json") << "\n"
                           "frame_times " << dir.file("frames.json") << "\n"
                           "quit\n";
  const auto run = runEditor("--script " + script);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto logs = logLines(run.output);
  ASSERT_EQ(logs.size(), 3u) << run.output;

  const Screenshot a = readPng(dir.file("a.png")), b = readPng(dir.file("b.png")), c = readPng(dir.file("c.png"));
  ASSERT_EQ(a.width, 1600);
  const size_t glow = glowPixels(a);
  std::cout << "[ editor   ] neon-coloured viewport pixels: " << glow << "; alpha change mean |diff| "
            << meanAbsoluteDifference(a, b) << " levels\n";
  EXPECT_GT(glow, 500u) << "the default scene's viewport shows no neon glow";
  EXPECT_GT(meanAbsoluteDifference(a, b), 0.5) << "changing alpha0 did not visibly change the image";
  EXPECT_LT(glowPixels(b), glow) << "less ionisation should give less glow";

  // The material edit re-rendered but did not re-sample or re-solve the strands.
  const auto& alpha = logs[1]["counters"];
  const auto& material = logs[2]["counters"];
  EXPECT_EQ(material["strand_builds"], alpha["strand_builds"]);
  EXPECT_EQ(material["glow_solves"], alpha["glow_solves"]);
  EXPECT_GT(material["render_builds"].get<int>(), alpha["render_builds"].get<int>());
  EXPECT_GT(alpha["glow_solves"].get<int>(), logs[0]["counters"]["glow_solves"].get<int>());

  // Save -> quit -> open restores the same image (the renderer is deterministic for a seed).
  std::ofstream(dir.file("reopen.script")) << "overlay off\nmax_samples 4\nwait_passes 4\nscreenshot " << dir.file("d.png")
                                           << "\nquit\n";
  const auto reopen = runEditor(dir.file("saved.json") + " --script " + dir.file("reopen.script"));
  ASSERT_EQ(reopen.exit_code, 0) << reopen.output;
  const Screenshot d = readPng(dir.file("d.png"));
  EXPECT_EQ(meanAbsoluteDifference(c, d), 0.0) << "the reopened preset renders a different image";

  const auto frames = nlohmann::json::parse(readTextFile(dir.file("frames.json")));
  std::cout << "[ editor   ] UI frame times while rendering: median " << frames["median_ms"] << " ms, p99 "
            << frames["p99_ms"] << " ms over " << frames["frames"] << " frames\n";
  RecordProperty("frame_median_ms", std::to_string(frames["median_ms"].get<double>()));
  RecordProperty("frame_p99_ms", std::to_string(frames["p99_ms"].get<double>()));
  EXPECT_LT(frames["median_ms"].get<double>(), 33.0);
}

// Display-only edits restart nothing; a camera drag shows the rasterised proxy in the same frame
// while the path tracer waits, and the path tracer restarts once when the drag pauses.
TEST(EditorGui, ExposureRestartsNothingAndADragShowsTheProxy) {
  ASSERT_EQ(test::runCommand("command -v xvfb-run").exit_code, 0) << "xvfb-run is required (package xvfb)";
  test::TempDir dir;
  const std::string script = dir.file("drag.script");
  std::ofstream(script) << "overlay off\n"
                           "set /render/width 480\n"
                           "set /render/height 270\n"
                           "max_samples 64\n"
                           "wait_passes 2\n"
                           "log before\n"
                           "set /camera/exposure_ev 1.5\n"
                           "set /meshes/1/name \"renamed gear\"\n"
                           "display beauty\n"
                           "wait_frames 5\n"
                           "log exposure\n"
                           "screenshot " << dir.file("exposure.png") << "\n"
                           "reset_frame_times\n"
                           "drag_orbit 6 0 40\n"
                           "wait_frames 20\n"
                           "log dragging\n"
                           "screenshot " << dir.file("proxy.png") << "\n"
                           "wait_frames 25\n"
                           "release\n"
                           "wait_passes 1\n"
                           "log after\n"
                           "screenshot " << dir.file("after.png") << "\n"
                           "frame_times " << dir.file("frames.json") << "\n"
                           "quit\n";
  const auto run = runEditor("--script " + script);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto logs = logLines(run.output);
  ASSERT_EQ(logs.size(), 4u) << run.output;
  const auto &before = logs[0], &exposure = logs[1], &dragging = logs[2], &after = logs[3];
  EXPECT_EQ(exposure["restarts"], before["restarts"]) << "an exposure, buffer or name change restarted the render";
  EXPECT_EQ(exposure["counters"], before["counters"]) << "an exposure, buffer or name change rebuilt a stage";
  EXPECT_EQ(exposure["frame_generation"], exposure["generation"]) << "the image on screen is the edited scene's";
  EXPECT_TRUE(dragging["proxy"].get<bool>()) << "no proxy while dragging";
  EXPECT_EQ(dragging["restarts"], before["restarts"]) << "the path tracer restarted during the drag";
  EXPECT_FALSE(after["proxy"].get<bool>());
  EXPECT_GE(after["restarts"].get<int>(), before["restarts"].get<int>() + 1);
  EXPECT_EQ(after["counters"]["surface_builds"], before["counters"]["surface_builds"]) << "orbiting rebuilt the BVH";

  const Screenshot e = readPng(dir.file("exposure.png")), p = readPng(dir.file("proxy.png")), a = readPng(dir.file("after.png"));
  EXPECT_GT(glowPixels(p), 200u) << "the proxy shows no strands in the gas colour";
  EXPECT_GT(meanAbsoluteDifference(e, p), 1.0) << "the proxy did not follow the orbit";
  EXPECT_GT(meanAbsoluteDifference(e, a), 1.0) << "the traced image after the drag did not move";
  const auto frames = nlohmann::json::parse(readTextFile(dir.file("frames.json")));
  std::cout << "[ editor   ] drag proxy draw: median " << frames["proxy_median_ms"] << " ms, p99 " << frames["proxy_p99_ms"]
            << " ms over " << frames["proxy_frames"] << " frames\n";
  EXPECT_GT(frames["proxy_frames"].get<int>(), 10);
}

// Blender's G on the gear: while the mouse moves, the proxy shows the gear (and its strands) where
// it is going and nothing is rebuilt; when the motion pauses, the edit goes to the renderer,
// which rebuilds the surfaces and the strands once and re-solves them, and no other stage.
TEST(EditorGui, AMeshMovedWithTheGizmoRebuildsItsStagesOnceWhenTheDragPauses) {
  ASSERT_EQ(test::runCommand("command -v xvfb-run").exit_code, 0) << "xvfb-run is required (package xvfb)";
  test::TempDir dir;
  const std::string script = dir.file("gizmo.script");
  std::ofstream(script) << "overlay off\n"
                           "set /render/width 480\n"
                           "set /render/height 270\n"
                           "max_samples 64\n"
                           "wait_passes 2\n"
                           "screenshot " << dir.file("before.png") << "\n"
                           "log before\n"
                           "select mesh 1\n"
                           "drag_mesh G 5 -2 30\n"
                           "wait_frames 10\n"
                           "log dragging\n"
                           "screenshot " << dir.file("proxy.png") << "\n"
                           "wait_frames 25\n"
                           "release\n"
                           "wait_passes 1\n"
                           "log after\n"
                           "screenshot " << dir.file("after.png") << "\n"
                           "quit\n";
  const auto run = runEditor("--script " + script);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto logs = logLines(run.output);
  ASSERT_EQ(logs.size(), 3u) << run.output;
  const auto &before = logs[0], &dragging = logs[1], &after = logs[2];
  EXPECT_TRUE(dragging["proxy"].get<bool>()) << "no proxy while the gizmo moves";
  EXPECT_EQ(dragging["counters"], before["counters"]) << "a stage was rebuilt while the mesh moved";
  EXPECT_EQ(dragging["restarts"], before["restarts"]) << "the path tracer restarted while the mesh moved";
  EXPECT_TRUE(dragging["dirty"].get<bool>());

  const auto count = [](const nlohmann::json& log, const char* stage) { return log["counters"][stage].get<int>(); };
  EXPECT_FALSE(after["proxy"].get<bool>());
  EXPECT_EQ(after["restarts"].get<int>(), before["restarts"].get<int>() + 1);
  EXPECT_EQ(count(after, "surface_builds"), count(before, "surface_builds") + 1);
  EXPECT_EQ(count(after, "strand_builds"), count(before, "strand_builds") + 1);
  EXPECT_EQ(count(after, "glow_solves"), count(before, "glow_solves") + 1);
  for (const char* untouched : {"mesh_loads", "material_builds", "view_builds", "environment_builds"})
    EXPECT_EQ(count(after, untouched), count(before, untouched)) << untouched << " rebuilt by a move";

  const Screenshot b = readPng(dir.file("before.png")), p = readPng(dir.file("proxy.png")), a = readPng(dir.file("after.png"));
  EXPECT_GT(glowPixels(p), 200u) << "the proxy shows no strands in the gas colour";
  EXPECT_GT(meanAbsoluteDifference(b, a), 0.5) << "the traced image after the move is the old one";
}

// File > New and Add > Procedural Mesh in the window: the new scene is lit by the studio (not
// black on black), and an added mesh shows in the image.
TEST(EditorGui, ANewSceneIsLitAndAnAddedMeshShows) {
  ASSERT_EQ(test::runCommand("command -v xvfb-run").exit_code, 0) << "xvfb-run is required (package xvfb)";
  test::TempDir dir;
  const std::string script = dir.file("new.script");
  std::ofstream(script) << "overlay off\n"
                           "new\n"
                           "set /render/width 480\n"
                           "set /render/height 270\n"
                           "max_samples 4\n"
                           "wait_passes 4\n"
                           "screenshot " << dir.file("new.png") << "\n"
                           "log new\n"
                           "add_mesh star_prism\n"
                           "wait_passes 4\n"
                           "screenshot " << dir.file("added.png") << "\n"
                           "log added\n"
                           "quit\n";
  const auto run = runEditor("--script " + script);
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto logs = logLines(run.output);
  ASSERT_EQ(logs.size(), 2u) << run.output;
  EXPECT_TRUE(logs[0]["studio"].get<bool>());
  EXPECT_TRUE(logs[0]["dirty"].get<bool>()) << "a new scene was never saved";
  EXPECT_EQ(logs[1]["meshes"].get<int>(), logs[0]["meshes"].get<int>() + 1);
  EXPECT_TRUE(logs[1]["errors"].empty()) << logs[1]["errors"];

  const Screenshot n = readPng(dir.file("new.png")), a = readPng(dir.file("added.png"));
  // The viewport's image: a 480x270 film letterboxed in the 980x~750 viewport.
  const Region image{260, 190, 1200, 700};
  double sum = 0.0, sumSquares = 0.0;
  size_t pixels = 0;
  for (int y = image.y0; y < image.y1; ++y)
    for (int x = image.x0; x < image.x1; ++x) {
      const uint8_t* q = n.at(x, y);
      const double level = (q[0] + q[1] + q[2]) / 3.0;
      sum += level;
      sumSquares += level * level;
      ++pixels;
    }
  const double mean = sum / pixels, spread = std::sqrt(std::max(0.0, sumSquares / pixels - mean * mean));
  std::cout << "[ editor   ] new scene: mean level " << mean << ", spread " << spread << "; added mesh mean |diff| "
            << meanAbsoluteDifference(n, a, image) << " levels\n";
  EXPECT_GT(mean, 40.0) << "the new scene is dark";
  EXPECT_GT(spread, 10.0) << "the new scene is one flat colour (nothing lit stands out)";
  EXPECT_GT(meanAbsoluteDifference(n, a, image), 0.5) << "the added mesh does not show";
}

TEST(EditorGui, BadPresetOnTheCommandLineIsAClearError) {
  test::TempDir dir;
  std::ofstream(dir.file("bad.json")) << R"({"format": "glow-preset", "version": 1, "camera": {"fov_deg": -3}})";
  const auto run = runEditor(dir.file("bad.json"));
  EXPECT_NE(run.exit_code, 0);
  EXPECT_NE(run.output.find("$.camera.fov_deg"), std::string::npos) << run.output;
}

TEST(EditorGui, AFailedOpenInTheWindowKeepsTheSceneAndSaysWhy) {
  ASSERT_EQ(test::runCommand("command -v xvfb-run").exit_code, 0) << "xvfb-run is required (package xvfb)";
  test::TempDir dir;
  std::ofstream(dir.file("bad.json")) << R"({"format": "glow-preset", "version": 1, "meshes": [{"source": {"file": "missing.obj"}}]})";
  std::ofstream(dir.file("s.script")) << "set /render/width 320\nset /render/height 180\nwait_passes 1\nlog before\nopen " << dir.file("bad.json") << "\nwait_frames 2\nlog after\nquit\n";
  const auto run = runEditor("--script " + dir.file("s.script"));
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const auto logs = logLines(run.output);
  ASSERT_EQ(logs.size(), 2u) << run.output;
  ASSERT_EQ(logs[1]["errors"].size(), 1u);
  EXPECT_NE(logs[1]["errors"][0].get<std::string>().find("missing.obj: mesh file not found"), std::string::npos);
  EXPECT_EQ(logs[1]["generation"], logs[0]["generation"]);  // nothing new was handed to the renderer
}

}  // namespace
}  // namespace glow
