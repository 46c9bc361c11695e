#include "render/denoiser/illumination.h"

#include "render/denoiser/numerics.h"
#include "render/denoiser/parallel_rows.h"

namespace glow::denoiser {
namespace {

// Albedo channels below this are not divided out: they carry almost no light, and dividing by
// them would only amplify noise. Glow and background pixels (albedo exactly zero) are thus
// filtered as radiance, untouched by demodulation, without a case of their own.
constexpr float kMinDemodulatedAlbedo = 1e-3f;

// What channel value `albedo` divides the beauty by before filtering and multiplies it by after.
float demodulationFactor(const LightLayer& layer, size_t c) {
  const float albedo = layer.albedo[c];
  return layer.demodulated && isUsable(albedo) && albedo >= kMinDemodulatedAlbedo ? albedo : 1.0f;
}

bool isUsableSample(const LightLayer& layer, size_t pixel) {
  if (layer.sampleCount[pixel] == 0) return false;
  for (size_t c = 3 * pixel; c < 3 * pixel + 3; ++c)
    if (!isUsable(layer.radiance[c]) || !isUsable(layer.albedo[c]) || !isUsable(layer.normal[c]))
      return false;
  return isUsable(layer.variance[pixel]) && layer.variance[pixel] >= 0.0f;
}

void demodulatePixel(const LightLayer& layer, const DenoiserGuide& guide, size_t p,
                     Illumination& illumination) {
  const bool usable = isUsableSample(layer, p);
  float factor[3];
  for (int c = 0; c < 3; ++c) {
    factor[c] = demodulationFactor(layer, 3 * p + c);
    illumination.rgb[c][p] = usable ? layer.radiance[3 * p + c] / factor[c] : 0.0f;
  }
  // Var(Y / a) = Var(Y) / a^2, taking the albedo's luminance for a: exact for grey albedo, the
  // film records only the luminance variance.
  const float factorLuminance = luminance(factor[0], factor[1], factor[2]);
  illumination.variance[p] =
      usable ? layer.variance[p] / (factorLuminance * factorLuminance) : 0.0f;
  illumination.sampleClass[p] = usable ? guide.pixelClass[p] : kNoSample;
}

}  // namespace

void demodulate(const LightLayer& layer, const DenoiserGuide& guide,
                Illumination& illumination) {
  const size_t width = static_cast<size_t>(layer.width);
  illumination.resize(width * static_cast<size_t>(layer.height));
  forEachRow(layer.height, [&](int y) {
    for (size_t p = y * width; p < (y + 1) * width; ++p)
      demodulatePixel(layer, guide, p, illumination);
  });
}

void remodulateAdding(const Illumination& illumination, const LightLayer& layer,
                      std::span<float> rgb) {
  const size_t rowValues = 3 * static_cast<size_t>(layer.width);
  forEachRow(layer.height, [&](int y) {
    for (size_t c = y * rowValues; c < (y + 1) * rowValues; ++c)
      rgb[c] += illumination.rgb[c % 3][c / 3] * demodulationFactor(layer, c);
  });
}

}  // namespace glow::denoiser
