#pragma once
// Warps from the unit square to the distributions the renderer samples, each with its density,
// and the multiple-importance-sampling heuristics (Veach 1997, chapter 9).
#include <algorithm>
#include <cmath>

#include "core/math.h"

namespace glow {

// Shirley-Chiu concentric map of [0,1)^2 onto the unit disk (pbrt-v4 section A.5.1): area
// preserving and far less distorted than the polar map, which keeps Sobol strata compact.
inline Vec2 sampleUniformDiskConcentric(const Vec2& u) {
  const Vec2 o = 2.0 * u - Vec2(1.0);
  if (o.x == 0.0 && o.y == 0.0) return Vec2(0.0);
  double r, theta;
  if (std::abs(o.x) > std::abs(o.y)) {
    r = o.x;
    theta = (kPi / 4.0) * (o.y / o.x);
  } else {
    r = o.y;
    theta = kPi / 2.0 - (kPi / 4.0) * (o.x / o.y);
  }
  return r * Vec2(std::cos(theta), std::sin(theta));
}

// Malley's method: project the concentric disk onto the hemisphere, density cos(theta) / pi.
inline Vec3 sampleCosineHemisphere(const Vec2& u) {
  const Vec2 d = sampleUniformDiskConcentric(u);
  const double z = std::sqrt(std::max(0.0, 1.0 - d.x * d.x - d.y * d.y));
  return Vec3(d.x, d.y, z);
}
inline double cosineHemispherePdf(double cosTheta) { return std::max(cosTheta, 0.0) * kInvPi; }

// Uniform direction on the unit sphere, density 1 / (4 pi).
inline Vec3 sampleUniformSphere(const Vec2& u) {
  const double z = 1.0 - 2.0 * u.x;
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  const double phi = 2.0 * kPi * u.y;
  return Vec3(r * std::cos(phi), r * std::sin(phi), z);
}
inline constexpr double kUniformSpherePdf = 1.0 / (4.0 * kPi);

// Veach's power heuristic with beta = 2, one sample from each strategy:
// w_f = f^2 / (f^2 + g^2). Written as a ratio so that infinite densities (a strategy that is
// certain) give the limit 1 instead of inf / inf.
inline double powerHeuristic(double pdfF, double pdfG) {
  if (std::isinf(pdfF)) return 1.0;
  if (pdfF <= 0.0) return 0.0;
  const double r = pdfG / pdfF;
  return 1.0 / (1.0 + r * r);
}

}  // namespace glow
