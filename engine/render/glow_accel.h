#pragma once
// The renderer's bounds of the glow: every strand segment (the eighth of its Bezier between
// t = k/8 and (k+1)/8, GlowStrand::kBoundSegments) enclosed in a capsule around its chord, of
// radius the segment's largest active radius (GlowStrand::segmentRadius) plus the chord's
// largest distance from the curve (bounded by the sub-curve's control points, by the convex hull
// property). Every point where the strand emits lies in the union of its capsules.
//
// The capsules' boxes go into an Embree 3 BVH as user geometry; a ray query returns every
// capsule the ray enters, with the exact ray interval inside it. The intersection callback records
// and never accepts a hit, so Embree visits every overlapping capsule. Capsules rather than the
// segments' axis-aligned boxes: they hug a diagonal strand, so rays meet fewer bounds and the
// line sampler gets shorter intervals. Capsules rather than Embree's round curves: round linear
// curves (the same capsules) measured 1.7-2.1x slower per query, and round Bezier tubes leave
// their ends open, so hits cannot close every interval (bench/glow_bounds_bench.cpp,
// docs/renderer.md).
#include <embree3/rtcore.h>

#include <cstdint>
#include <vector>

#include "discharge/glow_field.h"
#include "render/ray.h"

namespace glow {

struct SegmentCrossing {
  uint32_t strand = 0;
  uint32_t segment = 0;  // 0 .. GlowStrand::kBoundSegments - 1
  double t0 = 0.0;       // ray interval inside the segment's capsule, t0 clipped to 0 (the
  double t1 = 0.0;       // origin); t1 is not clipped to a query's tMax (the line sampler decides)
};

struct SegmentCapsule {
  Vec3 a{0.0}, b{0.0};   // chord end points, B(k/8) and B((k+1)/8)
  double radius = -1.0;  // negative: the segment emits nothing and has no capsule
};

// The ray interval inside a capsule (convex, so the set is one interval); false when missed.
bool rayCapsuleInterval(const Ray& ray, const SegmentCapsule& capsule, double& t0, double& t1);

class GlowAccel {
 public:
  explicit GlowAccel(const GlowField& field);
  ~GlowAccel();
  GlowAccel(const GlowAccel&) = delete;
  GlowAccel& operator=(const GlowAccel&) = delete;

  // Fills `out` with every capsule the ray enters within [0, tMax], in (strand, segment) order,
  // so that results never depend on Embree's traversal order.
  void crossings(const Ray& ray, double tMax, std::vector<SegmentCrossing>& out) const;
  // The same for one strand, computed directly (no BVH, no tMax): what light sampling needs to
  // know what the line sampler of a ray would have done.
  void strandCrossings(uint32_t strand, const Ray& ray, std::vector<SegmentCrossing>& out) const;

  const SegmentCapsule& capsule(uint32_t strand, uint32_t segment) const {
    return capsules_[strand * GlowStrand::kBoundSegments + segment];
  }
  // False when x lies outside every capsule of the strand, so the strand cannot emit there: a
  // cheap test that saves the exact closest-point query.
  bool mayEmit(uint32_t strand, const Vec3& x) const;

  size_t primitiveCount() const { return primitives_.size(); }

 private:
  static void bounds(const RTCBoundsFunctionArguments* args);
  static void intersect(const RTCIntersectFunctionNArguments* args);

  std::vector<SegmentCapsule> capsules_;  // strand * kBoundSegments + segment
  std::vector<uint32_t> primitives_;      // Embree primitive -> capsule index
  RTCScene scene_ = nullptr;
};

}  // namespace glow
