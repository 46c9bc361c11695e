// Failure injection for saves and exports (issues 16 and 19): a process killed mid-save, a full
// file system, a file-size limit, a read-only folder. In every case the old file is intact and no
// temporary is left behind (a killed writer's is removed by the next write to the same name).
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/preset.h"
#include "support/process.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace glow {
namespace {

// kill -9 while the temporary is half written: the child writes half, tells the parent through a
// pipe, and waits to be killed. Nothing the process could do on its way out runs.
TEST(SaveFaults, KillNineMidSaveLeavesTheOldFileAndTheNextSaveCleansUp) {
  test::TempDir dir;
  const std::string path = dir.file("scene.json");
  const std::string oldText = "{\"old\": true}\n";
  std::ofstream(path) << oldText;
  int ready[2];
  ASSERT_EQ(pipe(ready), 0);
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    close(ready[0]);
    writeFileAtomically(path, [&](std::ostream& out) {
      out << std::string(1 << 20, 'x');
      out.flush();
      const char c = 1;
      (void)!write(ready[1], &c, 1);
      for (;;) pause();
    });
    _exit(0);
  }
  close(ready[1]);
  char c = 0;
  ASSERT_EQ(read(ready[0], &c, 1), 1);
  close(ready[0]);
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(readTextFile(path), oldText);
  EXPECT_EQ(test::leftoverTemporaries(dir.path.string()).size(), 1u) << "the killed writer's temporary";
  writeFileAtomically(path, [](std::ostream& out) { out << "{\"new\": true}\n"; });
  EXPECT_EQ(readTextFile(path), "{\"new\": true}\n");
  EXPECT_TRUE(test::leftoverTemporaries(dir.path.string()).empty());
}

// The editor's save (glow::savePreset), killed at random moments while it saves over and over:
// the file on disk is always one whole preset, never a mix or a cut.
TEST(SaveFaults, KillNineAtRandomMomentsOfPresetSaves) {
  test::TempDir dir;
  const std::string path = dir.file("scene.json");
  Scene scene = readPresetFile(std::string(GLOW_RESOURCE_DIR) + "/default.json");
  for (int i = 0; i < 400; ++i) {  // a preset of ~1 MB, so a save takes a while
    ExplicitStrand s;
    s.curve.p = {Vec3(i, 0, 0), Vec3(i, 1, 0), Vec3(i, 2, 0), Vec3(i, 3, 1)};
    scene.strands.push_back(s);
  }
  savePreset(scene, path);
  std::set<std::string> versions;
  for (int seed = 0; seed < 4; ++seed) {
    Scene s = scene;
    s.render.seed = seed;
    versions.insert(presetToText(savePreset(s, dir.file("v.json"))));
  }
  versions.insert(readTextFile(path));
  int killedMidSave = 0;
  for (int round = 0; round < 12; ++round) {
    const pid_t child = fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      for (uint64_t i = 0;; ++i) {
        Scene s = scene;
        s.render.seed = i % 4;
        savePreset(s, path);
      }
    }
    usleep(20000 + 7919 * round % 50000);
    kill(child, SIGKILL);
    waitpid(child, nullptr, 0);
    const std::string now = readTextFile(path);
    EXPECT_TRUE(versions.count(now)) << "round " << round << ": the file is not a whole preset";
    killedMidSave += !test::leftoverTemporaries(dir.path.string()).empty();
    EXPECT_NO_THROW(readPresetFile(path));
  }
  std::cout << "[ faults   ] " << killedMidSave << " of 12 kills landed while a temporary existed\n";
  savePreset(scene, path);
  EXPECT_TRUE(test::leftoverTemporaries(dir.path.string()).empty());
}

