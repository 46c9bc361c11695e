// The one checked place for paths a user gives (issue 16): what is read, what may be replaced,
// and the temporaries killed writers leave behind.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>

#include "support/error_of.h"
#include "core/error.h"
#include "io/atomic_file.h"
#include "io/file_access.h"
#include "support/process.h"
#include "support/test_paths.h"

namespace glow {
namespace {

using test::errorOf;

TEST(FileAccess, OnlyRegularFilesWithinTheBoundAreRead) {
  test::TempDir dir;
  std::ofstream(dir.file("a.txt")) << "hello";
  EXPECT_EQ(readRegularFile(dir.file("a.txt"), 5, "file"), "hello");
  EXPECT_NE(errorOf([&] { readRegularFile(dir.file("a.txt"), 4, "mesh file"); }).find("a.txt: the mesh file is 5 bytes; the limit is 4 bytes"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { readRegularFile(dir.file("none.obj"), 99, "mesh file"); }).find("none.obj: mesh file not found"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { readRegularFile("/dev/zero", kMaxMeshBytes, "mesh file"); })
                .find("/dev/zero: the mesh file is not a regular file (a character device)"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { readRegularFile(dir.path.string(), 99, "preset"); }).find("the preset is not a regular file (a directory)"),
            std::string::npos);
  // A FIFO is refused at once, without waiting for a writer.
  ASSERT_EQ(mkfifo(dir.file("pipe.obj").c_str(), 0600), 0);
  EXPECT_NE(errorOf([&] { readRegularFile(dir.file("pipe.obj"), 99, "mesh file"); }).find("not a regular file (a FIFO)"),
            std::string::npos);
  // A symbolic link loop and a name longer than NAME_MAX: errors with the system's reason.
  std::filesystem::create_symlink("loop2.obj", dir.file("loop1.obj"));
  std::filesystem::create_symlink("loop1.obj", dir.file("loop2.obj"));
  EXPECT_NE(errorOf([&] { readRegularFile(dir.file("loop1.obj"), 99, "mesh file"); }).find("loop1.obj: cannot open the mesh file: Too many levels of symbolic links"),
            std::string::npos);
  const std::string longName = dir.file(std::string(300, 'x') + ".obj");
  EXPECT_NE(errorOf([&] { readRegularFile(longName, 99, "mesh file"); }).find("File name too long"), std::string::npos);
  EXPECT_NE(errorOf([&] { pathKind(dir.file("loop1.obj")); }).find("Too many levels of symbolic links"), std::string::npos);
  // A name that is not UTF-8 is shown with its bytes escaped.
  EXPECT_NE(errorOf([&] { readRegularFile(dir.file("bad\xff.obj"), 99, "mesh file"); }).find("bad\\xff.obj: mesh file not found"),
            std::string::npos);
}

TEST(FileAccess, OutputsOnlyReplaceRegularFilesOrCreateNewNames) {
  test::TempDir dir;
  EXPECT_EQ(resolveOutputPath(dir.file("new.exr")), dir.file("new.exr"));
  std::ofstream(dir.file("old.exr")) << "old";
  EXPECT_EQ(resolveOutputPath(dir.file("old.exr")), dir.file("old.exr"));
  // Through a link to a regular file: the file is replaced, the link stays.
  std::filesystem::create_symlink(dir.file("old.exr"), dir.file("link.exr"));
  EXPECT_EQ(resolveOutputPath(dir.file("link.exr")), std::filesystem::canonical(dir.file("old.exr")).string());
  writeFileAtomically(dir.file("link.exr"), [](std::ostream& out) { out << "new"; });
  EXPECT_TRUE(std::filesystem::is_symlink(dir.file("link.exr")));
  EXPECT_EQ(readTextFile(dir.file("old.exr")), "new");

  const auto refused = [&](const std::string& path, const std::string& why) {
    const std::string e = errorOf([&] { resolveOutputPath(path); });
    EXPECT_NE(e.find(why), std::string::npos) << path << ": " << e;
  };
  refused("-", "-: writing to standard output is not supported");
  refused("/dev/stdout", "/dev/stdout: it is a system path (/dev, /proc, /sys); an output only replaces a regular file");
  refused("/dev/null", "it is a system path");
  std::filesystem::create_symlink("/dev/stdout", dir.file("to_stdout.exr"));
  refused(dir.file("to_stdout.exr"), "system path");
  refused(dir.path.string(), "it is a directory");
  ASSERT_EQ(mkfifo(dir.file("fifo.exr").c_str(), 0600), 0);
  refused(dir.file("fifo.exr"), "it is a FIFO");
  std::filesystem::create_symlink(dir.file("missing.exr"), dir.file("dangling.exr"));
  refused(dir.file("dangling.exr"), "a symbolic link to a missing file");
  refused(dir.file("nofolder/x.exr"), "does not exist");
  // Nothing was written in the attempts.
  EXPECT_TRUE(test::leftoverTemporaries(dir.path.string()).empty());
}

TEST(FileAccess, AReplacedFileKeepsItsPermissions) {
  test::TempDir dir;
  const std::string path = dir.file("p.json");
  std::ofstream(path) << "old";
  ASSERT_EQ(chmod(path.c_str(), 0640), 0);
  writeFileAtomically(path, [](std::ostream& out) { out << "new"; });
  struct stat st {};
  ASSERT_EQ(stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
}

TEST(FileAccess, StaleTemporariesAreRemovedButALiveWritersIsKept) {
  test::TempDir dir;
  const std::string target = dir.file("out.json");
  // Two left by killed writers (one of the old naming), one being written right now (locked).
  std::ofstream(dir.file(".out.json.tmp4242_0")) << "stale";
  std::ofstream(dir.file(".out.json.tmp17")) << "stale";
  std::ofstream(dir.file(".other.json.tmp1_0")) << "another output's";
  const int live = ::open(dir.file(".out.json.tmp99_0").c_str(), O_RDWR | O_CREAT, 0600);
  ASSERT_GE(live, 0);
  ASSERT_EQ(flock(live, LOCK_EX), 0);
  EXPECT_EQ(removeStaleTemporaries(target), 2);
  writeFileAtomically(target, [](std::ostream& out) { out << "{}"; });
  std::vector<std::string> left = test::leftoverTemporaries(dir.path.string());
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{".other.json.tmp1_0", ".out.json.tmp99_0"}));
  ::close(live);  // the writer is gone: the next write takes its temporary away too
  writeFileAtomically(target, [](std::ostream& out) { out << "{}"; });
  EXPECT_EQ(test::leftoverTemporaries(dir.path.string()), (std::vector<std::string>{".other.json.tmp1_0"}));
}

TEST(FileAccess, AVeryLongOutputNameStillGetsATemporary) {
  test::TempDir dir;
  const std::string target = dir.file(std::string(250, 'n') + ".json");
  writeFileAtomically(target, [](std::ostream& out) { out << "{}"; });
  EXPECT_EQ(readTextFile(target), "{}");
  EXPECT_TRUE(test::leftoverTemporaries(dir.path.string()).empty());
}

}  // namespace
}  // namespace glow
