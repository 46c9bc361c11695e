#pragma once
// Where the installed data lives. Resources (the default scene, the gas data as a file) are found
// relative to the running executable, never through a path of the source tree, so a copied,
// installed or packaged glow works on any machine (issue 14):
//   <prefix>/bin/glow      ->  <prefix>/share/glow/     (installed, the .deb)
//   build/<config>/glow    ->  build/<config>/share/glow/  (the build tree mirrors it)
// The gas library itself is compiled in (discharge/gas.h), so the engine needs no file at all.
#include <string>

namespace glow {

// The directory of the running executable (/proc/self/exe), or "" when it cannot be known.
std::string executableDirectory();
// <prefix>/share/glow for the running executable. Throws GlowError naming the places looked at.
std::string resourceDirectory();
// resourceDirectory() + "/" + name.
std::string resourcePath(const std::string& name);

}  // namespace glow