// A full file system, for real: a 64 KiB tmpfs in a private mount namespace (root only; the
// injected variant below runs everywhere). The command renders to it; the EXR does not fit.
TEST(SaveFaults, AFullFileSystemLeavesTheOldFileAndNoTemporary) {
  if (test::runCommand("unshare -m --propagation private true").exit_code != 0)
    GTEST_SKIP() << "cannot make a mount namespace here (needs root); SaveFaults.AFileSizeLimit covers the full disk";
  test::TempDir dir;
  const std::string mnt = dir.file("small");
  std::filesystem::create_directories(mnt);
  const std::string preset = std::string(GLOW_RESOURCE_DIR) + "/default.json";
  const auto r = test::runCommand(
      "unshare -m --propagation private bash -c 'mount -t tmpfs -o size=64k tmpfs " + mnt + " && echo old > " + mnt +
      "/out.exr && " + test::cli() + " render " + preset + " --spp 1 --resolution 160x90 -o " + mnt +
      "/out.exr; code=$?; echo \"exit=$code\"; cat " + mnt + "/out.exr; ls -A " + mnt + "'");
  EXPECT_NE(r.output.find("exit=1"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("glow: error: " + mnt + "/out.exr: cannot write"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("\nold\nout.exr\n"), std::string::npos) << "old file intact, nothing else: " << r.output;
}

// The same through the kernel's file-size limit (ulimit -f, in KiB): every write past 4 KiB fails
// with EFBIG, as on a full disk, for each writing subcommand.
TEST(SaveFaults, AFileSizeLimitFailsEveryWriterCleanly) {
  test::TempDir dir;
  const std::string preset = std::string(GLOW_RESOURCE_DIR) + "/default.json";
  struct Case {
    std::string args, out;
  };
  const std::vector<Case> cases = {
      {"render " + preset + " --spp 1 --resolution 160x90 -o " + dir.file("a.exr"), dir.file("a.exr")},
      {"render " + preset + " --spp 1 --resolution 160x90 -o " + dir.file("a.png"), dir.file("a.png")},
      {"strands " + preset + " --out " + dir.file("s.json"), dir.file("s.json")},
      {"solve " + preset + " --out " + dir.file("p.csv"), dir.file("p.csv")},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.args);
    std::ofstream(c.out) << "old";
    const auto r = test::runCommand("trap '' XFSZ; ulimit -f 4; " + test::cli() + " " + c.args);
    EXPECT_EQ(r.exit_code, 1) << r.output;
    EXPECT_NE(r.output.find("glow: error: " + c.out + ": cannot write"), std::string::npos) << r.output;
    EXPECT_EQ(readTextFile(c.out), "old");
    EXPECT_TRUE(test::leftoverTemporaries(dir.path.string()).empty());
  }
}

// A read-only folder: refused before any rendering (issue 14: writability first), naming it.
TEST(SaveFaults, AReadOnlyFolderIsRefusedBeforeRendering) {
  test::TempDir dir;
  const std::string ro = dir.file("ro");
  std::filesystem::create_directories(ro);
  std::ofstream(ro + "/out.exr") << "old";
  const std::string preset = std::string(GLOW_RESOURCE_DIR) + "/default.json";
  // Root ignores permissions: then the folder is made read-only by a read-only bind mount.
  const bool root = geteuid() == 0;
  const std::string render = test::cli() + " render " + preset + " --spp 64 -o " + ro + "/out.exr";
  const auto r = root ? test::runCommand("unshare -m --propagation private bash -c 'mount --bind -o ro " + ro + " " +
                                         ro + " && " + render + "'")
                      : (test::runCommand("chmod 555 " + ro), test::runCommand(render));
  test::runCommand("chmod 755 " + ro);
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find(ro + "/out.exr: cannot create a file in " + ro), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(root ? "Read-only file system" : "Permission denied"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("rendered"), std::string::npos) << "nothing was rendered first";
  EXPECT_EQ(readTextFile(ro + "/out.exr"), "old");
  EXPECT_TRUE(test::leftoverTemporaries(ro).empty());
}

}  // namespace
}  // namespace glow
