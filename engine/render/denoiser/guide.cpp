#include "render/denoiser/guide.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <span>

#include "render/denoiser/numerics.h"
#include "render/denoiser/parallel_rows.h"

namespace glow::denoiser {
namespace {

// Depth slopes are raised to at least this fraction of the depth per pixel: a plane seen
// head-on has zero slope, yet its float camera distances differ in their last bits.
constexpr float kMinRelativeDepthSlope = 1e-3f;

bool isHit(float depth) { return isUsable(depth) && depth > 0.0f; }

PixelClass classify(float depth, std::span<const float, 3> albedo, bool glowIsOwnClass) {
  if (!isHit(depth)) return PixelClass::Background;
  if (!glowIsOwnClass) return PixelClass::Surface;
  const bool anyAlbedo = albedo[0] > 0.0f || albedo[1] > 0.0f || albedo[2] > 0.0f;
  return anyAlbedo ? PixelClass::Surface : PixelClass::Glow;
}

// Writes the class, depth and normal and albedo features of pixel p. For unit normals
// (sigma_n / 2) |n_p - n_q|^2 = sigma_n (1 - n_p . n_q), the first-order form of SVGF's
// max(0, n_p . n_q)^sigma_n around n_p = n_q (and Dammertz et al.'s Gaussian normal weight), so
// normal and albedo weights become one squared distance and share one exp() per tap.
void setPixel(const LightLayer& layer, const DenoiserSettings& settings, size_t p,
              DenoiserGuide& guide) {
  const std::span<const float, 3> albedo = layer.albedo.subspan(3 * p).first<3>();
  const std::span<const float, 3> normal = layer.normal.subspan(3 * p).first<3>();
  const PixelClass pixelClass = classify(layer.depth[p], albedo, layer.glowIsOwnClass);
  const bool hit = pixelClass != PixelClass::Background;  // background has no geometry
  float length = 0.0f;
  if (hit && std::all_of(normal.begin(), normal.end(), isUsable))
    length = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
  const float normalScale = length > 0.0f ? std::sqrt(0.5f * settings.sigmaNormal) / length : 0.0f;
  std::array<float, 6> feature;
  for (int c = 0; c < 3; ++c) {
    const bool hasAlbedo = hit && isUsable(albedo[c]) && albedo[c] > 0.0f;
    feature[c] = normalScale > 0.0f ? normal[c] * normalScale : 0.0f;
    feature[3 + c] = hasAlbedo ? albedo[c] / settings.sigmaAlbedo : 0.0f;
  }
  for (int k = 0; k < 3; ++k)
    guide.featurePairs[k][p] = packBfloat16Pair(feature[2 * k], feature[2 * k + 1]);
  guide.pixelClass[p] = static_cast<int32_t>(pixelClass);
  guide.depth[p] = hit ? layer.depth[p] : 0.0f;
}

// |grad z_p| of SVGF's depth weight, the larger of the two axes. Per axis, the smaller one-sided
// difference to a neighbour of the same class, so that a pixel on a silhouette takes its slope
// from its own side of the edge rather than from the depth jump.
float depthSlope(const DenoiserGuide& guide, int x, int y) {
  const size_t p = static_cast<size_t>(y) * guide.width + x;
  auto axisSlope = [&](int dx, int dy) {
    float slope = std::numeric_limits<float>::infinity();
    for (int side : {-1, 1}) {
      const int xq = x + side * dx, yq = y + side * dy;
      if (xq < 0 || yq < 0 || xq >= guide.width || yq >= guide.height) continue;
      const size_t q = static_cast<size_t>(yq) * guide.width + xq;
      if (guide.pixelClass[q] == guide.pixelClass[p])
        slope = std::min(slope, std::abs(guide.depth[q] - guide.depth[p]));
    }
    return std::isinf(slope) ? 0.0f : slope;
  };
  return std::max(axisSlope(1, 0), axisSlope(0, 1));
}

}  // namespace

void buildDenoiserGuide(const LightLayer& layer, const DenoiserSettings& settings,
                        DenoiserGuide& guide) {
  const size_t pixels = static_cast<size_t>(layer.width) * static_cast<size_t>(layer.height);
  guide.width = layer.width;
  guide.height = layer.height;
  guide.pixelClass.resize(pixels);
  for (auto& plane : guide.featurePairs) plane.resize(pixels);
  guide.depth.resize(pixels);
  guide.depthScale.resize(pixels);

  forEachRow(guide.height, [&](int y) {
    for (size_t p = size_t(y) * guide.width; p < size_t(y + 1) * guide.width; ++p)
      setPixel(layer, settings, p, guide);
  });
  // The slopes read the classes and depths of neighbouring rows: a second pass.
  forEachRow(guide.height, [&](int y) {
    for (int x = 0; x < guide.width; ++x) {
      const size_t p = static_cast<size_t>(y) * guide.width + x;
      const float slope =
          std::max(depthSlope(guide, x, y), kMinRelativeDepthSlope * guide.depth[p]);
      const bool hit = guide.pixelClass[p] != static_cast<int32_t>(PixelClass::Background);
      guide.depthScale[p] = hit ? 1.0f / (settings.sigmaDepth * slope) : 0.0f;
    }
  });
}

}  // namespace glow::denoiser
