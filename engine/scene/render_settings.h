#pragma once
// How the preset asks to be rendered: film resolution, sample budget, path depth, environment.
#include <cstdint>
#include <string>

#include "core/field_visitors.h"
#include "core/math.h"

namespace glow {

// Light arriving from infinitely far away: a constant colour, or a lat-long HDR image (path
// relative to the preset) scaled by `intensity` and rotated about the up axis.
struct EnvironmentSettings {
  Vec3 color{0.0};
  std::string image;  // empty: constant colour
  std::string colour_space;  // the image's input colour space; empty: from the file
  bool studio = false;  // the built-in studio instead of color and image
  double intensity = 1.0;
  double rotation_deg = 0.0;
  template <class V> void visitFields(V&& v) {
    v("color", color, Range{0.0, 1e6}, "linear RGB radiance (used when image is empty)");
    v("image", image, "lat-long image: OpenEXR, Radiance HDR or PNG, path relative to the preset (empty: constant colour)");
    v("colour_space", colour_space,
      "the image's input colour space, a colour space of the OCIO config (built-in: \"sRGB\", \"Linear Rec.709 "
      "(sRGB)\", \"ACEScg\", \"ACES2065-1\", \"Raw\"); empty: the file's metadata, else sRGB for 8- and 16-bit "
      "images and linear Rec.709 for float ones");
    v("studio", studio,
      "the built-in neutral studio: soft key, fill and rim lights over a grey backdrop, made by Glow "
      "(color and image are then ignored); scaled by intensity, turned by rotation_deg");
    v("intensity", intensity, Range{0.0, 1e6}, "scale of the colour or image");
    v("rotation_deg", rotation_deg, Range{-360.0, 360.0}, "degrees about the up axis");
  }
  bool operator==(const EnvironmentSettings&) const = default;
};

// Which denoiser makes the denoised image: the built-in feature-guided a-trous filter
// (docs/denoiser.md) or Intel Open Image Denoise, when the build has it (GLOW_WITH_OIDN).
enum class DenoiserKind { Builtin, OpenImageDenoise };

struct RenderSettings {
  int64_t width = 960;
  int64_t height = 540;
  int64_t spp = 64;        // samples per pixel for a final render
  int64_t max_depth = 8;   // path vertices after the camera
  uint64_t seed = 0;
  bool adaptive = true;    // spend the samples where the noise is (docs/renderer.md "Adaptive sampling")
  bool denoise = false;
  DenoiserKind denoiser = DenoiserKind::Builtin;
  bool half_float = false;  // EXR colour passes as 16-bit half floats
  template <class V> void visitFields(V&& v) {
    v("width", width, Range{1, 16384}, "pixels");
    v("height", height, Range{1, 16384}, "pixels");
    v("spp", spp, Range{1, 1 << 20}, "samples per pixel of a final render");
    v("max_depth", max_depth, Range{0, 1024}, "path vertices after the camera");
    v("seed", seed, "sampler seed");
    v("adaptive", adaptive,
      "adaptive sampling: spp is the average, a pilot of 4 (2 below 16 spp) measuring where the noise is and "
      "each pixel then taking a power of two, 1/4 to 16 times the rest of the average (unbiased; below 8 spp "
      "uniform); false: every pixel takes spp. Tiles and regions always sample uniformly");
    v("denoise", denoise, "also write the denoised image");
    v("denoiser", denoiser,
      Choices<DenoiserKind>{{{"builtin", DenoiserKind::Builtin}, {"oidn", DenoiserKind::OpenImageDenoise}}},
      "the denoiser of the viewport and of render/export: the built-in filter, or Open Image Denoise "
      "(only in builds configured with GLOW_WITH_OIDN=ON that found it)");
    v("half_float", half_float,
      "EXR colour passes (Combined, Noisy Image, albedos, Emit) as 16-bit half floats; depth, normals, variances "
      "and sample counts stay 32-bit float");
  }
  bool operator==(const RenderSettings&) const = default;
};

}  // namespace glow
