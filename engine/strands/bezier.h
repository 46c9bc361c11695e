#pragma once
// A cubic Bezier curve, the geometry of one strand (MODEL.md section 1, step 4).
#include <array>

#include "core/math.h"

namespace glow {

struct CubicBezier {
  std::array<Vec3, 4> p{};

  // B(t) = (1-t)^3 P0 + 3(1-t)^2 t P1 + 3(1-t) t^2 P2 + t^3 P3.
  Vec3 position(double t) const {
    const double u = 1.0 - t;
    return u * u * u * p[0] + 3.0 * u * u * t * p[1] + 3.0 * u * t * t * p[2] + t * t * t * p[3];
  }
  // B'(t) = 3(1-t)^2 (P1-P0) + 6(1-t)t (P2-P1) + 3t^2 (P3-P2).
  Vec3 derivative(double t) const {
    const double u = 1.0 - t;
    return 3.0 * u * u * (p[1] - p[0]) + 6.0 * u * t * (p[2] - p[1]) + 3.0 * t * t * (p[3] - p[2]);
  }
  // B''(t) = 6(1-t)(P2 - 2P1 + P0) + 6t(P3 - 2P2 + P1).
  Vec3 secondDerivative(double t) const {
    return 6.0 * (1.0 - t) * (p[2] - 2.0 * p[1] + p[0]) + 6.0 * t * (p[3] - 2.0 * p[2] + p[1]);
  }
  bool operator==(const CubicBezier&) const = default;
};

}  // namespace glow
