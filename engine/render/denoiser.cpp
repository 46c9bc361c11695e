#include "render/denoiser.h"

#include <cmath>
#include <string>
#include <utility>

#include "core/error.h"
#include "render/denoiser/atrous.h"
#include "render/denoiser/guide.h"
#include "render/denoiser/illumination.h"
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
  DenoisedImage image;

  void denoise(const DenoiserInput& input, const DenoiserSettings& settings) {
    validate(input);
    validate(settings);
    buildDenoiserGuide(input, settings, guide);
    demodulate(input, guide, illumination);
    filterLevels(illumination, guide, settings, atrous);
    image.width = input.width;
    image.height = input.height;
    image.rgb.resize(input.beauty.size());
    remodulate(illumination, input, image.rgb);
  }
};

}  // namespace denoiser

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
