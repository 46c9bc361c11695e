#include "core/resources.h"

#include <dlfcn.h>

#include <filesystem>
#include <vector>
#include <system_error>

#include "core/error.h"

namespace glow {

namespace fs = std::filesystem;

std::string executableDirectory() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

std::string moduleDirectory() {
  Dl_info info{};
  if (dladdr(reinterpret_cast<void*>(&moduleDirectory), &info) == 0 || !info.dli_fname) return "";
  std::error_code ec;
  const fs::path module = fs::canonical(info.dli_fname, ec);
  return ec ? std::string() : module.parent_path().string();
}

std::string resourceDirectory() {
  // bin/ beside share/ (installed), share/ beside the executable (the build tree), and for the
  // Python module python/ or lib/python3/dist-packages/ below them.
  std::vector<fs::path> looked;
  for (const std::string& start : {executableDirectory(), moduleDirectory()}) {
    if (start.empty()) continue;
    fs::path dir = start;
    for (int up = 0; up <= 3; ++up, dir = dir.parent_path()) {
      const fs::path candidate = (dir / "share" / "glow").lexically_normal();
      std::error_code ec;
      if (fs::is_regular_file(candidate / "default.json", ec)) return candidate.string();
      looked.push_back(candidate);
      if (dir == dir.root_path()) break;
    }
  }
  std::string list;
  for (const fs::path& p : looked) list += (list.empty() ? "" : ", ") + p.string();
  throw GlowError("cannot find the resources (share/glow/default.json): looked in " + list);
}

std::string resourcePath(const std::string& name) { return resourceDirectory() + "/" + name; }

}  // namespace glow
