#include "render/glow_level_set.h"

#include <algorithm>
#include <vector>

namespace glow {

namespace {

constexpr int kMaxSteps = 96;

struct LevelSetValue {
  double f = kInfinity;  // r - R(s), or the distance past an end plane
  double lipschitz = 1.0;
  double radius = 0.0;   // R(s) at the closest point
  Vec3 normal{0.0};
};

// f and the outward normal of strand i's active region at x. The region is the tube between the
// strand's end planes (GlowField::strandEmission is zero beyond them), so past an end the value
// is the larger of the radial excess and the distance past the plane.
LevelSetValue levelSet(const GlowField& field, uint32_t strand, const Vec3& x) {
  const GlowStrand& g = field.strand(strand);
  const CurvePoint p = field.closestPoint(strand, x);
  const double R = field.profile(strand, p.s).activeRadius;
  // R'(s) by a central difference over a small fraction of the strand.
  const double h = 1e-3 * g.curve.length();
  const double s0 = std::max(0.0, p.s - h), s1 = std::min(g.curve.length(), p.s + h);
  const double slope = s1 > s0 ? (field.profile(strand, s1).activeRadius - field.profile(strand, s0).activeRadius) / (s1 - s0) : 0.0;
  const Vec3 T = g.curve.unitTangent(p.t);
  LevelSetValue v;
  v.lipschitz = 1.0 + std::abs(slope);
  v.radius = R;
  const Vec3 radial = p.distance > 0.0 ? (x - p.position) / p.distance : Vec3(0.0);
  v.f = p.distance - R;
  v.normal = radial - slope * T;
  const bool atEnd = p.t <= 0.0 || p.t >= 1.0;
  if (atEnd) {
    const Vec3 outward = p.t <= 0.0 ? -T : T;
    const double past = glm::dot(x - p.position, outward);
    if (past > v.f) {
      v.f = past;
      v.normal = outward;
    }
  }
  const double len = glm::length(v.normal);
  v.normal = len > 0.0 ? v.normal / len : Vec3(0.0);
  return v;
}

}  // namespace

std::optional<GlowSurfaceHit> traceActiveRegion(const GlowLight& glow, const Ray& ray, double tEnd) {
  thread_local std::vector<SegmentCrossing> crossings;
  glow.accel().crossings(ray, tEnd, crossings);
  if (crossings.empty()) return std::nullopt;
  thread_local std::vector<uint32_t> strands;
  strands.clear();
  const GlowField& field = glow.field();
  double t = kInfinity, tLast = 0.0;
  for (const SegmentCrossing& c : crossings) {
    if (strands.empty() || strands.back() != c.strand) strands.push_back(c.strand);
    t = std::min(t, c.t0);
    tLast = std::max(tLast, c.t1);
  }

  tLast = std::min(tLast, tEnd);
  for (int step = 0; step < kMaxSteps && t <= tLast; ++step) {
    const Vec3 x = ray.at(t);
    LevelSetValue best;
    for (uint32_t s : strands) {
      const LevelSetValue v = levelSet(field, s, x);
      if (v.f < best.f) best = v;
    }
    // Converged to a small fraction of the channel (or started inside it).
    const double tolerance = std::max(1e-3 * best.radius, 1e-9 * (1.0 + glm::length(x)));
    if (best.f <= tolerance) {
      if (glm::dot(best.normal, ray.direction) > 0.0 && step == 0) best.normal = -ray.direction;
      return GlowSurfaceHit{t, best.normal};
    }
    t += std::max(best.f / best.lipschitz, tolerance);
  }
  return std::nullopt;
}

}  // namespace glow
