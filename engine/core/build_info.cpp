#include "core/build_info.h"

#include <OpenColorIO/OpenColorABI.h>
#include <OpenEXR/OpenEXRConfig.h>
#include <OpenImageIO/oiioversion.h>
#include <embree3/rtcore_config.h>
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
      << "libraries: OpenImageIO " << OIIO_VERSION_STRING << ", OpenEXR " << OPENEXR_VERSION_STRING
      << ", OpenColorIO " << OCIO_VERSION << ", OpenVDB " << OPENVDB_LIBRARY_VERSION_STRING << ", Embree "
      << RTC_VERSION_STRING << "\n";
  return out.str();
}

}  // namespace glow
