// The real editor window under Xvfb, driven by a script (issue: "a GUI test that runs the real
// window under Xvfb in CI"): the default scene shows the gas's glow, an alpha change changes the
// image, a material change does not re-solve strands, and save -> quit -> open restores the image.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "io/atomic_file.h"
#include "support/editor_window.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace glow {
namespace {

using test::readPng;
using test::runEditor;
using test::Screenshot;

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

std::vector<nlohmann::json> logLines(const std::string& output) {
  std::vector<nlohmann::json> lines;
  std::istringstream in(output);
  std::string line;
  while (std::getline(in, line))
    if (!line.empty() && line[0] == '{') lines.push_back(nlohmann::json::parse(line));
  return lines;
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
