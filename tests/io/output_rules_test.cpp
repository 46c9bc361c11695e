// Issue 14's output rules (io/atomic_file.h): a new name or a regular file (through a link, its
// target), never "-", a link into /dev (/dev/stdout), a device, a pipe or a directory; the
// extension names the format; the folder is tried before any work. Each refused case is refused
// both by the early check and by the writer, and what is at a name is checked again at the rename.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>

#include "core/error.h"
#include "io/atomic_file.h"
#include "support/error_of.h"
#include "support/process.h"
#include "support/test_paths.h"

namespace glow {
namespace {

namespace fs = std::filesystem;
using test::errorOf;

std::vector<std::string> filesIn(const test::TempDir& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

void writeAtomically(const std::string& path, const std::string& text) {
  writeFileAtomically(path, [&](std::ostream& out) { out << text; });
}

TEST(OutputRules, NewNamesAndRegularFilesAreOutputsAndTheProbeLeavesNothing) {
  test::TempDir dir;
  EXPECT_EQ(errorOf([&] { checkOutputWritable(dir.file("new.exr"), {".exr"}); }), "");
  EXPECT_EQ(errorOf([&] { checkOutputWritable(dir.file("LOUD.EXR"), {".exr"}); }), "");  // case-insensitive
  EXPECT_EQ(outputFormat(dir.file("LOUD.EXR"), {".exr", ".png"}), ".exr");
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{}) << "the folder probe left a file";
  writeAtomically(dir.file("old.csv"), "old");
  EXPECT_EQ(errorOf([&] { checkOutputWritable(dir.file("old.csv"), {".csv"}); }), "");
  writeAtomically(dir.file("old.csv"), "new");  // a regular file is replaced
  EXPECT_EQ(readTextFile(dir.file("old.csv")), "new");
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{"old.csv"});
}

TEST(OutputRules, StandardOutputAndForeignExtensionsAreRefused) {
  test::TempDir dir;
  EXPECT_NE(errorOf([] { checkOutputWritable("-"); }).find("-: writing to standard output is not supported"),
            std::string::npos);
  const std::string png = errorOf([&] { checkOutputWritable(dir.file("x.png"), {".exr"}, "-o"); });
  EXPECT_NE(png.find(dir.file("x.png") + ": -o: the format comes from the extension, which must be .exr"), std::string::npos)
      << png;
  const std::string none = errorOf([&] { outputFormat(dir.file("x"), {".json", ".obj", ".ply"}); });
  EXPECT_NE(none.find("which must be .json, .obj or .ply"), std::string::npos) << none;
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{});
}

TEST(OutputRules, LinksDevicesPipesAndFoldersAreNeverReplaced) {
  test::TempDir dir;
  writeAtomically(dir.file("target.csv"), "keep");
  fs::create_directory(dir.file("folder.csv"));
  ASSERT_EQ(::mkfifo(dir.file("pipe.csv").c_str(), 0644), 0);
  fs::create_symlink(dir.file("folder.csv"), dir.file("to_folder.csv"));
  fs::create_symlink(dir.file("pipe.csv"), dir.file("to_pipe.csv"));
  fs::create_symlink("/dev/stdout", dir.file("to_stdout.csv"));
  const std::vector<std::pair<std::string, std::string>> cases = {
      {dir.file("folder.csv"), "it is a directory"},
      {dir.file("pipe.csv"), "it is a FIFO"},
      {dir.file("to_folder.csv"), "it is a symbolic link to a directory"},
      {dir.file("to_pipe.csv"), "it is a symbolic link to a FIFO"},
      {dir.file("to_stdout.csv"), "it is a symbolic link into a system path"},
      {"/dev/stdout", "it is a system path"},
      {"/dev/null", "it is a system path"},
  };
  for (const auto& [path, kind] : cases) {
    SCOPED_TRACE(path);
    const std::string early = errorOf([&] { checkOutputWritable(path); });
    EXPECT_NE(early.find(path + ": " + kind), std::string::npos) << early;
    EXPECT_NE(early.find("; an output only replaces a regular file or creates a new one"), std::string::npos) << early;
    // The writer refuses too, before it writes anything.
    const std::string writer = errorOf([&] { writeAtomically(path, "lost"); });
    EXPECT_NE(writer.find(kind), std::string::npos) << writer;
  }
  EXPECT_EQ(readTextFile(dir.file("target.csv")), "keep");
  EXPECT_TRUE(fs::is_directory(dir.file("folder.csv")));
  EXPECT_TRUE(fs::is_fifo(dir.file("pipe.csv")));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"folder.csv", "pipe.csv", "target.csv", "to_folder.csv",
                                                    "to_pipe.csv", "to_stdout.csv"}));
}

// What is at the name may change while a long render writes its temporary: the rename, which
// would replace a link, a device node or a FIFO itself, checks the rule again, and the temporary
// goes away.
TEST(OutputRules, TheRenameRefusesWhatTheNameBecameWhileTheFileWasWritten) {
  test::TempDir dir;
  writeAtomically(dir.file("elsewhere.csv"), "keep");
  const std::vector<std::pair<std::string, std::function<void(const std::string&)>>> changes = {
      {"a symbolic link", [&](const std::string& p) { fs::create_symlink(dir.file("elsewhere.csv"), p); }},
      {"a FIFO", [](const std::string& p) { ASSERT_EQ(::mkfifo(p.c_str(), 0644), 0); }},
      {"a directory", [](const std::string& p) { fs::create_directory(p); }},
  };
  int n = 0;
  for (const auto& [kind, change] : changes) {
    SCOPED_TRACE(kind);
    const std::string path = dir.file("out" + std::to_string(n++) + ".csv");
    TemporaryFile temp(path);  // a new name when the write starts
    temp.write("finished", 8);
    change(path);
    const std::string rename = errorOf([&] { temp.commit(); });
    EXPECT_NE(rename.find(path + ": it became " + kind + " while it was written"), std::string::npos) << rename;
    const std::string tempPath = temp.path();
    temp.discard();
    EXPECT_FALSE(fs::exists(tempPath));
  }
  EXPECT_TRUE(fs::is_symlink(dir.file("out0.csv")));
  EXPECT_EQ(readTextFile(dir.file("elsewhere.csv")), "keep");
  EXPECT_TRUE(fs::is_fifo(dir.file("out1.csv")));
  EXPECT_TRUE(fs::is_directory(dir.file("out2.csv")));
  EXPECT_TRUE(test::leftoverTemporaries(dir.path.string()).empty());
}

TEST(OutputRules, AFolderThatTakesNoFileIsReportedBeforeAnyWork) {
  test::TempDir dir;
  const std::string missing = errorOf([&] { checkOutputWritable(dir.file("no/such/out.exr"), {".exr"}); });
  EXPECT_NE(missing.find("the folder " + dir.file("no/such") + " does not exist"), std::string::npos) << missing;
  writeAtomically(dir.file("file"), "");
  const std::string notFolder = errorOf([&] { checkOutputWritable(dir.file("file/out.exr"), {".exr"}); });
  EXPECT_NE(notFolder.find("Not a directory"), std::string::npos) << notFolder;
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{"file"});
}

}  // namespace
}  // namespace glow
