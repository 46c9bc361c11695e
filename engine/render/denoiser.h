#pragma once
// The built-in feature-guided denoiser (MODEL.md section 4, supplement section 3): an
// edge-avoiding a-trous wavelet filter (Dammertz et al. 2010) whose colour weight is driven by
// the per-pixel variance as in SVGF (Schied et al. 2017), guided by the film's albedo, normal
// and depth buffers. Surfaces are filtered as irradiance (colour divided by albedo). Glow pixels
// (albedo exactly zero, level-set normal) and background pixels (no hit) are classes of their
// own that never exchange light with each other or with surfaces, so a strand's edge stays crisp.
// Given the film's light-path split, the emission the camera sees directly and the light the
// surfaces scatter are filtered apart, each with its own guide (render/denoiser/light_layer.h).
//
// The result is a pure function of the input: the same on any thread count and on any thread,
// whatever floating-point environment the caller runs in (core/float_environment.h), always finite.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "render/film.h"
#include "scene/render_settings.h"

namespace glow {

// One image's film buffers, row-major from the top-left pixel; the caller keeps them alive.
// RGB and XYZ buffers hold 3 floats per pixel, the others one value per pixel.
struct DenoiserInput {
  int width = 0;
  int height = 0;
  std::span<const float> beauty;    // linear HDR radiance, RGB
  std::span<const float> albedo;    // first-surface albedo, RGB; exactly zero on glow pixels
  std::span<const float> normal;    // world-space normal, XYZ; zero-length where nothing was hit
  std::span<const float> depth;     // camera distance; 0, +inf or non-finite where nothing was hit
  std::span<const float> variance;  // variance of the mean of beauty luminance (sample var / N)
  std::span<const uint32_t> sampleCount;  // samples per pixel; 0 means the pixel holds no data

  // Optional, all given or all empty: the film's light-path split (PixelSample::emission). With
  // it the built-in denoiser filters the emission seen directly (guided by the buffers above) and
  // the scattered rest (guided by the first surface behind the glow) apart
  // (render/denoiser/light_layer.h).
  std::span<const float> emission{};           // RGB, part of the beauty
  std::span<const float> emissionVariance{};   // variance of the mean of its luminance
  std::span<const float> scatteredVariance{};  // the same of beauty minus emission
  std::span<const float> surfaceAlbedo{};      // RGB, first surface behind the glow
  std::span<const float> surfaceNormal{};      // XYZ
  std::span<const float> surfaceDepth{};

  bool hasLightPathSplit() const { return !emission.empty(); }
};

// Every buffer of a resolved film, the light-path split included.
DenoiserInput denoiserInput(const FilmBuffers& film);

// The most a-trous levels a DenoiserSettings may ask for (its last level's taps are 512 px apart).
inline constexpr int kMaxDenoiserIterations = 10;

// Every key, its default and its range are listed in docs/denoiser.md.
struct DenoiserSettings {
  // A-trous levels; level i spaces its 5x5 taps 2^i pixels apart, so the filter reaches
  // 2 * (2^iterations - 1) pixels. 0 returns the beauty up to rounding, missing pixels as
  // zero. Range [0, kMaxDenoiserIterations].
  int iterations = 5;
  // SVGF's sigma_l: the luminance weight exp(-|l_p - l_q| / (sigma_l sqrt(g3x3(Var l_p))))
  // measures differences in standard deviations of the local, prefiltered variance.
  // Larger blurs more; +inf ignores colour. Range (0, +inf].
  float sigmaColor = 2.0f;
  // SVGF's sigma_n: exponent of the normal weight max(0, n_p . n_q)^sigma_n.
  // Larger keeps more detail; 0 ignores normals. Range [0, +inf).
  float sigmaNormal = 128.0f;
  // Dammertz et al. sigma of the albedo weight exp(-|a_p - a_q|^2 / sigma^2).
  // Larger blurs across albedo edges; +inf ignores albedo. Range (0, +inf].
  float sigmaAlbedo = 0.1f;
  // SVGF's sigma_z: the depth weight exp(-|z_p - z_q| / (sigma_z |grad z_p| |p - q|)) measures
  // depth differences against the local depth gradient times the tap distance.
  // Larger blurs across depth edges; +inf ignores depth. Range (0, +inf].
  float sigmaDepth = 1.0f;
};

struct DenoisedImage {
  int width = 0;
  int height = 0;
  std::vector<float> rgb;  // 3 floats per pixel, row-major like the input
};

// Throws GlowError naming the offending buffer or setting when sizes or ranges are wrong.
// Pixels whose radiance, albedo, normal or variance is non-finite (or whose sample count is 0)
// count as missing, layer by layer (with the light-path split: emission and its variance, or
// beauty minus emission with the surface buffers and the scattered variance): they lend no
// weight to their neighbours and are filled from them.
DenoisedImage denoise(const DenoiserInput& input, const DenoiserSettings& settings = {});
// The denoiser a preset chose (render.denoiser): the built-in filter with default settings, or
// Open Image Denoise (render/oidn_denoiser.h; throws GlowError in builds without it).
DenoisedImage denoise(const DenoiserInput& input, DenoiserKind kind);

namespace denoiser {
struct Workspace;
}

// The same filter for a stream of images, such as the editor's progressive passes: it keeps its
// buffers (about 85 bytes per pixel, and the image) between calls instead of allocating them
// afresh, which can cost more than the filtering where page faults are slow (docs/denoiser.md).
// One call at a time: each call runs on the TBB pool already.
class Denoiser {
 public:
  Denoiser();
  ~Denoiser();
  Denoiser(Denoiser&&) noexcept;
  Denoiser& operator=(Denoiser&&) noexcept;

  // What glow::denoise returns, bit for bit; valid until the next call.
  const DenoisedImage& denoise(const DenoiserInput& input, const DenoiserSettings& settings = {});
  // With the preset's choice of denoiser, as glow::denoise(input, kind).
  const DenoisedImage& denoise(const DenoiserInput& input, DenoiserKind kind);

 private:
  std::unique_ptr<denoiser::Workspace> workspace_;
};

}  // namespace glow
