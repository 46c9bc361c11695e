#pragma once
// The levels of the edge-avoiding a-trous wavelet transform (Dammertz et al. 2010) with the
// variance-driven edge-stopping functions and variance propagation of SVGF (Schied et al. 2017).
#include <cstdint>
#include <vector>

#include "render/denoiser/guide.h"
#include "render/denoiser/illumination.h"

namespace glow::denoiser {

// The inputs of a level's luminance weight, per pixel.
struct LevelGuide {
  Plane<float> luminance;  // l_p
  // 1 / (sigma_l sqrt(g3x3(Var_p))), the luminance exponent per unit of luminance; 0 where the
  // pixel holds no sample, whose luminance means nothing.
  Plane<float> luminanceScale;
  // 1 where the pixel holds a sample whose prefiltered variance is exactly zero: a noise-free
  // neighbourhood has nothing to denoise, so the pixel keeps its value.
  Plane<uint8_t> noiseFree;
  // Per run of kNoiseFreeRunLength pixels of a row (row-major, ceil(width / kNoiseFreeRunLength)
  // per row): 0 where every pixel is noise-free, so the run is copied without visiting its taps.
  // In the emission layer (light_layer.h) that is most of the image. The previous level's flags
  // beside them: a run noise-free then, with the runs around it, needs neither its guide updated
  // nor its copy made again.
  std::vector<uint8_t> runNeedsFiltering, runNeededFiltering;
};

inline constexpr int kNoiseFreeRunLength = 32;

// Working storage of filterLevels, kept by the caller so that a stream of images reuses it.
struct AtrousBuffers {
  Illumination filtered;
  LevelGuide levelGuide;
};

// Level i convolves with the 5x5 B3-spline kernel h, its taps 2^i pixels apart, weighted by the
// edge-stopping function w(p, q):
//   c'(p)   = sum_q h(q) w(p,q) c(q) / sum_q h(q) w(p,q)
//   Var'(p) = sum_q h(q)^2 w(p,q)^2 Var(q) / (sum_q h(q) w(p,q))^2
//   w(p,q)  = exp(-|l_p - l_q| / (sigma_l sqrt(g3x3(Var_p)))          luminance (SVGF)
//                 -|z_p - z_q| / (sigma_z |grad z_p| |p - q|)          depth (SVGF)
//                 -(sigma_n / 2) |n_p - n_q|^2 - |a_p - a_q|^2 / sigma_a^2)   normal, albedo
//             * [class of p = class of q's sample] (kNoSample where q holds none)
// A pixel without a sample takes no luminance weight: it is filled from its neighbours. A pixel
// with a sample and a prefiltered variance of exactly zero keeps its value (LevelGuide).
// Runs levels 0 .. settings.iterations - 1 over `illumination`, in place.
void filterLevels(Illumination& illumination, const DenoiserGuide& guide,
                  const DenoiserSettings& settings, AtrousBuffers& buffers);

}  // namespace glow::denoiser
