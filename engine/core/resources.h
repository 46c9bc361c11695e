#pragma once
// Where the installed data lives. Resources (the default scene, the gas data as a file) are found
// relative to the running executable, or to the Python module the engine is linked into, never
// through a path of the source tree, so a copied, installed or packaged glow works on any machine
// (issue 14):
//   <prefix>/bin/glow      ->  <prefix>/share/glow/     (installed, the .deb)
//   build/<config>/glow    ->  build/<config>/share/glow/  (the build tree mirrors it)
//   <prefix>/lib/python3/dist-packages/glow.so, build/<config>/python/glow.so  ->  the same
// The gas library itself is compiled in (discharge/gas.h), so the engine needs no file at all.
#include <string>

namespace glow {

// The directory of the running executable (/proc/self/exe), or "" when it cannot be known.
std::string executableDirectory();
// The directory of the executable or shared object holding this code (dladdr), or "".
std::string moduleDirectory();
// The first share/glow holding default.json in the executable's or the module's directory or one
// of its three parents. Throws GlowError naming the places looked at.
std::string resourceDirectory();
// resourceDirectory() + "/" + name.
std::string resourcePath(const std::string& name);

}  // namespace glow
