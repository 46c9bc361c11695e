#pragma once
// Queries over every strand of a GlowField at once, which only the tests ask (the renderer asks
// per strand, through its own Embree bounds, render/glow_accel.h): the summed emission at a
// point, a lower bound of the distance to the active regions (the sphere-tracing bound of
// MODEL.md section 4), and the mixture density of next-event sampling. Built over the field's
// strand bounds as they are when constructed.
#include <vector>

#include "discharge/glow_field.h"
#include "render/glow_emission.h"
#include "support/strand_bvh.h"

namespace glow::test {

// A lower bound of the distance from x to strand `strand`'s active region (0 inside). For s in
// segment i, |x - B(s)| >= max(r*, the segment's distance bound) and R(s) <= radius_i, so min_i
// of their difference bounds min_s |x - B(s)| - R(s), the distance to the union of the balls
// B(B(s), R(s)) that contains the active region.
inline double activeRegionDistance(const GlowField& field, size_t strand, const Vec3& x) {
  const GlowStrand& g = field.strand(strand);
  const double boxDistance = g.bounds.distance(x);
  if (g.degenerate() || boxDistance == kInfinity) return kInfinity;
  const double closest = g.curve.closestPoint(x).distance;
  double bound = kInfinity;
  for (int i = 0; i < GlowStrand::kBoundSegments; ++i)
    bound = std::min(bound, std::max(closest, g.curve.segment(i).distanceBound(x)) - g.segmentRadius[i]);
  return std::max(bound, boxDistance);
}

class GlowQueries {
 public:
  explicit GlowQueries(const GlowField& field) : field_(field), bvh_(boxesOf(field)) {}

  // RGB emission at x, summed over the strands whose active region holds it (overlapping strands
  // add, MODEL.md section 2).
  Vec3 emission(const Vec3& x) const {
    Vec3 sum(0.0);
    bvh_.forEachContaining(x, [&](uint32_t i) { sum += field_.strandEmission(i, x); });
    return sum;
  }
  // min over strands of activeRegionDistance: sphere tracing never steps over the level set.
  double activeRegionDistance(const Vec3& x) const {
    return bvh_.nearest(x, [&](uint32_t i) { return test::activeRegionDistance(field_, i, x); });
  }
  // The density with which `sampler` proposes x: the mixture over strands.
  double emissionPdf(const GlowEmissionSampler& sampler, const Vec3& x) const {
    double sum = 0.0;
    bvh_.forEachContaining(x, [&](uint32_t i) { sum += sampler.strandPdf(i, x); });
    return sum;
  }

 private:
  static std::vector<Bounds3> boxesOf(const GlowField& field) {
    std::vector<Bounds3> boxes;
    for (size_t i = 0; i < field.strandCount(); ++i) boxes.push_back(field.strand(i).bounds);
    return boxes;
  }
  const GlowField& field_;
  StrandBvh bvh_;
};

}  // namespace glow::test
