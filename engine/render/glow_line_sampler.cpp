#include "render/glow_line_sampler.h"

#include <algorithm>

namespace glow {

namespace {

// Closest approach of the ray o + t d (|d| = 1) to the line c + tau T (|T| = 1): the ray
// parameter and the line parameter.
struct LineApproach {
  double t = 0.0;
  double tau = 0.0;
  double sinThetaSq = 0.0;  // |d x T|^2
};

LineApproach approachLine(const Ray& ray, const Vec3& c, const Vec3& T) {
  const Vec3 w0 = ray.origin - c;
  const double b = glm::dot(ray.direction, T);
  const double dd = glm::dot(ray.direction, w0), e = glm::dot(T, w0);
  const double denom = 1.0 - b * b;
  LineApproach a;
  a.sinThetaSq = std::max(0.0, denom);
  if (denom < 1e-12) {  // parallel: any point; take the foot of c on the ray
    a.t = -dd;
    a.tau = 0.0;
  } else {
    a.t = (b * e - dd) / denom;
    a.tau = (e - b * dd) / denom;
  }
  return a;
}

// The part of the ray in front of those of strand g's end planes past which it lights nothing
// (GlowStrand::EndPlane::boundsGlow).
LineInterval betweenEndPlanes(const GlowStrand& g, const Ray& ray) {
  LineInterval between{-kInfinity, kInfinity};
  for (const GlowStrand::EndPlane& plane : g.endPlanes) {
    if (!plane.boundsGlow) continue;
    // outward . (o + t d - point) <= 0
    const double rate = glm::dot(plane.outward, ray.direction);
    const double height = glm::dot(plane.outward, ray.origin - plane.point);
    if (rate > 0.0) between.t1 = std::min(between.t1, -height / rate);
    else if (rate < 0.0) between.t0 = std::max(between.t0, -height / rate);
    else if (height > 0.0) return {0.0, 0.0};  // parallel, wholly past the plane
  }
  return between;
}

}  // namespace

SegmentApproach approachSegment(const GlowField& field, const SegmentCrossing& crossing, const Ray& ray) {
  const GlowStrand& g = field.strand(crossing.strand);
  const StrandCurve& curve = g.curve;
  const double ta = static_cast<double>(crossing.segment) / GlowStrand::kBoundSegments;
  const double tb = static_cast<double>(crossing.segment + 1) / GlowStrand::kBoundSegments;
  // Start from the chord of the segment, then move along the curve to where its tangent line
  // passes closest to the ray (two Newton-like steps: the segments are gently curved).
  const CurveSegment& segment = curve.segment(crossing.segment);
  double tc = 0.5 * (ta + tb);
  if (segment.chord > 0.0)
    tc = ta + std::clamp(approachLine(ray, segment.a, segment.direction).tau / segment.chord, 0.0, 1.0) * (tb - ta);
  LineApproach a;
  Vec3 c = curve.position(tc), tangent(0.0);
  for (int iteration = 0; iteration < 3; ++iteration) {
    const Vec3 d = curve.derivative(tc);
    const double speed = glm::length(d);
    if (!(speed > 0.0)) {  // a cusp: no tangent line, so the distance to the curve point itself
      tangent = Vec3(0.0);
      a.tau = 0.0;
      break;
    }
    tangent = d / speed;
    a = approachLine(ray, c, tangent);
    if (iteration == 2) break;
    tc = std::clamp(tc + a.tau / speed, ta, tb);
    c = curve.position(tc);
  }
  SegmentApproach out;
  out.t = a.t;
  out.sinTheta = std::sqrt(a.sinThetaSq);
  out.distance = glm::length(ray.at(a.t) - (c + a.tau * tangent));
  // Arc length by linear interpolation inside the segment: sigma only needs a good guess, and
  // the guess is a deterministic function of the ray, which is all the pdf needs.
  const double f = (tc - ta) / (tb - ta);
  const double s = (1.0 - f) * g.segmentArcLength[crossing.segment] + f * g.segmentArcLength[crossing.segment + 1];
  out.widthSq = g.table.widthSqAt(s);
  return out;
}

void RayCrossings::find(const GlowAccel& accel, const Ray& ray, double tEnd) {
  ray_ = ray;
  tEnd_ = tEnd;
  accel.crossings(ray, tEnd, crossings_);
  forget();
}

void RayCrossings::findOnStrand(const GlowAccel& accel, uint32_t strand, const Ray& ray) {
  ray_ = ray;
  tEnd_ = kInfinity;
  accel.strandCrossings(strand, ray, crossings_);
  forget();
}

void RayCrossings::forget() {
  approaches_.resize(crossings_.size());
  known_.assign(crossings_.size(), false);
}

const SegmentApproach& RayCrossings::approach(const GlowField& field, size_t k) const {
  if (!known_[k]) {
    approaches_[k] = approachSegment(field, crossings_[k], ray_);
    known_[k] = true;
  }
  return approaches_[k];
}

CrossingDensity segmentLineDensity(const GlowField& field, const RayCrossings& crossings, size_t k,
                                   std::span<const SegmentCrossing> strandCrossings, double t1Max) {
  const SegmentCrossing& crossing = crossings.crossings()[k];
  CrossingDensity density({crossing.t0, std::min(crossing.t1, t1Max)});
  for (const SegmentCrossing& other : strandCrossings)
    if (other.segment < crossing.segment) density.subtract(other.t0, other.t1);
  if (density.empty()) return density;
  const SegmentApproach& a = crossings.approach(field, k);
  // sigma = w / (sqrt 2 |sin theta|); a ray along the strand sees a nearly flat profile.
  const double sigma = std::sqrt(0.5 * a.widthSq) / std::max(a.sinTheta, 1e-6);
  const GlowStrand& g = field.strand(crossing.strand);
  const bool known = g.segmentProfileKnown[crossing.segment];
  density.setDistribution(a.t, sigma,
                          known ? TruncatedNormal::kKnownProfileDefensiveFraction : TruncatedNormal::kDefensiveFraction,
                          betweenEndPlanes(g, crossings.ray()));
  return density;
}

bool ownsPoint(const SegmentCrossing& crossing, std::span<const SegmentCrossing> strandCrossings, double t) {
  if (!(t >= crossing.t0 && t <= crossing.t1)) return false;
  for (const SegmentCrossing& other : strandCrossings)
    if (other.segment < crossing.segment && t >= other.t0 && t <= other.t1) return false;
  return true;
}

double lineSamplingPdf(const GlowField& field, const GlowAccel& accel, uint32_t strand, const Ray& ray, double t) {
  thread_local RayCrossings onStrand;
  onStrand.findOnStrand(accel, strand, ray);
  const std::span<const SegmentCrossing> crossings = onStrand.crossings();
  for (size_t k = 0; k < crossings.size(); ++k)
    if (ownsPoint(crossings[k], crossings, t)) return segmentLineDensity(field, onStrand, k, {}).pdf(t);  // as MIS rays sample
  return 0.0;
}

}  // namespace glow
