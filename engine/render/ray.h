#pragma once
// A ray o + t d, t in (0, tMax). Directions are unit length everywhere in the renderer, so t is a
// distance (the glow's line integrals are taken in t).
#include <algorithm>
#include <cmath>

#include "core/math.h"

namespace glow {

struct Ray {
  Vec3 origin{0.0};
  Vec3 direction{0.0, 0.0, 1.0};
  double tMax = kInfinity;

  Vec3 at(double t) const { return origin + t * direction; }
};

// Embree intersects in single precision: a ray leaving a surface starts this far off it (along
// the geometric normal, on the side it leaves towards) so it does not hit the triangle it left.
// Scaled with the magnitude of the coordinates, as float round-off is (pbrt-v4 section 6.8.6
// bounds the error rigorously; a fixed relative offset is enough for single-bounce geometry).
inline double rayOffsetScale(const Vec3& p) {
  return 1e-4 * (1.0 + std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}));
}

inline Vec3 offsetRayOrigin(const Vec3& p, const Vec3& geometricNormal, const Vec3& direction) {
  const double side = glm::dot(geometricNormal, direction) >= 0.0 ? 1.0 : -1.0;
  return p + (side * rayOffsetScale(p)) * geometricNormal;
}

// A ray from surface point p in direction d.
inline Ray spawnRay(const Vec3& p, const Vec3& geometricNormal, const Vec3& d) {
  return Ray{offsetRayOrigin(p, geometricNormal, d), d, kInfinity};
}

// A shadow ray from surface point p towards point q, stopping just short of q.
inline Ray spawnRayTo(const Vec3& p, const Vec3& geometricNormal, const Vec3& q) {
  const Vec3 o = offsetRayOrigin(p, geometricNormal, q - p);
  const Vec3 d = q - o;
  const double distance = glm::length(d);
  return Ray{o, d / distance, distance * (1.0 - 1e-6)};
}

}  // namespace glow
