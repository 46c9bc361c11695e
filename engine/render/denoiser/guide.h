#pragma once
// The edge-stopping features of the denoiser, derived once per image from the film's albedo,
// normal and depth buffers: where the filter may exchange light between two pixels.
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "render/denoiser.h"

namespace glow::denoiser {

// Pixels of different classes never exchange light (a hard edge-stop). Glow pixels are the
// first hits on a strand's active region (albedo exactly zero, level-set normal; supplement
// section 3); mixing them with the surfaces or the black background behind them would smear the
// strand's edge and bleed its colour.
enum class PixelClass : int32_t { Background = 0, Glow = 1, Surface = 2 };

// Planes of one image, one value per pixel each, row-major.
struct DenoiserGuide {
  int width = 0;
  int height = 0;
  std::vector<int32_t> pixelClass;  // PixelClass values
  // Unit normal times sqrt(sigma_n / 2) and albedo over sigma_albedo: |f_p - f_q|^2 is the
  // exponent of the normal and albedo weights together (see guide.cpp). Zero on background.
  std::array<std::vector<float>, 6> feature;
  std::vector<float> depth;  // camera distance on hits, 0 on background
  // 1 / (sigma_z |grad z_p|): SVGF's depth exponent per depth unit and pixel of tap distance;
  // 0 on background and when sigma_z is infinite.
  std::vector<float> depthScale;
};

// Overwrites `guide` with the guide of `input`, reusing its storage.
void buildDenoiserGuide(const DenoiserInput& input, const DenoiserSettings& settings,
                        DenoiserGuide& guide);

}  // namespace glow::denoiser
