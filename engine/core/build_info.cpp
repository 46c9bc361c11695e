#include "core/build_info.h"

#include <OpenColorIO/OpenColorABI.h>
#include <OpenEXR/OpenEXRConfig.h>
#include <embree3/rtcore_config.h>
#include <ft2build.h>
#include FT_FREETYPE_H
#include <png.h>
#include <openvdb/version.h>

#include <sstream>

#include "core/build_config.h"

namespace glow {

std::string glowVersion() { return GLOW_VERSION_STRING; }

std::string softwareName() { return "glow " + glowVersion(); }

std::string buildDescription(const std::string& program) {
  std::ostringstream out;
  out << program << " " << glowVersion() << "\n"
      << "build: " << GLOW_BUILD_TYPE << ", " << GLOW_COMPILER << (GLOW_SANITIZERS ? ", ASan+UBSan" : "") << "\n"
#ifdef GLOW_HAVE_OIDN
      << "denoisers: builtin, oidn (Open Image Denoise: on)\n"
#else
      << "denoisers: builtin (Open Image Denoise: off)\n"
#endif
      << "libraries: OpenEXR " << OPENEXR_VERSION_STRING << ", libpng " << PNG_LIBPNG_VER_STRING << ", FreeType "
      << FREETYPE_MAJOR << "." << FREETYPE_MINOR << "." << FREETYPE_PATCH << ", OpenColorIO " << OCIO_VERSION << ", OpenVDB " << OPENVDB_LIBRARY_VERSION_STRING << ", Embree "
      << RTC_VERSION_STRING << "\n";
  return out.str();
}

}  // namespace glow
