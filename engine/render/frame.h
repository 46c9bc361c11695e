#pragma once
// An orthonormal frame (x, y, z): BSDFs work in the local shading frame where z is the normal,
// so cos(theta) = w.z (pbrt-v4 section 9.1 "BSDF representation").
#include <cmath>

#include "core/math.h"

namespace glow {

struct Frame {
  Vec3 x{1, 0, 0}, y{0, 1, 0}, z{0, 0, 1};

  // Any frame with z = n (unit): Duff et al. 2017, "Building an Orthonormal Basis, Revisited",
  // branchless and continuous except on the sign flip of n.z.
  static Frame fromZ(const Vec3& n) {
    const double sign = std::copysign(1.0, n.z);
    const double a = -1.0 / (sign + n.z);
    const double b = n.x * n.y * a;
    Frame f;
    f.x = Vec3(1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x);
    f.y = Vec3(b, sign + n.y * n.y * a, -n.y);
    f.z = n;
    return f;
  }

  Vec3 toLocal(const Vec3& w) const { return {glm::dot(w, x), glm::dot(w, y), glm::dot(w, z)}; }
  Vec3 toWorld(const Vec3& w) const { return w.x * x + w.y * y + w.z * z; }
};

}  // namespace glow
