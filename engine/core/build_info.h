#pragma once
// What this build is: version, build type, compiler and the optional features compiled in, for
// `glow --version`, `glow-editor --version` and the EXR's software attribute.
#include <string>

namespace glow {

// "0.1.0"
std::string glowVersion();
// "glow 0.1.0": the EXR's software attribute and the first line of --version.
std::string softwareName();
// Several lines: the version, build type, compiler, sanitizers, OIDN on/off and the versions of
// the libraries that decide what a file contains (OpenEXR, libpng, FreeType, OpenColorIO,
// OpenVDB, Embree).
std::string buildDescription(const std::string& program);

}  // namespace glow
