#include "render/denoiser.h"

#include <cmath>
#include <string>
#include <utility>

#include "core/error.h"
#include "core/float_environment.h"
#include "render/denoiser/atrous.h"
#include "render/denoiser/guide.h"
#include "render/denoiser/illumination.h"
#include "render/denoiser/light_layer.h"
#include "render/oidn_denoiser.h"

namespace glow {
namespace {

void requireSize(const char* buffer, size_t actual, size_t expected) {
  if (actual != expected)
    throw GlowError("denoiser input: buffer '" + std::string(buffer) + "' has " +
                    std::to_string(actual) + " values, expected " + std::to_string(expected));
}

void validate(const DenoiserInput& input) {
  if (input.width < 0 || input.height < 0)
    throw GlowError("denoiser input: image size " + std::to_string(input.width) + "x" +
                    std::to_string(input.height) + " is negative");
  const size_t pixels = static_cast<size_t>(input.width) * static_cast<size_t>(input.height);
  requireSize("beauty", input.beauty.size(), 3 * pixels);
  requireSize("albedo", input.albedo.size(), 3 * pixels);
  requireSize("normal", input.normal.size(), 3 * pixels);
  requireSize("depth", input.depth.size(), pixels);
  requireSize("variance", input.variance.size(), pixels);
  requireSize("sampleCount", input.sampleCount.size(), pixels);
  if (!input.hasLightPathSplit()) {
    const bool partOfASplit = !input.emissionVariance.empty() || !input.scatteredVariance.empty() ||
                              !input.surfaceAlbedo.empty() || !input.surfaceNormal.empty() || !input.surfaceDepth.empty();
    if (partOfASplit)
      throw GlowError("denoiser input: buffer 'emission' is empty but other buffers of the light-path split are given "
                      "(give all of emission, emissionVariance, scatteredVariance, surfaceAlbedo, surfaceNormal, "
                      "surfaceDepth, or none)");
    return;
  }
  requireSize("emission", input.emission.size(), 3 * pixels);
  requireSize("emissionVariance", input.emissionVariance.size(), pixels);
  requireSize("scatteredVariance", input.scatteredVariance.size(), pixels);
  requireSize("surfaceAlbedo", input.surfaceAlbedo.size(), 3 * pixels);
  requireSize("surfaceNormal", input.surfaceNormal.size(), 3 * pixels);
  requireSize("surfaceDepth", input.surfaceDepth.size(), pixels);
}

// The whole beauty, guided by the glow-aware buffers.
denoiser::LightLayer beautyLayer(const DenoiserInput& in) {
  return denoiser::LightLayer{in.width, in.height, in.beauty, in.albedo, in.normal, in.depth, in.variance, in.sampleCount,
                    /*glowIsOwnClass=*/true, /*demodulated=*/true};
}

// The emission seen directly: glow pixels keep their class; emission is not reflected light, so
// it is not divided by an albedo.
denoiser::LightLayer emissionLayer(const DenoiserInput& in) {
  return denoiser::LightLayer{in.width,  in.height, in.emission, in.albedo, in.normal, in.depth, in.emissionVariance,
                    in.sampleCount, /*glowIsOwnClass=*/true, /*demodulated=*/false};
}

// The scattered light, beauty minus emission (written to `radiance`), guided by the surfaces
// behind the glow: every hit is a surface pixel.
denoiser::LightLayer scatteredLayer(const DenoiserInput& in, std::vector<float>& radiance) {
  radiance.resize(in.beauty.size());
  for (size_t i = 0; i < radiance.size(); ++i) {
    const float d = in.beauty[i] - in.emission[i];
    radiance[i] = d < 0.0f ? 0.0f : d;  // rounding; a NaN stays NaN, and the pixel missing
  }
  return denoiser::LightLayer{in.width,         in.height,        radiance,          in.surfaceAlbedo,
                    in.surfaceNormal, in.surfaceDepth, in.scatteredVariance, in.sampleCount,
                    /*glowIsOwnClass=*/false, /*demodulated=*/true};
}

void requireSetting(const char* key, double value, bool inRange, const char* range) {
  if (!inRange)
    throw GlowError("denoiser settings: " + std::string(key) + " = " + std::to_string(value) +
                    " is out of range " + range);
}

// The ranges of docs/denoiser.md. Comparisons are written so that NaN fails them.
void validate(const DenoiserSettings& s) {
  requireSetting("iterations", s.iterations,
                 s.iterations >= 0 && s.iterations <= kMaxDenoiserIterations,
                 ("[0, " + std::to_string(kMaxDenoiserIterations) + "]").c_str());
  requireSetting("sigmaColor", s.sigmaColor, s.sigmaColor > 0.0f, "(0, +inf]");
  requireSetting("sigmaNormal", s.sigmaNormal,
                 s.sigmaNormal >= 0.0f && std::isfinite(s.sigmaNormal), "[0, +inf)");
  requireSetting("sigmaAlbedo", s.sigmaAlbedo, s.sigmaAlbedo > 0.0f, "(0, +inf]");
  requireSetting("sigmaDepth", s.sigmaDepth, s.sigmaDepth > 0.0f, "(0, +inf]");
}

}  // namespace

namespace denoiser {

// Everything one call computes, kept by a Denoiser for the next.
struct Workspace {
  DenoiserGuide guide;
  Illumination illumination;
  AtrousBuffers atrous;
  std::vector<float> scatteredRadiance;
  DenoisedImage image;

