// The editor's snapshots and Wedge panel in the real window under Xvfb, driven by the scripted
// mode (issue 12): two snapshots compared as a split wipe and as a difference, a snapshot's preset
// restored and undone, a wedge rendered in the background into the contact sheet, a cell adopted
// and undone, and the sheet exported as a PNG and as the glow wedge command that, run, draws the
// same sheet byte for byte. GLOW_KEEP_SCREENSHOTS=DIR keeps the screenshots (docs/editor.md).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "support/editor_window.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace glow {
namespace {

using Image = test::Screenshot;
using test::readPng;
using test::runEditor;

double meanDifference(const Image& a, const Image& b, int x0, int y0, int x1, int y1) {
  double sum = 0.0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x)
      for (int c = 0; c < 3; ++c) sum += std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c]));
  return sum / (3.0 * (x1 - x0) * (y1 - y0));
}

double alpha0(const std::string& preset) {
  return nlohmann::json::parse(readTextFile(preset))["discharge"]["alpha0"].get<double>();
}

TEST(EditorWedgeGui, SnapshotsCompareRestoreAndAWedgeAdoptedAndUndone) {
  ASSERT_EQ(test::runCommand("command -v xvfb-run").exit_code, 0) << "xvfb-run is required (package xvfb)";
  test::TempDir dir;
  auto f = [&](const std::string& name) { return dir.file(name); };
  std::ofstream(f("session.script"))
      << "set /render/width 320\nset /render/height 180\noverlay off\nmax_samples 8\n"
      << "save " << f("scene.json") << "\n"
      << "wait_passes 8\nwait_frames 3\nscreenshot " << f("a.png") << "\nsnapshot\n"
      << "set /discharge/alpha0 300\nwait_passes 8\nwait_frames 3\nscreenshot " << f("b.png") << "\nsnapshot\n"
      << "compare split 1 2\ndivider 0.35\nwait_frames 3\nscreenshot " << f("split.png") << "\n"
      << "compare difference 1 2 8\nwait_frames 3\nscreenshot " << f("difference.png") << "\n"
      << "compare off\nrestore_snapshot 1\nsave " << f("restored.json") << "\nundo\nsave " << f("undone.json") << "\n"
      // Unsaved changes (against undone.json, the document's file now) the command line must carry.
      << "set /render/seed 9\nset /discharge/solver/integrator rk4\n"
      << "wedge_axis /discharge/alpha0 log:60:1000:4\nwedge_quality 96x54 4\nwedge_start\nwait_frames 2\n"
      << "screenshot " << f("wedge-running.png") << "\nwait_wedge\nwait_frames 3\n"
      << "screenshot " << f("sheet-window.png") << "\n"
      << "wedge_export_png " << f("editor-sheet.png") << "\nwedge_export_command " << f("wedge.sh") << "\n"
      << "wedge_adopt 2\nwait_frames 3\nscreenshot " << f("adopted.png") << "\nsave " << f("adopted.json") << "\n"
      << "undo\nsave " << f("adopted-undone.json") << "\n"
      << "quit\n";
  const auto r = runEditor("--script " + f("session.script"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  if (const char* keep = std::getenv("GLOW_KEEP_SCREENSHOTS"))
    for (const char* name : {"split.png", "difference.png", "wedge-running.png", "sheet-window.png", "adopted.png", "editor-sheet.png"})
      std::filesystem::copy_file(f(name), std::string(keep) + "/editor-wedge-" + name,
                                 std::filesystem::copy_options::overwrite_existing);

  // The split: left of the divider is snapshot 1 (alpha0 100), right of it snapshot 2 (300),
  // away from the divider line and the labels. The viewport's image spans x 240..1220 of the
  // window (outliner 240, properties 380) letterboxed at 16:9 above the strip.
  const Image a = readPng(f("a.png")), b = readPng(f("b.png")), split = readPng(f("split.png"));
  const Image diff = readPng(f("difference.png"));
  const int x0 = 240, width = 980, y0 = 120, y1 = 600;
  const int divider = x0 + int(0.35 * width);
  ASSERT_GT(meanDifference(a, b, x0 + 20, y0, x0 + width - 20, y1), 2.0) << "alpha0 300 should look different";
  // Snapshots were taken with the strip absent and present: compare where both images are, in
  // the middle band, against the matching snapshot's screenshot.
  EXPECT_LT(meanDifference(split, a, x0 + 40, 300, divider - 20, 500), meanDifference(split, b, x0 + 40, 300, divider - 20, 500));
  EXPECT_LT(meanDifference(split, b, divider + 20, 300, x0 + width - 40, 500),
            meanDifference(split, a, divider + 20, 300, x0 + width - 40, 500));
  // The difference view: viridis, dark blue-violet where the snapshots agree, bright where the
  // glow changed.
  size_t bright = 0, dark = 0;
  for (int y = 200; y < 560; ++y)
    for (int x = x0 + 40; x < x0 + width - 40; ++x) {
      const uint8_t* p = diff.at(x, y);
      bright += p[1] > 150;
      dark += p[0] < 90 && p[1] < 40 && p[2] > 60;
    }
  EXPECT_GT(bright, 500u);
  EXPECT_GT(dark, 10000u);

  // Restoring is one undoable edit.
  EXPECT_EQ(alpha0(f("restored.json")), 100.0);
  EXPECT_EQ(alpha0(f("undone.json")), 300.0);
  // Adopting cell 2 of log:60:1000:4 sets alpha0 to 60 (1000/60)^(2/3); undo gives 300 back.
  EXPECT_NEAR(alpha0(f("adopted.json")), 60.0 * std::pow(1000.0 / 60.0, 2.0 / 3.0), 1e-9);
  EXPECT_EQ(alpha0(f("adopted-undone.json")), 300.0);
  // Adopting changes only the axis's key: the unsaved integrator stays.
  EXPECT_EQ(nlohmann::json::parse(readTextFile(f("adopted.json")))["discharge"]["solver"]["integrator"], "rk4");

  // The exported command line reproduces the sheet on the command line, byte for byte.
  // Its preset is the document's file (undone.json, the last save); the two unsaved changes
  // come as --set, the integrator as a bare word.
  const std::string script = readTextFile(f("wedge.sh"));
  const size_t line = script.find("\nglow wedge ");
  ASSERT_NE(line, std::string::npos) << script;
  std::string command = script.substr(line + 1);
  command = command.substr(0, command.find('\n'));
  EXPECT_EQ(command.find("glow wedge " + f("undone.json") + " "), 0u) << command;
  EXPECT_NE(command.find("--set /render/seed=9"), std::string::npos) << command;
  EXPECT_NE(command.find("--set /discharge/solver/integrator=rk4"), std::string::npos) << command;
  EXPECT_EQ(command.find("--set /discharge/alpha0"), std::string::npos) << "alpha0 300 is saved: " << command;
  EXPECT_NE(command.find("--vary /discharge/alpha0=log:60:1000:4"), std::string::npos) << command;
  EXPECT_NE(command.find("--resolution 96x54 --spp 4"), std::string::npos) << command;
  command = test::cli() + command.substr(4, command.rfind(" -o ") - 4) + " -o " + f("cli");
  const auto cli = test::runCommand(command);
  ASSERT_EQ(cli.exit_code, 0) << command << "\n" << cli.output;
  EXPECT_EQ(readTextFile(f("cli/sheet.png")), readTextFile(f("editor-sheet.png")));
}

}  // namespace
}  // namespace glow
