#pragma once
// Axis-aligned boxes for the glow's conservative bounds (renderer culling, sphere tracing).
#include <algorithm>

#include "core/math.h"

namespace glow {

struct Bounds3 {
  Vec3 lo{kInfinity};
  Vec3 hi{-kInfinity};

  bool empty() const { return lo.x > hi.x; }
  void extend(const Vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  void extend(const Bounds3& b) {
    lo = glm::min(lo, b.lo);
    hi = glm::max(hi, b.hi);
  }
  Bounds3 expanded(double r) const { return empty() ? *this : Bounds3{lo - Vec3(r), hi + Vec3(r)}; }
  bool contains(const Vec3& p) const {
    return p.x >= lo.x && p.y >= lo.y && p.z >= lo.z && p.x <= hi.x && p.y <= hi.y && p.z <= hi.z;
  }
  // Euclidean distance from p to the box, zero inside; infinite for an empty box.
  double distance(const Vec3& p) const {
    if (empty()) return kInfinity;
    const Vec3 d = glm::max(glm::max(lo - p, p - hi), Vec3(0.0));
    return glm::length(d);
  }
  Vec3 centre() const { return 0.5 * (lo + hi); }
  int longestAxis() const {
    const Vec3 e = hi - lo;
    return e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
  }
};

}  // namespace glow
