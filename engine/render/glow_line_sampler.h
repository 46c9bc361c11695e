#pragma once
// Where a ray's sample of the glow goes (MODEL.md section 4: "sample along the ray where the
// Gaussian profile puts the light, the ray's closest approach to the strand").
//
// A ray crossing strand i meets the capsules of several of its segments (glow_accel.h); crossing k
// owns the points of its interval [t0_k, t1_k] that no lower-numbered segment of the same strand
// covers, so the crossings partition the ray and the strand's line integral is the sum of one
// integral per crossing:
//     integral e_i(x(t)) dt = sum_k integral_{t0_k}^{t1_k} [k owns t] e_i(x(t)) dt.
// Each is estimated with one sample from a normal centred on the ray's closest approach to the
// segment, sigma = w / (sqrt 2 |sin theta|), truncated to the points the crossing owns
// (crossing_density.h) for camera and specular rays: where capsules overlap, as at every joint of
// a straight strand, their samples do not land where they would count zero. The density is a pure function of (strand, segment, ray), so
// next-event estimation can ask what density the line sampler would have given its point (the
// MIS weights of glow_light.h).
#include <cstdint>
#include <span>
#include <vector>

#include "discharge/glow_field.h"
#include "render/glow_accel.h"
#include "render/ray.h"
#include "render/crossing_density.h"

namespace glow {

// Where a ray passes closest to one strand segment: found on the tangent line of the curve at the
// point nearest the ray (from the segment's chord, refined twice).
struct SegmentApproach {
  double t = 0.0;         // ray parameter of the closest approach
  double distance = 0.0;  // closest distance between the ray's line and the curve (approximately)
  double sinTheta = 0.0;  // sine of the angle between the ray and the tangent there
  double widthSq = 0.0;   // w^2 of the channel there
};
SegmentApproach approachSegment(const GlowField& field, const SegmentCrossing& crossing, const Ray& ray);

// The segments one ray crosses and, asked for, where it passes each: found once per ray, so a
// camera ray's line integral and its level-set trace (glow_level_set.h) share one query and one
// approach per segment.
class RayCrossings {
 public:
  // Every strand's segments up to tEnd (GlowAccel::crossings, sorted by strand).
  void find(const GlowAccel& accel, const Ray& ray, double tEnd);
  // One strand's segments along the whole ray (GlowAccel::strandCrossings).
  void findOnStrand(const GlowAccel& accel, uint32_t strand, const Ray& ray);
  const Ray& ray() const { return ray_; }
  double tEnd() const { return tEnd_; }  // where the ray ends: its first surface, or infinity
  std::span<const SegmentCrossing> crossings() const { return crossings_; }
  // approachSegment of crossing k, computed on first use.
  const SegmentApproach& approach(const GlowField& field, size_t k) const;

 private:
  void forget();
  Ray ray_;
  double tEnd_ = kInfinity;
  std::vector<SegmentCrossing> crossings_;
  mutable std::vector<SegmentApproach> approaches_;  // a cache: the crossings determine them
  mutable std::vector<bool> known_;
};

// The line sampler of crossing k on the part of its [t0, min(t1, t1Max)] it owns among
// `strandCrossings` (the same strand's crossings on this ray). A ray that will be MIS-weighted
// passes none and no t1Max and samples the whole interval: light sampling must reproduce its
// density (lineSamplingPdf) without knowing where the ray ends, and so which crossings its query
// returned.
CrossingDensity segmentLineDensity(const GlowField& field, const RayCrossings& crossings, size_t k,
                                   std::span<const SegmentCrossing> strandCrossings, double t1Max = kInfinity);

// True when t belongs to `crossing` under the ownership rule above; `strandCrossings` are all
// crossings of the same strand on this ray.
bool ownsPoint(const SegmentCrossing& crossing, std::span<const SegmentCrossing> strandCrossings, double t);

// The density with which the line sampler of strand `strand` proposes the point at t on `ray`
// (crossing intervals unclipped beyond the origin, as for MIS-weighted rays), 0 if none covers t.
double lineSamplingPdf(const GlowField& field, const GlowAccel& accel, uint32_t strand, const Ray& ray, double t);

}  // namespace glow
