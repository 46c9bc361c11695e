#include "core/resources.h"

#include <filesystem>
#include <system_error>

#include "core/error.h"

namespace glow {

namespace fs = std::filesystem;

std::string executableDirectory() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string() : exe.parent_path().string();
}

std::string resourceDirectory() {
  const std::string exeDir = executableDirectory();
  if (exeDir.empty()) throw GlowError("cannot find the resources: /proc/self/exe is unreadable");
  // Installed (bin/ beside share/), then the build tree (share/ beside the executable).
  const fs::path candidates[] = {fs::path(exeDir) / ".." / "share" / "glow", fs::path(exeDir) / "share" / "glow"};
  for (const fs::path& dir : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(dir / "default.json", ec)) return dir.lexically_normal().string();
  }
  throw GlowError("cannot find the resources (share/glow/default.json) next to " + exeDir + ": looked in " +
                  candidates[0].lexically_normal().string() + " and " + candidates[1].lexically_normal().string());
}

std::string resourcePath(const std::string& name) { return resourceDirectory() + "/" + name; }

}  // namespace glow
