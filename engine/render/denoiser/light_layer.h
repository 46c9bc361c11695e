#pragma once
// A light layer: part of the image's radiance that the a-trous levels filter on its own, with
// the buffers that guide it. The denoiser sums its layers' filtered radiance.
//
// With the film's light-path split (PixelSample::emission) there are two: the emission the camera
// sees directly or through glass and mirrors (the glow's and the sky's light, guided by MODEL.md
// section 4's glow-aware buffers, so a strand keeps its edge), and the light scattered by surfaces
// (the beauty minus that emission, demodulated by and guided with the surface behind the glow,
// which is optically thin and hides nothing). A pixel a strand covers in part is then a surface
// pixel for its scattered light and a glow pixel for its emission, instead of a mixture whose
// small mean albedo the filter would divide by. Without the split, the whole beauty is one layer
// guided by the glow-aware buffers.
#include <cstdint>
#include <span>

namespace glow::denoiser {

struct LightLayer {
  int width = 0;
  int height = 0;
  std::span<const float> radiance;  // RGB
  std::span<const float> albedo;    // RGB: the albedo feature, and what demodulation divides by
  std::span<const float> normal;    // XYZ
  std::span<const float> depth;
  std::span<const float> variance;  // of the mean of the radiance's luminance
  std::span<const uint32_t> sampleCount;
  // A hit whose albedo is exactly zero is a glow pixel, a class of its own (MODEL.md section 4);
  // otherwise every hit is a surface pixel.
  bool glowIsOwnClass = true;
  // Filter radiance / albedo (SVGF's untextured illumination) and multiply the albedo back.
  bool demodulated = true;
};

}  // namespace glow::denoiser
