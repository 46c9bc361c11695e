#pragma once
// The isotropic Trowbridge-Reitz (GGX) microfacet distribution (Walter et al. 2007) with
// Smith's height-correlated masking-shadowing and visible-normal sampling (Heitz 2018,
// "Sampling the GGX Distribution of Visible Normals", JCGT 7(4)); pbrt-v4 section 9.6.
// All directions are in the local shading frame (z = macro-surface normal).
#include <algorithm>
#include <cmath>

#include "core/math.h"

namespace glow {

// Below this alpha a surface is treated as perfectly smooth (pbrt-v4's EffectivelySmooth):
// the distribution is too peaked to sample or evaluate stably in floating point.
inline constexpr double kSmoothAlpha = 1e-3;

// GGX alpha from the artist's roughness (Disney/Blender convention, see scene/material.h).
inline double alphaFromRoughness(double roughness) { return roughness * roughness; }

struct TrowbridgeReitz {
  double alpha = 0.0;

  bool effectivelySmooth() const { return alpha < kSmoothAlpha; }

  // D(wm) = 1 / (pi a^2 cos^4 theta (1 + tan^2 theta / a^2)^2)
  double D(const Vec3& wm) const {
    const double cos2 = wm.z * wm.z;
    if (cos2 <= 0.0) return 0.0;
    const double tan2 = std::max(0.0, 1.0 - cos2) / cos2;
    const double e = 1.0 + tan2 / (alpha * alpha);
    return 1.0 / (kPi * alpha * alpha * cos2 * cos2 * e * e);
  }

  // Smith's auxiliary function: Lambda(w) = (sqrt(1 + a^2 tan^2 theta) - 1) / 2
  double Lambda(const Vec3& w) const {
    const double cos2 = w.z * w.z;
    if (cos2 <= 0.0) return kInfinity;
    const double tan2 = std::max(0.0, 1.0 - cos2) / cos2;
    return 0.5 * (std::sqrt(1.0 + alpha * alpha * tan2) - 1.0);
  }
  double G1(const Vec3& w) const { return 1.0 / (1.0 + Lambda(w)); }
  // Height-correlated masking-shadowing G(wo, wi) = 1 / (1 + Lambda(wo) + Lambda(wi))
  double G(const Vec3& wo, const Vec3& wi) const { return 1.0 / (1.0 + Lambda(wo) + Lambda(wi)); }

  // Density of visible normals from w: D_w(wm) = G1(w) / |cos theta_w| D(wm) |w . wm|
  double visibleNormalPdf(const Vec3& w, const Vec3& wm) const {
    const double cosW = std::abs(w.z);
    if (cosW == 0.0) return 0.0;
    return G1(w) / cosW * D(wm) * std::abs(glm::dot(w, wm));
  }

  // Samples D_w (Heitz 2018): stretch w to the hemisphere configuration, sample the projected
  // area of the truncated disk, unstretch. Returns wm in the upper hemisphere.
  Vec3 sampleVisibleNormal(Vec3 w, const Vec2& u) const {
    Vec3 wh = glm::normalize(Vec3(alpha * w.x, alpha * w.y, w.z));
    if (wh.z < 0.0) wh = -wh;
    const Vec3 t1 = wh.z < 0.99999 ? glm::normalize(glm::cross(Vec3(0, 0, 1), wh)) : Vec3(1, 0, 0);
    const Vec3 t2 = glm::cross(wh, t1);
    const double r = std::sqrt(u.x), phi = 2.0 * kPi * u.y;
    double px = r * std::cos(phi), py = r * std::sin(phi);
    const double h = std::sqrt(std::max(0.0, 1.0 - px * px));
    const double s = 0.5 * (1.0 + wh.z);
    py = (1.0 - s) * h + s * py;
    const double pz = std::sqrt(std::max(0.0, 1.0 - px * px - py * py));
    const Vec3 nh = px * t1 + py * t2 + pz * wh;
    return glm::normalize(Vec3(alpha * nh.x, alpha * nh.y, std::max(1e-6, nh.z)));
  }
};

}  // namespace glow
