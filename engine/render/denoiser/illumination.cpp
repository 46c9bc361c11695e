#include "render/denoiser/illumination.h"

#include <algorithm>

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

// A pixel of one sample has no sample variance (the film reports 0); SVGF estimates it then
// from the spatial neighbourhood instead: here the sample variance of the luminance of the
// same-class 3x3 neighbours that hold samples (the pixel included), one sample each. Edges in
// the window inflate it, which only lets the filter blur a little more on a first pass.
void estimateSingleSampleVariance(const LightLayer& layer, size_t p, Illumination& illumination) {
  const int x = static_cast<int>(p % static_cast<size_t>(layer.width));
  const int y = static_cast<int>(p / static_cast<size_t>(layer.width));
  double sum = 0.0, sqSum = 0.0;
  int count = 0;
  for (int yq = std::max(0, y - 1); yq <= std::min(layer.height - 1, y + 1); ++yq)
    for (int xq = std::max(0, x - 1); xq <= std::min(layer.width - 1, x + 1); ++xq) {
      const size_t q = static_cast<size_t>(yq) * layer.width + xq;
      if (illumination.sampleClass[q] != illumination.sampleClass[p]) continue;
      const double l = luminance(illumination.rgb[0][q], illumination.rgb[1][q], illumination.rgb[2][q]);
      sum += l;
      sqSum += l * l;
      ++count;
    }
  if (count >= 2) illumination.variance[p] = static_cast<float>(std::max(0.0, (sqSum - sum * sum / count) / (count - 1)));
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
  // Reads the colours and classes just written, writes only the variance of its own pixel.
  forEachRow(layer.height, [&](int y) {
    for (size_t p = y * width; p < (y + 1) * width; ++p)
      if (layer.sampleCount[p] == 1 && illumination.sampleClass[p] != kNoSample)
        estimateSingleSampleVariance(layer, p, illumination);
  });
}

void remodulateInto(const Illumination& illumination, const LightLayer& layer,
                      std::span<float> rgb) {
  const size_t rowValues = 3 * static_cast<size_t>(layer.width);
  forEachRow(layer.height, [&](int y) {
    for (size_t c = y * rowValues; c < (y + 1) * rowValues; ++c)
      rgb[c] += illumination.rgb[c % 3][c / 3] * demodulationFactor(layer, c);
  });
}

}  // namespace glow::denoiser
