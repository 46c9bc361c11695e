// SIGINT and SIGTERM during every writing subcommand (issue 19): the signal lands while the
// output's temporary file is being written (the test watches for it); the process ends by that
// signal, the old file is intact, and no temporary is left.
#include <gtest/gtest.h>

#include <dirent.h>
#include <sys/stat.h>

#include <cstring>
#include <fstream>
#include <thread>

#include "io/atomic_file.h"
#include "support/process.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace glow {
namespace {

using test::kDefaultPreset;

// True once a temporary of `name` holding data exists in `folder` (the writability probe at
// start-up is empty, so it does not count).
bool temporaryBeingWritten(const std::string& folder, const std::string& name) {
  bool found = false;
  DIR* dir = opendir(folder.c_str());
  if (!dir) return false;
  const std::string prefix = "." + name + ".tmp";
  while (const dirent* e = readdir(dir)) {
    if (std::strncmp(e->d_name, prefix.c_str(), prefix.size()) != 0) continue;
    struct stat st {};
    if (stat((folder + "/" + e->d_name).c_str(), &st) == 0 && st.st_size > 0) found = true;
  }
  closedir(dir);
  return found;
}

struct WritingCommand {
  const char* label;
  std::string args;    // after "glow"
  std::string output;  // file name inside the test folder
};

void interruptMidWrite(const WritingCommand& c, int sig) {
  test::TempDir dir;
  const std::string out = dir.file(c.output);
  std::ofstream(out) << "old";
  // A mesh of 1.3 million triangles, for an output (the heat map) that takes a while to write.
  std::ofstream(dir.file("sphere.json")) << R"({"format": "glow-preset", "version": 1, "meshes": [)"
                                         << R"({"source": {"procedural": "sphere", "subdivisions": 8}, "strands": {"count": 10}}]})";
  std::string args = c.args;
  for (size_t at; (at = args.find("@")) != std::string::npos;) args.replace(at, 1, dir.path.string() + "/");
  test::ChildProcess child(test::cli() + " " + args);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(300);
  while (!temporaryBeingWritten(dir.path.string(), c.output) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::microseconds(500));
  ASSERT_TRUE(temporaryBeingWritten(dir.path.string(), c.output)) << "the output's temporary never appeared";
  child.signal(sig);
  const test::ExitStatus status = child.wait(120);
  EXPECT_FALSE(status.timedOut);
  EXPECT_FALSE(status.exited) << "exit code " << status.code << ": " << child.output();
  EXPECT_EQ(status.signal, sig) << child.output();
  EXPECT_NE(child.output().find(sig == SIGINT ? "interrupted by SIGINT" : "interrupted by SIGTERM"), std::string::npos)
      << child.output();
  EXPECT_EQ(readTextFile(out), "old");
  EXPECT_TRUE(test::leftoverTemporaries(dir.path.string()).empty());
}

// Outputs big enough that writing them takes a while on this machine (tens of megabytes).
const std::vector<WritingCommand>& writingCommands() {
  static const std::vector<WritingCommand> commands = {
      {"strands --out", "strands " + kDefaultPreset + " --count 60000 --out @s.json", "s.json"},
      {"strands --heatmap", "strands @sphere.json --out @s.json --heatmap @h.ply", "h.ply"},
      {"solve --out", "solve " + kDefaultPreset + " --steps 400 --out @p.csv", "p.csv"},
      {"render -o EXR", "render " + kDefaultPreset + " --spp 1 --resolution 1000x1000 -o @r.exr", "r.exr"},
      {"render --png", "render " + kDefaultPreset + " --spp 1 --resolution 1000x1000 -o @r.exr --png @r.png", "r.png"},
  };
  return commands;
}

TEST(Signals, SigintMidWriteOfEveryWritingSubcommand) {
  for (const WritingCommand& c : writingCommands()) {
    SCOPED_TRACE(c.label);
    interruptMidWrite(c, SIGINT);
  }
}

TEST(Signals, SigtermMidWriteOfEveryWritingSubcommand) {
  for (const WritingCommand& c : writingCommands()) {
    SCOPED_TRACE(c.label);
    interruptMidWrite(c, SIGTERM);
  }
}

// A signal during the render itself stops it within a tile, before anything is written.
TEST(Signals, SigtermDuringTheRenderStopsItAndWritesNothing) {
  test::TempDir dir;
  std::ofstream(dir.file("r.exr")) << "old";
  test::ChildProcess child(test::cli() + " render " + kDefaultPreset + " --spp 100000 --resolution 320x180 -o " + dir.file("r.exr"));
  ASSERT_TRUE(child.waitForOutput("spp", 300)) << child.output();
  const auto sent = std::chrono::steady_clock::now();
  child.signal(SIGTERM);
  const test::ExitStatus status = child.wait(60);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
  EXPECT_EQ(status.signal, SIGTERM) << child.output();
  EXPECT_LT(seconds, 10.0) << "the render did not stop within a tile";
  EXPECT_EQ(readTextFile(dir.file("r.exr")), "old");
  EXPECT_TRUE(test::leftoverTemporaries(dir.path.string()).empty());
}

}  // namespace
}  // namespace glow
