// Data flows one way through the folders (the brief: "a lower folder never includes a higher
// one"): engine/core at the bottom; the model (scene/, strands/, discharge/: the Scene value type
// and the stages' settings and algorithms) on it; io/ (presets, mesh files) above; render/
// above io; pipeline/ (the stages, the live session, the final render) at the top of the engine;
// ui/ and app/ above the engine, and no engine file includes a test's support header. Also: no
// include cycle between engine files.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>

namespace glow {
namespace {

namespace fs = std::filesystem;

const fs::path kRoot = fs::path(GLOW_RESOURCE_DIR).parent_path();

int rankOf(const std::string& folder) {
  static const std::map<std::string, int> ranks = {{"core", 0},   {"scene", 1},  {"strands", 1},   {"discharge", 1},
                                                   {"io", 2},     {"render", 3}, {"pipeline", 4},  {"document", 5},
                                                   {"editor", 5}, {"panels", 5}, {"script", 5},    {"viewport", 5}};
  const auto it = ranks.find(folder);
  return it == ranks.end() ? 99 : it->second;
}

// The quoted includes of a file: `#include "x/y.h"`, spaces allowed around the '#'. (No
// std::regex: GCC 12 warns inside <regex> under the sanitizer build's -O2.)
std::vector<std::string> includesOf(const fs::path& file) {
  std::vector<std::string> out;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    size_t at = line.find_first_not_of(" \t");
    if (at == std::string::npos || line[at] != '#') continue;
    at = line.find_first_not_of(" \t", at + 1);
    if (at == std::string::npos || line.compare(at, 7, "include") != 0) continue;
    const size_t open = line.find_first_not_of(" \t", at + 7);
    if (open == std::string::npos || line[open] != '"') continue;
    const size_t close = line.find('"', open + 1);
    if (close != std::string::npos) out.push_back(line.substr(open + 1, close - open - 1));
  }
  return out;
}

bool isSource(const fs::path& p) {
  const std::string e = p.extension().string();
  return e == ".h" || e == ".cpp" || e == ".inl";
}

TEST(Layering, NoFolderIncludesAHigherOne) {
  std::vector<std::string> violations;
  size_t files = 0;
  for (const char* top : {"engine", "ui"})
    for (const auto& entry : fs::recursive_directory_iterator(kRoot / top)) {
      if (!isSource(entry.path())) continue;
      ++files;
      const fs::path rel = fs::relative(entry.path(), kRoot / top);
      const std::string own = rel.begin()->string();
      for (const std::string& inc : includesOf(entry.path())) {
        const std::string folder = inc.substr(0, inc.find('/'));
        if (inc.find('/') == std::string::npos) continue;  // a sibling in its own folder
        if (folder == "support") violations.push_back(std::string(top) + "/" + rel.string() + " includes " + inc);
        else if (rankOf(folder) > rankOf(own))
          violations.push_back(std::string(top) + "/" + rel.string() + " (" + own + ") includes " + inc);
      }
    }
  EXPECT_GT(files, 100u) << "the source tree was not found under " << kRoot;
  for (const std::string& v : violations) ADD_FAILURE() << v;
}

TEST(Layering, EngineFilesIncludeEachOtherWithoutCycles) {
  const fs::path engine = kRoot / "engine";
  std::map<std::string, std::vector<std::string>> graph;
  for (const auto& entry : fs::recursive_directory_iterator(engine))
    if (isSource(entry.path())) {
      const std::string self = fs::relative(entry.path(), engine).string();
      for (const std::string& inc : includesOf(entry.path()))
        if (fs::exists(engine / inc)) graph[self].push_back(inc);
    }
  std::map<std::string, int> state;  // 1: on the stack, 2: done
  std::vector<std::string> stack;
  std::function<bool(const std::string&)> visit = [&](const std::string& f) {
    state[f] = 1;
    stack.push_back(f);
    for (const std::string& g : graph[f]) {
      if (state[g] == 1) {
        std::string cycle;
        for (auto it = std::find(stack.begin(), stack.end(), g); it != stack.end(); ++it) cycle += *it + " -> ";
        ADD_FAILURE() << "include cycle: " << cycle << g;
        return false;
      }
      if (state[g] == 0 && !visit(g)) return false;
    }
    stack.pop_back();
    state[f] = 2;
    return true;
  };
  for (const auto& [f, _] : graph)
    if (state[f] == 0) {
      ASSERT_TRUE(visit(f));
    }
}

}  // namespace
}  // namespace glow
