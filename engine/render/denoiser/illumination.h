#pragma once
// What the a-trous levels filter: the beauty divided by albedo ("untextured illumination" in
// SVGF), with the variance of its luminance and whether each pixel holds a sample. Dividing out
// albedo lets the filter blur lighting noise without blurring texture; the albedo is multiplied
// back afterwards.
#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "render/denoiser.h"
#include "render/denoiser/guide.h"
#include "render/denoiser/light_layer.h"
#include "render/denoiser/plane.h"

namespace glow::denoiser {

// Rec. 709 relative luminance of linear RGB, the luminance the film's variance refers to.
inline float luminance(float r, float g, float b) {
  return 0.2126f * r + 0.7152f * g + 0.0722f * b;
}

struct Illumination {
  std::array<Plane<float>, 3> rgb;
  Plane<float> variance;  // of the luminance of rgb's mean estimate
  // The pixel's PixelClass where it holds a usable estimate, kNoSample where it is missing
  // (never sampled, or non-finite input): the class a pixel must have to take light from it.
  Plane<int32_t> sampleClass;

  void resize(size_t pixels) {
    for (auto& plane : rgb) plane.resize(pixels);
    variance.resize(pixels);
    sampleClass.resize(pixels);
  }
};

// Overwrites `illumination` with the usable radiance of `layer`, divided by its albedo if the
// layer is demodulated, reusing its storage. Missing pixels get zero colour and variance.
void demodulate(const LightLayer& layer, const DenoiserGuide& guide, Illumination& illumination);

// Multiplies the albedo back in (if the layer is demodulated) and adds the result to `rgb`,
// interleaved RGB (3 floats per pixel).
void remodulateInto(const Illumination& illumination, const LightLayer& layer, std::span<float> rgb);

}  // namespace glow::denoiser
