#pragma once
// The edge-stopping features of the denoiser, derived once per image from the film's albedo,
// normal and depth buffers: where the filter may exchange light between two pixels.
#include <array>
#include <cstdint>

#include "render/denoiser.h"
#include "render/denoiser/light_layer.h"
#include "render/denoiser/plane.h"

namespace glow::denoiser {

// Pixels of different classes never exchange light (a hard edge-stop). Glow pixels are the
// first hits on a strand's active region (albedo exactly zero, level-set normal; supplement
// section 3); mixing them with the surfaces or the black background behind them would smear the
// strand's edge and bleed its colour.
enum class PixelClass : int32_t { Background = 0, Glow = 1, Surface = 2 };
// Stands for the class of a pixel without a sample: equal to no PixelClass, it lends no weight.
inline constexpr int32_t kNoSample = -1;

struct DenoiserGuide {
  int width = 0;
  int height = 0;
  Plane<int32_t> pixelClass;  // PixelClass values
  // The features f = (unit normal times sqrt(sigma_n / 2), albedo over sigma_albedo), zero on
  // background, as bfloat16 pairs (f0, f1), (f2, f3), (f4, f5): |f_p - f_q|^2 is the exponent of
  // the normal and albedo weights together (see guide.cpp). Packed, because the a-trous tap
  // loop is bound by the bytes it reads, and these are most of them.
  std::array<Plane<uint32_t>, 3> featurePairs;
  Plane<float> depth;  // camera distance on hits, 0 on background
  // 1 / (sigma_z |grad z_p|): SVGF's depth exponent per depth unit and pixel of tap distance;
  // 0 on background and when sigma_z is infinite.
  Plane<float> depthScale;
};

// Overwrites `guide` with the guide of `layer`, reusing its storage.
void buildDenoiserGuide(const LightLayer& layer, const DenoiserSettings& settings,
                        DenoiserGuide& guide);

}  // namespace glow::denoiser
