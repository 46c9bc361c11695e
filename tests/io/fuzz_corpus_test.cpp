// Every seed and every crash regression of tests/fuzz through the checks the fuzzers make
// (fuzz/fuzz_targets.h), in every build of the suite: what a fuzzer once broke stays fixed.
#include <gtest/gtest.h>

#include <filesystem>

#include "fuzz/fuzz_targets.h"
#include "io/atomic_file.h"

namespace glow {
namespace {

const std::filesystem::path kFuzz = std::filesystem::path(GLOW_TEST_DATA_DIR).parent_path() / "fuzz";

// The files of tests/fuzz/{corpus,regressions}/<target>/.
std::vector<std::string> inputsOf(const std::string& target) {
  std::vector<std::string> files;
  for (const char* kind : {"corpus", "regressions"}) {
    const auto dir = kFuzz / kind / target;
    if (!std::filesystem::exists(dir)) continue;
    for (const auto& e : std::filesystem::directory_iterator(dir)) files.push_back(e.path().string());
  }
  return files;
}

TEST(FuzzCorpus, EverySeedAndRegressionOfEachTargetPassesItsCheck) {
  fuzz::setUp();
  const std::pair<const char*, MeshFormat> readers[] = {
      {"obj", MeshFormat::Obj}, {"off", MeshFormat::Off}, {"ply", MeshFormat::Ply}, {"stl", MeshFormat::Stl}, {"om", MeshFormat::Om}};
  size_t inputs = 0;
  for (const auto& [target, format] : readers)
    for (const std::string& f : inputsOf(target)) {
      EXPECT_TRUE(fuzz::meshReader(format, readTextFile(f))) << f;
      ++inputs;
    }
  for (const std::string& f : inputsOf("preset")) {
    EXPECT_TRUE(fuzz::presetLoader(readTextFile(f))) << f;
    ++inputs;
  }
  for (const std::string& f : inputsOf("image")) {
    EXPECT_TRUE(fuzz::imageReader(readTextFile(f))) << f;
    ++inputs;
  }
  for (const std::string& f : inputsOf("pipeline")) {
    EXPECT_TRUE(fuzz::strandsAndSolve(readTextFile(f))) << f;
    ++inputs;
  }
  unsetenv("GLOW_MEMORY_LIMIT");
  std::cout << "[ fuzz     ] " << inputs << " seeds and regressions checked\n";
  EXPECT_GE(inputs, 30u);
}

}  // namespace
}  // namespace glow
