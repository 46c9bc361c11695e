#pragma once
// Where the files of resources/ (the default scene, the gas data) are found at run time:
// $GLOW_RESOURCE_DIR when set; else this build's source tree (GLOW_RESOURCE_DIR, so a build
// uses its own tree's files); else the installed copy (share/glow under the install prefix,
// GLOW_INSTALLED_RESOURCE_DIR) for an installed glow whose source tree is gone.
#include <cstdlib>
#include <filesystem>
#include <string>

namespace glow {

inline std::string resourcePath(const std::string& name) {
  if (const char* dir = std::getenv("GLOW_RESOURCE_DIR"); dir && *dir) return std::string(dir) + "/" + name;
  const std::string built = std::string(GLOW_RESOURCE_DIR) + "/" + name;
#ifdef GLOW_INSTALLED_RESOURCE_DIR
  if (!std::filesystem::exists(built)) return std::string(GLOW_INSTALLED_RESOURCE_DIR) + "/" + name;
#endif
  return built;
}

}  // namespace glow
