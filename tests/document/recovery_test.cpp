// The editor's autosave and recovery (ui/document/recovery.h) without a window: a session that
// ends without a clean exit is offered back with its unsaved scene, a running one never is, and a
// session with nothing unsaved leaves nothing to offer. Each session is a forked child (the files
// are named by process id), killed with SIGKILL as a crash would end it.
#include <gtest/gtest.h>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "document/recovery.h"
#include "io/preset.h"
#include "support/test_paths.h"

namespace glow {
namespace {

using test::kDefaultPreset;

// A child editing the default preset in `folder`: it sets render.spp to `spp`, autosaves, saves
// the preset to `saveTo` when given, tells the parent, and waits to be killed.
pid_t editingSession(const std::string& folder, int spp, const std::string& saveTo = "") {
  int ready[2];
  if (pipe(ready) != 0) return -1;
  const pid_t child = fork();
  if (child == 0) {
    close(ready[0]);
    RecoverySession session(folder);
    SceneDocument document;
    document.reset(readPresetFile(kDefaultPreset), kDefaultPreset);
    Scene edited = document.scene();
    edited.render.spp = spp;
    document.apply(edited);
    bool ok = session.autosave(document);
    if (!saveTo.empty()) {
      document.markSaved(savePreset(document.scene(), saveTo), saveTo);
      ok = ok && session.autosave(document);
    }
    const char c = ok ? 1 : 0;
    (void)!write(ready[1], &c, 1);
    for (;;) pause();
  }
  close(ready[1]);
  char c = 0;
  const bool told = read(ready[0], &c, 1) == 1 && c == 1;
  close(ready[0]);
  if (!told && child > 0) {
    kill(child, SIGKILL);
    waitpid(child, nullptr, 0);
    return -1;
  }
  return child;
}

void killSession(pid_t child) {
  kill(child, SIGKILL);
  waitpid(child, nullptr, 0);
}

TEST(Recovery, AKilledSessionIsOfferedWithItsUnsavedSceneAndARunningOneIsNot) {
  test::TempDir dir;
  const std::string folder = dir.file("recovery");
  const pid_t crashed = editingSession(folder, 77);
  ASSERT_GT(crashed, 0);
  const pid_t running = editingSession(folder, 55);
  ASSERT_GT(running, 0);
  killSession(crashed);

  RecoverySession next(folder);
  const std::vector<RecoveredScene> offered = next.leftOver();
  ASSERT_EQ(offered.size(), 1u) << "only the session that is gone; the running one holds its lock";
  EXPECT_EQ(offered[0].documentPath, kDefaultPreset);
  const Scene restored = parseRecoveredScene(offered[0]);
  EXPECT_EQ(restored.render.spp, 77);
  EXPECT_EQ(restored.meshes.size(), readPresetFile(kDefaultPreset).meshes.size());

  // Declined (or restored): the file goes, and it is not offered again.
  next.discard(offered[0]);
  EXPECT_TRUE(next.leftOver().empty());
  killSession(running);
  ASSERT_EQ(next.leftOver().size(), 1u) << "the second session, now that it is gone";
  EXPECT_EQ(parseRecoveredScene(next.leftOver()[0]).render.spp, 55);
}

// Autosaved, then saved, then killed: the preset on disk holds everything, so nothing is offered
// (an offer would restore the autosave, older than the save).
TEST(Recovery, ASaveAfterAnAutosaveLeavesNothingToOffer) {
  test::TempDir dir;
  const std::string folder = dir.file("recovery");
  const pid_t child = editingSession(folder, 33, dir.file("saved.json"));
  ASSERT_GT(child, 0);
  killSession(child);
  EXPECT_EQ(readPresetFile(dir.file("saved.json")).render.spp, 33);
  RecoverySession next(folder);
  EXPECT_TRUE(next.leftOver().empty());
}

TEST(Recovery, ACleanExitLeavesNothingAndNothingUnsavedWritesNothing) {
  test::TempDir dir;
  const std::string folder = dir.file("recovery");
  {
    RecoverySession session(folder);
    SceneDocument document;
    document.reset(readPresetFile(kDefaultPreset), kDefaultPreset);
    ASSERT_TRUE(session.autosave(document));
    EXPECT_FALSE(std::filesystem::exists(session.path())) << "a document with no unsaved change";
    Scene edited = document.scene();
    edited.render.spp = 9;
    document.apply(edited);
    ASSERT_TRUE(session.autosave(document));
    EXPECT_TRUE(std::filesystem::exists(session.path()));
    session.finish();
    EXPECT_FALSE(std::filesystem::exists(session.path()));
  }
  EXPECT_TRUE(std::filesystem::is_empty(folder));
}

// A folder that cannot be used turns autosave off with a reason; the editor still starts.
TEST(Recovery, AnUnusableFolderTurnsAutosaveOffWithAReason) {
  test::TempDir dir;
  std::ofstream(dir.file("file")) << "x";
  RecoverySession session(dir.file("file") + "/recovery");
  EXPECT_NE(session.error().find("autosave is off: cannot use " + dir.file("file") + "/recovery"), std::string::npos)
      << session.error();
  SceneDocument document;
  document.reset(readPresetFile(kDefaultPreset), kDefaultPreset);
  EXPECT_FALSE(session.autosave(document));
  EXPECT_TRUE(session.leftOver().empty());
}

}  // namespace
}  // namespace glow
