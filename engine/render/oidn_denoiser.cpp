#include "render/oidn_denoiser.h"

#include <cmath>

#include "core/error.h"

#if defined(GLOW_HAVE_OIDN)
#include <OpenImageDenoise/oidn.h>
#endif

namespace glow {

void requireDenoiser(DenoiserKind kind) {
  if (kind == DenoiserKind::OpenImageDenoise && !openImageDenoiseAvailable())
    throw GlowError(
        "render.denoiser \"oidn\": this build has no Open Image Denoise (configure with -DGLOW_WITH_OIDN=ON where "
        "the library is installed); use \"builtin\"");
}

#if defined(GLOW_HAVE_OIDN)

namespace {

// OIDN wants finite values; the film marks missing data with non-finite ones.
std::vector<float> finiteCopy(std::span<const float> v) {
  std::vector<float> out(v.begin(), v.end());
  for (float& x : out)
    if (!std::isfinite(x)) x = 0.0f;
  return out;
}

}  // namespace

bool openImageDenoiseAvailable() { return true; }

DenoisedImage denoiseWithOpenImageDenoise(const DenoiserInput& input) {
  const size_t pixels = static_cast<size_t>(input.width) * input.height;
  if (input.beauty.size() != 3 * pixels || input.albedo.size() != 3 * pixels || input.normal.size() != 3 * pixels)
    throw GlowError("Open Image Denoise: beauty, albedo and normal must hold 3 floats per pixel");
  std::vector<float> color = finiteCopy(input.beauty), albedo = finiteCopy(input.albedo),
                     normal = finiteCopy(input.normal);
  DenoisedImage out{input.width, input.height, std::vector<float>(3 * pixels, 0.0f)};
  const size_t w = static_cast<size_t>(input.width), h = static_cast<size_t>(input.height);
  // The CPU device: the images are shared host memory, which a GPU device (OIDN 2) cannot read.
  OIDNDevice device = oidnNewDevice(OIDN_DEVICE_TYPE_CPU);
  oidnCommitDevice(device);
  OIDNFilter filter = oidnNewFilter(device, "RT");
  oidnSetSharedFilterImage(filter, "color", color.data(), OIDN_FORMAT_FLOAT3, w, h, 0, 0, 0);
  oidnSetSharedFilterImage(filter, "albedo", albedo.data(), OIDN_FORMAT_FLOAT3, w, h, 0, 0, 0);
  oidnSetSharedFilterImage(filter, "normal", normal.data(), OIDN_FORMAT_FLOAT3, w, h, 0, 0, 0);
  oidnSetSharedFilterImage(filter, "output", out.rgb.data(), OIDN_FORMAT_FLOAT3, w, h, 0, 0, 0);
#if OIDN_VERSION_MAJOR >= 2
  oidnSetFilterBool(filter, "hdr", true);
#else
  oidnSetFilter1b(filter, "hdr", true);
#endif
  oidnCommitFilter(filter);
  oidnExecuteFilter(filter);
  const char* message = nullptr;
  const bool failed = oidnGetDeviceError(device, &message) != OIDN_ERROR_NONE;
  const std::string text = failed && message ? message : "unknown error";
  oidnReleaseFilter(filter);
  oidnReleaseDevice(device);
  if (failed) throw GlowError("Open Image Denoise: " + text);
  return out;
}

#else

bool openImageDenoiseAvailable() { return false; }

DenoisedImage denoiseWithOpenImageDenoise(const DenoiserInput&) {
  requireDenoiser(DenoiserKind::OpenImageDenoise);
  return {};
}

#endif

}  // namespace glow