  void denoise(const DenoiserInput& input, const DenoiserSettings& settings) {
    // The calling thread's part (the scattered radiance, what runs between the passes); the
    // passes' tasks set it again for themselves (core/float_environment.h).
    const ScopedFloatEnvironment environment;
    validate(input);
    validate(settings);
    image.width = input.width;
    image.height = input.height;
    image.rgb.assign(input.beauty.size(), 0.0f);
    if (!input.hasLightPathSplit()) {
      filterLayerInto(beautyLayer(input), settings);
      return;
    }
    filterLayerInto(scatteredLayer(input, scatteredRadiance), settings);
    filterLayerInto(emissionLayer(input), settings);
  }

  void filterLayerInto(const LightLayer& layer, const DenoiserSettings& settings) {
    buildDenoiserGuide(layer, settings, guide);
    demodulate(layer, guide, illumination);
    filterLevels(illumination, guide, settings, atrous);
    remodulateInto(illumination, layer, image.rgb);
  }
};

}  // namespace denoiser

DenoiserInput denoiserInput(const FilmBuffers& f) {
  return DenoiserInput{.width = f.width,
                       .height = f.height,
                       .beauty = f.beauty,
                       .albedo = f.albedo,
                       .normal = f.normal,
                       .depth = f.depth,
                       .variance = f.variance,
                       .sampleCount = f.sampleCount,
                       .emission = f.emission,
                       .emissionVariance = f.emissionVariance,
                       .scatteredVariance = f.scatteredVariance,
                       .surfaceAlbedo = f.surfaceAlbedo,
                       .surfaceNormal = f.surfaceNormal,
                       .surfaceDepth = f.surfaceDepth};
}

DenoisedImage denoise(const DenoiserInput& input, const DenoiserSettings& settings) {
  denoiser::Workspace workspace;
  workspace.denoise(input, settings);
  return std::move(workspace.image);
}

Denoiser::Denoiser() : workspace_(std::make_unique<denoiser::Workspace>()) {}
Denoiser::~Denoiser() = default;
Denoiser::Denoiser(Denoiser&&) noexcept = default;
Denoiser& Denoiser::operator=(Denoiser&&) noexcept = default;

const DenoisedImage& Denoiser::denoise(const DenoiserInput& input,
                                       const DenoiserSettings& settings) {
  if (!workspace_) workspace_ = std::make_unique<denoiser::Workspace>();  // moved from
  workspace_->denoise(input, settings);
  return workspace_->image;
}

DenoisedImage denoise(const DenoiserInput& input, DenoiserKind kind) {
  return kind == DenoiserKind::OpenImageDenoise ? denoiseWithOpenImageDenoise(input) : denoise(input, DenoiserSettings{});
}

const DenoisedImage& Denoiser::denoise(const DenoiserInput& input, DenoiserKind kind) {
  if (kind != DenoiserKind::OpenImageDenoise) return denoise(input, DenoiserSettings{});
  if (!workspace_) workspace_ = std::make_unique<denoiser::Workspace>();
  workspace_->image = denoiseWithOpenImageDenoise(input);
  return workspace_->image;
}

}  // namespace glow
