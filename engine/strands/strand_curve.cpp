#include "strands/strand_curve.h"

#include "core/rng.h"

namespace glow {

namespace {

// Uniform point in the unit ball by rejection (acceptance pi/6 per try).
Vec3 pointInUnitBall(Pcg32& rng) {
  for (;;) {
    const Vec3 p(rng.nextSigned(), rng.nextSigned(), rng.nextSigned());
    if (glm::dot(p, p) <= 1.0) return p;
  }
}

}  // namespace

CubicBezier buildStrandCurve(const Vec3& root, const Vec3& normal, const StrandSettings& s, uint64_t strandIndex) {
  Pcg32 rng(hashKey(s.seed, strandIndex, 0x4a495454u));
  const double lengthNoise = rng.nextSigned();
  const Vec3 d1 = pointInUnitBall(rng), d2 = pointInUnitBall(rng), d3 = pointInUnitBall(rng);

  const double L = s.length * (1.0 + s.length_jitter * lengthNoise);
  CubicBezier c;
  c.p[0] = root;
  c.p[1] = root + (L / 3.0) * normal + s.control_jitter * L * d1;
  c.p[2] = root + (2.0 * L / 3.0) * normal + s.control_jitter * L * d2;
  c.p[3] = root + L * normal + s.end_jitter * L * d3;
  return c;
}

}  // namespace glow
