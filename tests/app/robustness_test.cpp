// Issues 16 and 19 as a user meets them: every input that crashed, hung or exhausted memory
// ends in one line "glow: error: ..." naming the file, the JSON pointer or the setting, exit code
// 1, within a time and an address-space limit (support/process.h), and nothing is written.
#include <gtest/gtest.h>

#include <sys/stat.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "support/process.h"
#include "support/run_command.h"
#include "support/test_paths.h"

namespace glow {
namespace {

const std::string kCases = std::string(GLOW_SHARED_MESH_DIR) + "/../robustness-cases";
using test::kDefaultPreset;

#define GLOW_REQUIRE_CASES()                                     \
  if (!std::filesystem::exists(kCases + "/README.md"))           \
  GTEST_SKIP() << "robustness cases not found: " << kCases << " (../shared is absent)"

// One error line, exit 1, no signal, no core.
void expectCleanError(const test::CommandResult& r, const std::string& named) {
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("glow: error: "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(named), std::string::npos) << "the message should name " << named << ": " << r.output;
  EXPECT_EQ(r.output.find("terminate"), std::string::npos) << r.output;
}

TEST(Robustness, EveryRobustnessCaseThroughGlowStrands) {
  GLOW_REQUIRE_CASES();
  test::TempDir dir;
  int checked = 0;
  for (const auto& e : std::filesystem::directory_iterator(kCases)) {
    const std::string file = e.path().string();
    if (e.path().extension() == ".md") continue;
    SCOPED_TRACE(file);
    const std::string out = dir.file(e.path().filename().string() + ".strands.json");
    const auto r = test::runCommand(test::limited(test::cli() + " strands " + file + " --out " + out));
    // steps1e6.json is a valid preset whose strands are few; only solving it is out of budget.
    if (e.path().filename() == "steps1e6.json") {
      EXPECT_EQ(r.exit_code, 0) << r.output;
      continue;
    }
    expectCleanError(r, file);
    EXPECT_FALSE(std::filesystem::exists(out));
    ++checked;
  }
  EXPECT_EQ(checked, 7);
}

TEST(Robustness, TheResourceCasesRenderAsARefusalNamingTheSetting) {
  GLOW_REQUIRE_CASES();
  test::TempDir dir;
  const std::string render = " --spp 1 --resolution 16x12 -o " + dir.file("x.exr");
  auto r = test::runCommand(test::limited(test::cli() + " render " + kCases + "/count1e7.json" + render));
  expectCleanError(r, "count1e7.json: the scene's 10000000 strands (the sum of $.meshes[*].strands.count) needs");
  EXPECT_NE(r.output.find("GLOW_MEMORY_LIMIT"), std::string::npos) << r.output;
  r = test::runCommand(test::limited(test::cli() + " render " + kCases + "/steps1e6.json" + render));
  expectCleanError(r, "steps1e6.json: solving 1001 strands with up to 1000001 table nodes each (discharge.solver.steps = 1000000)");
  r = test::runCommand(test::limited(test::cli() + " solve " + kCases + "/steps1e6.json --out " + dir.file("p.csv")));
  expectCleanError(r, "discharge.solver.steps = 1000000");
  r = test::runCommand(test::limited(test::cli() + " render " + kDefaultPreset + " --spp 1 --resolution 16384x16384 -o " + dir.file("x.exr")));
  expectCleanError(r, "a 16384x16384 film (render.width x render.height, or --resolution) needs");
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.exr")));
}

TEST(Robustness, SourcesThatAreNotRegularFilesAreRefusedAtOnce) {
  test::TempDir dir;
  // /dev/zero under a mesh name, a FIFO (which would block a reader for ever), a directory.
  std::filesystem::create_symlink("/dev/zero", dir.file("zero.obj"));
  ASSERT_EQ(mkfifo(dir.file("fifo.obj").c_str(), 0600), 0);
  std::filesystem::create_directories(dir.file("folder.ply"));
  for (const char* name : {"zero.obj", "fifo.obj", "folder.ply"}) {
    const auto r = test::runCommand(test::limited(test::cli() + " strands " + dir.file(name) + " --out " + dir.file("s.json"), 20));
    expectCleanError(r, dir.file(name) + ": the mesh file is not a regular file");
  }
}

// A preset whose mesh source is `source` (a symlink loop, a long name, a non-UTF-8 name).
std::string presetWithMesh(const test::TempDir& dir, const std::string& source) {
  nlohmann::json j = nlohmann::json::parse(readTextFile(kDefaultPreset));
  j["meshes"] = nlohmann::json::array({{{"name", "m"}, {"source", {{"file", source}}}}});
  const std::string path = dir.file("p.json");
  std::ofstream(path) << j.dump();
  return path;
}

TEST(Robustness, SymlinkLoopsAndOverlongNamesAreErrorsInEveryCommand) {
  test::TempDir dir;
  std::filesystem::create_symlink("b.obj", dir.file("a.obj"));
  std::filesystem::create_symlink("a.obj", dir.file("b.obj"));
  const std::string loopPreset = presetWithMesh(dir, "a.obj");
  const std::string out = dir.file("out.exr");
  for (const std::string& command :
       {" strands " + dir.file("a.obj") + " --out " + dir.file("s.json"), " strands " + loopPreset + " --out " + dir.file("s.json"),
        " solve " + loopPreset + " --out " + dir.file("p.csv"), " render " + loopPreset + " --spp 1 -o " + out}) {
    SCOPED_TRACE(command);
    expectCleanError(test::runCommand(test::cli() + command), "a.obj: cannot open the mesh file: Too many levels of symbolic links");
  }
  const std::string longName = std::string(300, 'n') + ".obj";
  expectCleanError(test::runCommand(test::cli() + " strands " + presetWithMesh(dir, longName) + " --out " + dir.file("s.json")),
                   "File name too long");
  expectCleanError(test::runCommand(test::cli() + " render " + dir.file(longName + ".json") + " -o " + out), "File name too long");
  expectCleanError(test::runCommand(test::cli() + " render " + dir.file("missing.json") + " -o " + out), "missing.json: preset not found");
}

TEST(Robustness, ANonUtf8MeshNameGivesValidJsonOutput) {
  test::TempDir dir;
  const std::string mesh = dir.file("cube\xff\xfe.ply");
  std::ofstream(mesh) << "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
                         "element face 0\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  const auto r = test::runCommand(test::cli() + " strands '" + mesh + "' --out " + dir.file("s.json"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const nlohmann::json j = nlohmann::json::parse(readTextFile(dir.file("s.json")));  // throws on invalid UTF-8
  ASSERT_FALSE(j["messages"].empty());
  EXPECT_NE(j["messages"][0].get<std::string>().find("cube\\xff\\xfe.ply: the mesh has no faces"), std::string::npos) << j.dump();
}

TEST(Robustness, DeeplyNestedPresetsGiveACleanError) {
  test::TempDir dir;
  for (const int depth : {10'000, 100'000, 1'000'000}) {
    const std::string path = dir.file("deep" + std::to_string(depth) + ".json");
    std::ofstream(path) << "{\"format\": \"glow-preset\", \"version\": 1, \"camera\": " << std::string(depth, '[')
                        << std::string(depth, ']') << "}";
    const auto r = test::runCommand(test::limited(test::cli() + " render " + path + " -o " + dir.file("x.exr"), 60));
    expectCleanError(r, path + ": $.camera: expected an object, got [[[...]]]");
  }
}

TEST(Robustness, OutputsOnlyReplaceRegularFilesAndTheFormatComesFromTheExtension) {
  test::TempDir dir;
  const std::string render = test::cli() + " render " + kDefaultPreset + " --spp 1 --resolution 32x18 ";
  expectCleanError(test::runCommand(render + "-o /dev/stdout"), "/dev/stdout: it is a system path");
  expectCleanError(test::runCommand(render + "-o -"), "-: writing to standard output is not supported");
  EXPECT_FALSE(std::filesystem::exists("-"));
  expectCleanError(test::runCommand(render + "-o " + dir.file("x.tif")), "x.tif: -o: the format comes from the extension");
  expectCleanError(test::runCommand(render + "-o " + dir.file("x.exr") + " --png " + dir.file("x.jpg")), "x.jpg: --png: the format comes from");
  expectCleanError(test::runCommand(render + "-o " + dir.file("x.exr") + " --png " + dir.file("y.exr")), "y.exr: --png: the file must end in .png");
  expectCleanError(test::runCommand(render + "-o " + dir.file("none/x.exr")), "does not exist");
  // -o x.png writes a PNG, not EXR data under a .png name.
  const auto png = test::runCommand(render + "-o " + dir.file("x.png"));
  ASSERT_EQ(png.exit_code, 0) << png.output;
  EXPECT_EQ(readTextFile(dir.file("x.png")).substr(1, 3), "PNG");
  EXPECT_TRUE(test::leftoverTemporaries(dir.path.string()).empty());
}

TEST(Robustness, CommandLineValuesAreCheckedByTheParser) {
  for (const char* size : {"abc", "99999999999x1", "0x0", "-5x-5", "16x", "x9", "16x9x2", "16 x9"}) {
    SCOPED_TRACE(size);
    const auto r = test::runCommand(test::cli() + " render " + kDefaultPreset + " --resolution '" + size + "' -o /tmp/never.exr");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("--resolution"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("terminate"), std::string::npos) << r.output;
#ifdef GLOW_EDITOR_PATH
    const auto e = test::runCommand(std::string(GLOW_EDITOR_PATH) + " --size '" + size + "'");
    EXPECT_EQ(e.exit_code, 2) << e.output;
    EXPECT_NE(e.output.find("--size"), std::string::npos) << e.output;
    EXPECT_EQ(e.output.find("terminate"), std::string::npos) << e.output;
#endif
  }
  for (const char* seed : {"-1", "1.5", "x", "18446744073709551616"}) {
    SCOPED_TRACE(seed);
    const auto r = test::runCommand(test::cli() + " render " + kDefaultPreset + " --spp 1 --resolution 8x8 --seed " + seed + " -o /tmp/never.exr");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("--seed"), std::string::npos) << r.output;
  }
}

// --time is honoured within a tile, not after a whole pass (issue 19: a 2 s budget at 4096x2304
// took 32 s). One pass at 2560x1440 takes several seconds on a 2-core machine, well over 1 s.
TEST(Robustness, TimeIsHonouredWithinAPass) {
  test::TempDir dir;
  const auto start = std::chrono::steady_clock::now();
  const auto r = test::runCommand(test::cli() + " render " + kDefaultPreset + " --resolution 2560x1440 --time 1 -o " + dir.file("t.png"));
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("--time ran out during the last pass"), std::string::npos) << r.output;
  const double rendered = std::stod(r.output.substr(r.output.find(" spp in ") + 8));
  std::cout << "[ time     ] --time 1 at 2560x1440: rendering took " << rendered << " s, the command " << seconds << " s\n";
  EXPECT_LT(rendered, 1.5) << "the render ran past its time by more than a few tiles";
}

// Whatever still escapes becomes one line and exit code 1 (the top-level guard). Here a real
// std::bad_alloc: the budget is overridden far above what the address-space limit allows.
TEST(Robustness, AnEscapingExceptionIsOneLineAndExitCodeOne) {
#if defined(__SANITIZE_ADDRESS__)
  // ASan's operator new reports an out-of-memory and aborts instead of throwing std::bad_alloc
  // (even with allocator_may_return_null=1, which only makes malloc return null).
  GTEST_SKIP() << "ASan's allocator aborts on out-of-memory instead of throwing std::bad_alloc; the release suite runs this";
#endif
  test::TempDir dir;
  const std::string limits = "ulimit -v 1048576; ";
  const auto r = test::runCommand(limits + "GLOW_MEMORY_LIMIT=1T " + test::cli() + " render " + kDefaultPreset +
                                  " --spp 1 --resolution 8192x8192 -o " + dir.file("x.exr"));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("glow: error: out of memory"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
}

}  // namespace
}  // namespace glow
