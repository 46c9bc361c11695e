#include "render/glow_accel.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.h"
#include "core/memory_budget.h"
#include "render/query_log.h"
#include "render/embree_scene.h"

namespace glow {

namespace {

// The per-query state the intersection callback appends to; Embree hands the callback the
// context pointer, and the context is the first member so the cast back is valid.
struct CrossingContext {
  RTCIntersectContext base;
  const Ray* ray;
  double tMax;
  std::vector<SegmentCrossing>* out;
};

// Entry and exit of the ray through a sphere, if any.
bool raySphere(const Ray& ray, const Vec3& c, double r, double& t0, double& t1) {
  const Vec3 oc = ray.origin - c;
  const double b = glm::dot(oc, ray.direction), cc = glm::dot(oc, oc) - r * r;
  const double h = b * b - cc;
  if (h < 0.0) return false;
  const double s = std::sqrt(h);
  t0 = -b - s;
  t1 = -b + s;
  return true;
}

}  // namespace

bool rayCapsuleInterval(const Ray& ray, const SegmentCapsule& cap, double& t0, double& t1) {
  if (cap.radius < 0.0) return false;
  double enter = kInfinity, exit = -kInfinity;
  auto unite = [&](double a, double b) {
    if (b < a) return;
    enter = std::min(enter, a);
    exit = std::max(exit, b);
  };
  double a, b;
  if (raySphere(ray, cap.a, cap.radius, a, b)) unite(a, b);
  if (raySphere(ray, cap.b, cap.radius, a, b)) unite(a, b);
  // The cylinder between the end planes: |(p - a) x axis|^2 <= r^2 L^2 with the axial
  // coordinate y(t) = (o - a + t d) . (b - a) in [0, L^2] (Quilez's capsule formulation).
  const Vec3 ba = cap.b - cap.a, oa = ray.origin - cap.a;
  const double baba = glm::dot(ba, ba);
  if (baba > 0.0) {
    const double bard = glm::dot(ba, ray.direction), baoa = glm::dot(ba, oa);
    const double A = baba - bard * bard;
    const double B = baba * glm::dot(oa, ray.direction) - baoa * bard;
    const double C = baba * glm::dot(oa, oa) - baoa * baoa - cap.radius * cap.radius * baba;
    double c0 = -kInfinity, c1 = kInfinity;  // inside the infinite cylinder
    bool inside = true;
    if (A > 1e-12 * baba) {
      const double h = B * B - A * C;
      if (h < 0.0) inside = false;
      else {
        const double s = std::sqrt(h);
        c0 = (-B - s) / A;
        c1 = (-B + s) / A;
      }
    } else {
      inside = C <= 0.0;  // parallel to the axis: inside for all t or none
    }
    if (inside) {
      double y0 = -kInfinity, y1 = kInfinity;  // between the end planes
      if (bard != 0.0) {
        y0 = (0.0 - baoa) / bard;
        y1 = (baba - baoa) / bard;
        if (y0 > y1) std::swap(y0, y1);
      } else if (baoa < 0.0 || baoa > baba) {
        y0 = 1.0;
        y1 = 0.0;
      }
      unite(std::max(c0, y0), std::min(c1, y1));
    }
  }
  if (!(exit > enter)) return false;
  t0 = std::max(enter, 0.0);
  t1 = exit;
  return t1 > t0;
}

void GlowAccel::bounds(const RTCBoundsFunctionArguments* args) {
  const auto* self = static_cast<const GlowAccel*>(args->geometryUserPtr);
  const SegmentCapsule& c = self->capsules_[self->primitives_[args->primID]];
  const Vec3 lo = glm::min(c.a, c.b) - Vec3(c.radius), hi = glm::max(c.a, c.b) + Vec3(c.radius);
  RTCBounds* b = args->bounds_o;
  // Round outwards so the float box contains the double capsule.
  b->lower_x = std::nextafter(static_cast<float>(lo.x), -INFINITY);
  b->lower_y = std::nextafter(static_cast<float>(lo.y), -INFINITY);
  b->lower_z = std::nextafter(static_cast<float>(lo.z), -INFINITY);
  b->upper_x = std::nextafter(static_cast<float>(hi.x), INFINITY);
  b->upper_y = std::nextafter(static_cast<float>(hi.y), INFINITY);
  b->upper_z = std::nextafter(static_cast<float>(hi.z), INFINITY);
}

void GlowAccel::intersect(const RTCIntersectFunctionNArguments* args) {
  if (!args->valid[0]) return;
  const auto* self = static_cast<const GlowAccel*>(args->geometryUserPtr);
  const auto* ctx = reinterpret_cast<const CrossingContext*>(args->context);
  const uint32_t index = self->primitives_[args->primID];
  double t0, t1;
  if (rayCapsuleInterval(*ctx->ray, self->capsules_[index], t0, t1) && t0 <= ctx->tMax)
    ctx->out->push_back({index / GlowStrand::kBoundSegments, index % GlowStrand::kBoundSegments, t0, t1});
}

GlowAccel::GlowAccel(const GlowField& field) {
  constexpr int K = GlowStrand::kBoundSegments;
  // Each segment's capsule, its primitive index and its share of Embree's BVH (about 64 bytes a
  // primitive): refused before allocation when it does not fit (core/memory_budget.h).
  requireMemory(bytesFor(field.strandCount(), K * (sizeof(SegmentCapsule) + sizeof(uint32_t) + 64)),
                "the renderer's bounds of " + std::to_string(field.strandCount()) +
                    " strands (the sum of $.meshes[*].strands.count)");
  capsules_.resize(field.strandCount() * K);
  for (size_t i = 0; i < field.strandCount(); ++i) {
    const GlowStrand& g = field.strand(i);
    if (g.degenerate() || !(g.power() > 0.0)) continue;
    for (int k = 0; k < K; ++k) {
      const CurveSegment& seg = g.curve.segment(k);
      capsules_[i * K + k] = SegmentCapsule{seg.a, seg.b, (g.segmentRadius[k] + seg.deviation) * (1.0 + 1e-9)};
      primitives_.push_back(static_cast<uint32_t>(i * K + k));
    }
  }
  RTCDevice device = embreeDevice();
  scene_ = rtcNewScene(device);
  if (!primitives_.empty()) {
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
    rtcSetGeometryUserPrimitiveCount(geom, static_cast<unsigned>(primitives_.size()));
    rtcSetGeometryUserData(geom, this);
    rtcSetGeometryBoundsFunction(geom, &GlowAccel::bounds, this);
    rtcSetGeometryIntersectFunction(geom, &GlowAccel::intersect);
    rtcCommitGeometry(geom);
    rtcAttachGeometry(scene_, geom);
    rtcReleaseGeometry(geom);
  }
  rtcCommitScene(scene_);
  if (rtcGetDeviceError(device) != RTC_ERROR_NONE) throw GlowError("Embree: building the glow's bounds BVH failed");
}

GlowAccel::~GlowAccel() {
  if (scene_) rtcReleaseScene(scene_);
}

void GlowAccel::crossings(const Ray& ray, double tMax, std::vector<SegmentCrossing>& out) const {
  out.clear();
  if (primitives_.empty()) return;
  recordRayQuery(RayQuery::GlowCrossings, Ray{ray.origin, ray.direction, tMax});
  CrossingContext ctx;
  rtcInitIntersectContext(&ctx.base);
  ctx.ray = &ray;
  ctx.tMax = tMax;
  ctx.out = &out;
  RTCRayHit rh = toEmbreeRayHit(ray, tMax);
  rtcIntersect1(scene_, &ctx.base, &rh);
  std::sort(out.begin(), out.end(), [](const SegmentCrossing& a, const SegmentCrossing& b) {
    return a.strand != b.strand ? a.strand < b.strand : a.segment < b.segment;
  });
}

void GlowAccel::strandCrossings(uint32_t strand, const Ray& ray, std::vector<SegmentCrossing>& out) const {
  out.clear();
  for (uint32_t k = 0; k < GlowStrand::kBoundSegments; ++k) {
    double t0, t1;
    if (rayCapsuleInterval(ray, capsule(strand, k), t0, t1)) out.push_back({strand, k, t0, t1});
  }
}

bool GlowAccel::mayEmit(uint32_t strand, const Vec3& x) const {
  for (uint32_t k = 0; k < GlowStrand::kBoundSegments; ++k) {
    const SegmentCapsule& c = capsule(strand, k);
    if (c.radius >= 0.0 && distanceToSegment(x, c.a, c.b) <= c.radius) return true;
  }
  return false;
}

}  // namespace glow
