// The editor loses nothing (issues 16 and 19): a preset or mesh that cannot be read is an error
// and the open scene stays; whatever a pipeline stage throws is a pipeline error and the edit is
// undone; a session killed with unsaved changes is offered back at the next start.
#include <gtest/gtest.h>

#include <signal.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/script_log.h"
#include "io/atomic_file.h"
#include "support/process.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace glow {
namespace {

const std::string kCases = std::string(GLOW_SHARED_MESH_DIR) + "/../robustness-cases";
using test::kDefaultPreset;

using test::logLines;

// The editor under Xvfb, its recovery folder inside the test's folder, at the other tests'
// priority (editor_window.h).
std::string editorCommand(const test::TempDir& dir, const std::string& args) {
  return "env XDG_STATE_HOME=" + dir.file("state") + " ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 xvfb-run -a -s '-screen 0 1280x720x24' " +
         std::string(GLOW_EDITOR_PATH) + " --size 1280x720 --background-nice 0 " + args;
}

// A preset whose only mesh is `mesh`, so a mesh case goes through the editor's File > Open.
std::string presetWithMesh(const test::TempDir& dir, const std::string& mesh, const std::string& name) {
  nlohmann::json j = nlohmann::json::parse(readTextFile(kDefaultPreset));
  j["meshes"] = nlohmann::json::array({{{"name", "m"}, {"source", {{"file", mesh}}}, {"strands", {{"count", 10}}}}});
  const std::string path = dir.file(name);
  std::ofstream(path) << j.dump();
  return path;
}

// Every robustness case, as a preset (mesh cases wrapped in one): what the editor is asked to open.
std::vector<std::pair<std::string, std::string>> casePresets(const test::TempDir& dir) {
  std::vector<std::pair<std::string, std::string>> out;  // {file that must be named, preset}
  for (const auto& e : std::filesystem::directory_iterator(kCases)) {
    const std::string file = e.path().string();
    if (e.path().extension() == ".md" || e.path().extension() == ".json") continue;
    out.push_back({file, presetWithMesh(dir, file, e.path().stem().string() + ".json")});
  }
  const std::string deep = dir.file("deep.json");
  std::ofstream(deep) << "{\"format\": \"glow-preset\", \"version\": 1, \"camera\": " << std::string(100000, '[')
                      << std::string(100000, ']') << "}";
  out.push_back({deep, deep});
  std::filesystem::create_symlink("b.obj", dir.file("a.obj"));
  std::filesystem::create_symlink("a.obj", dir.file("b.obj"));
  out.push_back({dir.file("a.obj"), presetWithMesh(dir, dir.file("a.obj"), "loop.json")});
  return out;
}

#define GLOW_REQUIRE_EDITOR_CASES()                                                                   \
  ASSERT_EQ(test::runCommand("command -v xvfb-run").exit_code, 0) << "xvfb-run is required (package xvfb)"; \
  if (!std::filesystem::exists(kCases + "/README.md")) GTEST_SKIP() << "robustness cases not found: " << kCases

TEST(EditorRobustness, OpeningABadPresetOnTheCommandLineIsExitOneNamingTheFile) {
  GLOW_REQUIRE_EDITOR_CASES();
  test::TempDir dir;
  for (const auto& [named, preset] : casePresets(dir)) {
    SCOPED_TRACE(preset);
    // The preset is read before any window exists: no display is needed to fail cleanly.
    const auto r = test::runCommand(test::limited(std::string(GLOW_EDITOR_PATH) + " " + preset, 60));
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("glow-editor: error: "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find(named), std::string::npos) << r.output;
  }
}

TEST(EditorRobustness, FileOpenOfEveryBadInputKeepsTheScene) {
  GLOW_REQUIRE_EDITOR_CASES();
  test::TempDir dir;
  const auto cases = casePresets(dir);
  std::ofstream script(dir.file("open.script"));
  script << "set /render/width 160\nset /render/height 90\nset /render/spp 9\nwait_passes 1\n";
  for (const auto& c : cases) script << "open " << c.second << "\nlog opened\n";
  script << "save " << dir.file("kept.json") << "\n";
  // Valid presets whose settings exceed the memory budget open, and the pipeline says which.
  script << "open " << kCases << "/count1e7.json\nwait_frames 300\nlog strands\n";
  script << "open " << kCases << "/steps1e6.json\nwait_frames 300\nlog steps\nquit\n";
  script.close();
  const auto r = test::runCommand("GLOW_MEMORY_LIMIT=768M timeout -s KILL 600 " +
                                  editorCommand(dir, "--script " + dir.file("open.script")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto logs = logLines(r.output);
  ASSERT_EQ(logs.size(), cases.size() + 2) << r.output;
  EXPECT_NE(logs[cases.size()]["pipeline_error"].get<std::string>().find("10000000 strands"), std::string::npos) << r.output;
  EXPECT_NE(logs[cases.size() + 1]["pipeline_error"].get<std::string>().find("discharge.solver.steps = 1000000"), std::string::npos)
      << r.output;
  for (size_t i = 0; i < cases.size(); ++i) {
    SCOPED_TRACE(cases[i].second);
    const auto& errors = logs[i]["errors"];
    ASSERT_FALSE(errors.empty());
    EXPECT_NE(errors.back().get<std::string>().find(cases[i].first), std::string::npos) << errors.back();
    EXPECT_EQ(logs[i]["document"], "") << "the untitled scene stays open";
    EXPECT_TRUE(logs[i]["dirty"].get<bool>()) << "its unsaved edits are still there";
  }
  const nlohmann::json kept = nlohmann::json::parse(readTextFile(dir.file("kept.json")));
  EXPECT_EQ(kept["render"]["spp"], 9);
}

TEST(EditorRobustness, AMeshThatCannotBeReadIsAPipelineErrorAndTheEditIsUndone) {
  ASSERT_EQ(test::runCommand("command -v xvfb-run").exit_code, 0) << "xvfb-run is required (package xvfb)";
  test::TempDir dir;
  std::filesystem::create_symlink("b.obj", dir.file("a.obj"));
  std::filesystem::create_symlink("a.obj", dir.file("b.obj"));
  std::ofstream(dir.file("s.script")) << "set /render/width 160\nset /render/height 90\nwait_passes 1\n"
                                         "set /meshes/1/source {\"file\": \"" << dir.file("a.obj") << "\"}\n"
                                         "wait_frames 200\nlog loop\n"
                                         "save " << dir.file("after.json") << "\nquit\n";
  const auto r = test::runCommand("timeout -s KILL 600 " + editorCommand(dir, "--script " + dir.file("s.script")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto logs = logLines(r.output);
  ASSERT_EQ(logs.size(), 1u) << r.output;
  const std::string error = logs[0]["errors"].empty() ? "" : logs[0]["errors"].back().get<std::string>();
  EXPECT_NE(error.find("a.obj: cannot open the mesh file: Too many levels of symbolic links"), std::string::npos) << r.output;
  const nlohmann::json after = nlohmann::json::parse(readTextFile(dir.file("after.json")));
  const nlohmann::json before = nlohmann::json::parse(readTextFile(kDefaultPreset));
  EXPECT_EQ(after["meshes"][1]["source"], before["meshes"][1]["source"]) << "the edit was undone";
}

// A stage that throws something other than GlowError (here a real std::bad_alloc: the budget is
// overridden far beyond the address-space limit) used to kill the live session's worker.
TEST(EditorRobustness, WhateverAStageThrowsIsAPipelineErrorAndTheWorkerLivesOn) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "ASan's allocator reports an out-of-memory instead of throwing std::bad_alloc; the release suite runs this";
#endif
  ASSERT_EQ(test::runCommand("command -v xvfb-run").exit_code, 0) << "xvfb-run is required (package xvfb)";
  test::TempDir dir;
  std::ofstream(dir.file("s.script")) << "set /render/width 160\nset /render/height 90\nwait_passes 1\n"
                                         "set /render {\"width\": 16384, \"height\": 16384, \"max_depth\": 2}\n"
                                         "wait_frames 300\nlog huge\n"
                                         "set /render/spp 5\nwait_passes 2\nlog after\n"
                                         "save " << dir.file("after.json") << "\nquit\n";
  const auto r = test::runCommand("ulimit -v 6291456; GLOW_MEMORY_LIMIT=1T timeout -s KILL 600 " +
                                  editorCommand(dir, "--script " + dir.file("s.script")));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto logs = logLines(r.output);
  ASSERT_EQ(logs.size(), 2u) << r.output;
  const std::string error = logs[0]["errors"].empty() ? "" : logs[0]["errors"].back().get<std::string>();
  EXPECT_NE(error.find("out of memory"), std::string::npos) << r.output;
  EXPECT_GE(logs[1]["spp"].get<int>(), 2) << "the worker renders the next edit";
  const nlohmann::json after = nlohmann::json::parse(readTextFile(dir.file("after.json")));
  EXPECT_EQ(after["render"]["width"], 160) << "the edit was undone";
  EXPECT_EQ(after["render"]["spp"], 5);
}

// kill -9 with unsaved changes, then the next start: the changes are offered and restored.
TEST(EditorRobustness, AKilledSessionIsOfferedBackAtTheNextStart) {
  ASSERT_EQ(test::runCommand("command -v xvfb-run").exit_code, 0) << "xvfb-run is required (package xvfb)";
  test::TempDir dir;
  const std::string preset = dir.file("scene.json");
  std::filesystem::copy_file(kDefaultPreset, preset);
  std::ofstream(dir.file("edit.script")) << "set /render/width 160\nset /render/height 90\nset /render/spp 77\n"
                                            "autosave\nlog saved\nwait_seconds 600\n";
  test::ChildProcess first(editorCommand(dir, preset + " --script " + dir.file("edit.script")));
  ASSERT_TRUE(first.waitForOutput("\"label\":\"saved\"", 300)) << first.output();
  const auto saved = logLines(first.output().substr(first.output().find("{\"")));
  ASSERT_FALSE(saved.empty());
  ::kill(saved[0]["pid"].get<int>(), SIGKILL);
  first.wait(60);
  EXPECT_TRUE(std::filesystem::exists(saved[0]["recovery_file"].get<std::string>()));

  std::ofstream(dir.file("restore.script")) << "log start\nrecovery restore\nlog restored\nsave " << preset << "\nquit\n";
  const auto second = test::runCommand("timeout -s KILL 600 " + editorCommand(dir, "--script " + dir.file("restore.script")));
  ASSERT_EQ(second.exit_code, 0) << second.output;
  const auto logs = logLines(second.output);
  ASSERT_EQ(logs.size(), 2u) << second.output;
  EXPECT_EQ(logs[0]["recovery_offered"], 1);
  EXPECT_EQ(logs[1]["recovery_offered"], 0);
  EXPECT_EQ(logs[1]["document"], preset) << "the restored scene belongs to the preset it was editing";
  EXPECT_TRUE(logs[1]["dirty"].get<bool>());
  EXPECT_EQ(nlohmann::json::parse(readTextFile(preset))["render"]["spp"], 77);
  // A clean exit leaves nothing to recover.
  std::ofstream(dir.file("none.script")) << "log start\nquit\n";
  const auto fourth = test::runCommand("timeout -s KILL 300 " + editorCommand(dir, "--script " + dir.file("none.script")));
  const auto last = logLines(fourth.output);
  ASSERT_EQ(last.size(), 1u) << fourth.output;
  EXPECT_EQ(last[0]["recovery_offered"], 0);
}

}  // namespace
}  // namespace glow
