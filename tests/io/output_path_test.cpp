// Issue 14's output rules (io/output_path.h): a new name or a regular file, never "-", a symlink,
// a device, a pipe or a directory; the extension names the format; the folder is tried before
// any work. Each case is checked both by the early check and by the atomic writer's rename.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/output_path.h"
#include "support/test_paths.h"

namespace glow {
namespace {

namespace fs = std::filesystem;

// The GlowError's message, or "" when `f` does not throw one.
template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const GlowError& e) {
    return e.what();
  }
  return "";
}

std::vector<std::string> filesIn(const test::TempDir& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir.path)) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

void writeText(const std::string& path, const std::string& text) {
  writeFileAtomically(path, [&](std::ostream& out) { out << text; });
}

TEST(OutputPath, NewNamesAndRegularFilesAreOutputsAndTheProbeLeavesNothing) {
  test::TempDir dir;
  EXPECT_EQ(errorOf([&] { requireOutputPath(dir.file("new.exr"), {".exr"}); }), "");
  EXPECT_EQ(errorOf([&] { requireOutputPath(dir.file("LOUD.EXR"), {".exr"}); }), "");  // case-insensitive
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{}) << "the folder probe left a file";
  writeText(dir.file("old.csv"), "old");
  EXPECT_EQ(errorOf([&] { requireOutputPath(dir.file("old.csv"), {".csv"}); }), "");
  writeText(dir.file("old.csv"), "new");  // a regular file is replaced
  EXPECT_EQ(readTextFile(dir.file("old.csv")), "new");
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{"old.csv"});
}

TEST(OutputPath, StandardOutputAndForeignExtensionsAreRefused) {
  test::TempDir dir;
  EXPECT_NE(errorOf([] { requireOutputPath("-"); }).find("not standard output"), std::string::npos);
  const std::string png = errorOf([&] { requireOutputPath(dir.file("x.png"), {".exr"}); });
  EXPECT_NE(png.find("x.png"), std::string::npos) << png;
  EXPECT_NE(png.find("must end in .exr"), std::string::npos) << png;
  const std::string none = errorOf([&] { requireOutputPath(dir.file("x"), {".json", ".obj", ".ply"}); });
  EXPECT_NE(none.find(".json, .obj or .ply"), std::string::npos) << none;
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{});
}

TEST(OutputPath, SymlinksDevicesPipesAndFoldersAreNeverReplaced) {
  test::TempDir dir;
  writeText(dir.file("target.csv"), "keep");
  fs::create_symlink(dir.file("target.csv"), dir.file("link.csv"));
  fs::create_directory(dir.file("folder.csv"));
  ASSERT_EQ(::mkfifo(dir.file("pipe.csv").c_str(), 0644), 0);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {dir.file("link.csv"), "a symbolic link to " + dir.file("target.csv")},
      {dir.file("folder.csv"), "a directory"},
      {dir.file("pipe.csv"), "a pipe"},
      {"/dev/null", "a device"},
  };
  for (const auto& [path, kind] : cases) {
    SCOPED_TRACE(path);
    const std::string early = errorOf([&] { requireOutputPath(path); });
    EXPECT_NE(early.find("cannot write " + path + ": it is " + kind), std::string::npos) << early;
    // The writer refuses too, before it writes, and so does the rename of a finished file.
    const std::string writer = errorOf([&] { writeText(path, "lost"); });
    EXPECT_NE(writer.find("it is " + kind), std::string::npos) << writer;
    if (path != "/dev/null") {
      const std::string temp = temporaryPathFor(path);
      std::ofstream(temp) << "finished";
      const std::string rename = errorOf([&] { commitTemporaryFile(temp, path); });
      EXPECT_NE(rename.find("it is " + kind), std::string::npos) << rename;
      EXPECT_FALSE(fs::exists(temp));
    }
  }
  EXPECT_TRUE(fs::is_symlink(dir.file("link.csv")));
  EXPECT_EQ(readTextFile(dir.file("target.csv")), "keep");
  EXPECT_TRUE(fs::is_directory(dir.file("folder.csv")));
  EXPECT_TRUE(fs::is_fifo(dir.file("pipe.csv")));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  EXPECT_EQ(filesIn(dir), (std::vector<std::string>{"folder.csv", "link.csv", "pipe.csv", "target.csv"}));
}

TEST(OutputPath, AFolderThatTakesNoFileIsReportedBeforeAnyWork) {
  test::TempDir dir;
  const std::string missing = errorOf([&] { requireOutputPath(dir.file("no/such/out.exr"), {".exr"}); });
  EXPECT_NE(missing.find("No such file or directory (in the folder " + dir.file("no/such") + ")"), std::string::npos)
      << missing;
  writeText(dir.file("file"), "");
  const std::string notFolder = errorOf([&] { requireOutputPath(dir.file("file/out.exr"), {".exr"}); });
  EXPECT_NE(notFolder.find("Not a directory"), std::string::npos) << notFolder;
  EXPECT_EQ(filesIn(dir), std::vector<std::string>{"file"});
}

}  // namespace
}  // namespace glow
