#pragma once
// What the a-trous levels filter: the beauty divided by albedo ("untextured illumination" in
// SVGF), with the variance of its luminance and whether each pixel holds a sample. Dividing out
// albedo lets the filter blur lighting noise without blurring texture; the albedo is multiplied
// back afterwards.
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "render/denoiser.h"

namespace glow::denoiser {

// Rec. 709 relative luminance of linear RGB, the luminance the film's variance refers to.
inline float luminance(float r, float g, float b) {
  return 0.2126f * r + 0.7152f * g + 0.0722f * b;
}

// Planes of one image, one float per pixel each, row-major.
struct Illumination {
  std::array<std::vector<float>, 3> rgb;
  std::vector<float> variance;  // of the luminance of rgb's mean estimate
  // 1 where the pixel holds a usable estimate, 0 where it is missing (never sampled or
  // non-finite input): the factor of the pixel's weight as a neighbour.
  std::vector<float> sampleWeight;

  void resize(size_t pixels) {
    for (auto& plane : rgb) plane.resize(pixels);
    variance.resize(pixels);
    sampleWeight.resize(pixels);
  }
};

// Overwrites `illumination` with the usable beauty of `input` divided by its albedo, reusing
// its storage. Missing pixels get all zeros.
void demodulate(const DenoiserInput& input, Illumination& illumination);

// Multiplies the albedo back in and writes interleaved RGB (3 floats per pixel).
void remodulate(const Illumination& illumination, const DenoiserInput& input, std::span<float> rgb);

}  // namespace glow::denoiser
