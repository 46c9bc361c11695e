#include "render/glow_level_set.h"

#include <algorithm>
#include <vector>

#include "render/glow_line_sampler.h"

namespace glow {

namespace {

constexpr int kMaxSteps = 64;
constexpr double kNewtonReach = 8.0;

// A strand the ray may enter: where to start tracing it, and the slope of its active radius
// (R'(s) near the ray), which bounds how fast f changes along s.
struct Candidate {
  uint32_t strand;
  double tStart;
  double slope;
};

struct LevelSetValue {
  double f = kInfinity;  // r - R(s), or the distance past an end plane
  double radius = 0.0;   // R(s) at the closest point
  double rate = 0.0;     // df/dt along the ray: the gradient's component along its direction
  Vec3 normal{0.0};
};

double activeRadiusSlope(const GlowField& field, uint32_t strand, double s) {
  const double length = field.strand(strand).curve.length();
  const double h = 1e-3 * length;
  const double s0 = std::max(0.0, s - h), s1 = std::min(length, s + h);
  if (!(s1 > s0)) return 0.0;
  return (field.activeRadius(strand, s1) - field.activeRadius(strand, s0)) / (s1 - s0);
}

// f and the outward normal of strand i's active region at x: the gradient of r - R(s) is the
// radial direction minus R'(s) times the tangent. The region is the tube between the strand's
// end planes (GlowField::strandEmission is zero beyond them), so past an end f is the larger of
// the radial excess and the distance past the plane.
LevelSetValue levelSet(const GlowField& field, uint32_t strand, double slope, const Ray& ray, double t) {
  const Vec3 x = ray.at(t);
  const GlowStrand& g = field.strand(strand);
  const CurvePoint p = field.closestPoint(strand, x);
  const Vec3 T = g.curve.unitTangent(p.t);
  LevelSetValue v;
  v.radius = field.activeRadius(strand, p.s);
  v.f = p.distance - v.radius;
  v.normal = (p.distance > 0.0 ? (x - p.position) / p.distance : Vec3(0.0)) - slope * T;
  if (p.t <= 0.0 || p.t >= 1.0) {
    const Vec3 outward = p.t <= 0.0 ? -T : T;
    const double past = glm::dot(x - p.position, outward);
    if (past > v.f) {
      v.f = past;
      v.normal = outward;
    }
  }
  v.rate = glm::dot(v.normal, ray.direction);
  const double len = glm::length(v.normal);
  v.normal = len > 0.0 ? v.normal / len : Vec3(0.0);
  return v;
}

}  // namespace

std::optional<GlowSurfaceHit> traceActiveRegion(const GlowLight& glow, const RayCrossings& rayCrossings) {
  thread_local std::vector<Candidate> candidates;
  candidates.clear();
  const Ray& ray = rayCrossings.ray();
  const double tEnd = rayCrossings.tEnd();
  const std::span<const SegmentCrossing> crossings = rayCrossings.crossings();
  const GlowField& field = glow.field();
  double tLast = 0.0;
  // A segment can only be entered where the ray passes within about its largest active radius
  // of the curve: the closest approach on the tangent line (glow_line_sampler.h) with half a
  // radius to spare for the tangent's error rejects most capsules before any tracing, and gives
  // where the ray first comes within that distance, where tracing starts.
  for (size_t k = 0; k < crossings.size(); ++k) {
    const SegmentCrossing& c = crossings[k];
    const SegmentApproach& a = rayCrossings.approach(field, k);
    const double reach = 1.5 * field.strand(c.strand).segmentRadius[c.segment];
    if (a.distance > reach) continue;
    const double halfChord = a.sinTheta > 0.05 ? std::sqrt(reach * reach - a.distance * a.distance) / a.sinTheta : kInfinity;
    const double tStart = std::max(c.t0, a.t - halfChord);
    if (tStart > tEnd) continue;
    tLast = std::max(tLast, std::min(c.t1, tEnd));
    if (!candidates.empty() && candidates.back().strand == c.strand) {
      candidates.back().tStart = std::min(candidates.back().tStart, tStart);
    } else {
      const auto& arc = field.strand(c.strand).segmentArcLength;
      const double s = 0.5 * (arc[c.segment] + arc[c.segment + 1]);
      candidates.push_back({c.strand, tStart, activeRadiusSlope(field, c.strand, s)});
    }
  }
  if (candidates.empty()) return std::nullopt;
  double t = kInfinity;
  for (const Candidate& c : candidates) t = std::min(t, c.tStart);
  // Sphere steps f / (1 + |R'|) never cross the level set but crawl where the ray meets it
  // obliquely (each step closes a fixed fraction of the gap). So the step is also a Newton step
  // on each strand's own f: along a ray, the distance to a straight axis is convex, and so is f
  // where R is constant or linear in s (and R' is the candidate's slope) between the end planes;
  // from outside, a Newton step on a convex f lands at or before its entry, and the smallest
  // over the strands before the first. Elsewhere (bent strands, R' changing, across an end
  // plane) f is only nearly convex: the step is capped at kNewtonReach sphere steps and at the
  // last crossing's end, and one that lands inside is redone as a sphere step, the trace going on
  // with sphere steps alone.
  bool newton = true;
  double lastT = t, lastStep = 0.0;
  for (int step = 0; step < kMaxSteps && t <= tLast; ++step) {
    LevelSetValue best;
    double lipschitz = 1.0, newtonStep = kInfinity;
    for (const Candidate& c : candidates) {
      if (c.tStart > t) continue;
      const LevelSetValue v = levelSet(field, c.strand, c.slope, ray, t);
      if (v.rate < 0.0) newtonStep = std::min(newtonStep, v.f / -v.rate);
      if (v.f < best.f) {
        best = v;
        lipschitz = 1.0 + std::abs(c.slope);
      }
    }
    // Converged to a small fraction of the channel (or started inside it).
    const double tolerance = std::max(1e-3 * best.radius, 1e-9 * (1.0 + glm::length(ray.at(t))));
    if (newton && step > 0 && best.f < -tolerance) {  // a Newton step overshot: redo it safely
      newton = false;
      t = lastT + lastStep;
      continue;
    }
    if (best.f <= tolerance) {
      if (step == 0 && glm::dot(best.normal, ray.direction) > 0.0) best.normal = -ray.direction;
      return GlowSurfaceHit{t, best.normal};
    }
    // A strand not yet started is waited for.
    const double sphereStep = std::max(best.f / lipschitz, tolerance);
    double next = t + (newton ? std::clamp(newtonStep, sphereStep, kNewtonReach * sphereStep) : sphereStep);
    if (newton && t < tLast) next = std::min(next, tLast);  // a Newton step checks the last point
    for (const Candidate& c : candidates)
      if (c.tStart > t) next = std::min(next, c.tStart);
    lastT = t;
    lastStep = std::min(sphereStep, next - t);
    t = next;
  }
  return std::nullopt;
}

}  // namespace glow
