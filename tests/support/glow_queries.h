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
    return bvh_.nearest(x, [&](uint32_t i) { return field_.activeRegionDistance(i, x); });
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
