#pragma once
// Where tests find the shared meshes (read from ../shared at test time, never copied) and the CLI.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace glow::test {

inline std::string sharedMesh(const std::string& name) { return std::string(GLOW_SHARED_MESH_DIR) + "/" + name; }

#ifdef GLOW_RESOURCE_DIR
// The default scene the editor opens and the README renders.
inline const std::string kDefaultPreset = std::string(GLOW_RESOURCE_DIR) + "/default.json";
#endif

// Skips the calling test, saying why, when ../shared is absent (the brief's rule).
#define GLOW_REQUIRE_SHARED_MESH(path)                                                   \
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared mesh not found: " << (path) \
                                                   << " (../shared is absent)"

// Writes a test's input file.
inline void writeTextFile(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// A fresh directory under the system temp dir, removed when the object dies.
struct TempDir {
  std::filesystem::path path;
  TempDir() {
    path = std::filesystem::temp_directory_path() /
           ("glow_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() { std::filesystem::remove_all(path); }
  std::string file(const std::string& name) const { return (path / name).string(); }
};

}  // namespace glow::test
