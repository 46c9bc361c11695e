// Bounds of the glow's active regions (docs/renderer.md, "The glow along a ray"): the engine's
// capsules (Embree user geometry, GlowAccel) against Embree 3's own round curves, on the default
// scene's 1001 strands, for the same rays.
//
// The renderer needs, for every strand segment (the eighth of its Bezier) a ray passes through,
// the ray interval inside that segment's bound: the line sampler spreads its sample over it and
// the ownership rule partitions the ray with it. GlowAccel gets it exactly from the capsule in
// double precision. A curve can only report the surface hits Embree finds, so here an
// intersection filter records and rejects every hit (Embree then goes on to the next one) and the
// interval of a segment is [first hit, last hit], or [0, last hit] for an odd number of hits (the
// origin inside). Two curve variants:
//
//  * RoundLinear: RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE with the very capsules of GlowAccel (chord,
//    radius), one lone segment each (neighbour flags 0). Embree 3.13 closes a segment without a
//    left neighbour with both spheres: a capsule. With RTC_CURVE_FLAG_NEIGHBOR_LEFT the start
//    sphere is left to the neighbour, and a zero-length neighbour a -> a does not supply it (the
//    probes printed at start-up show both).
//  * RoundBezier: RTC_GEOMETRY_TYPE_ROUND_BEZIER_CURVE, one sub-curve per strand segment (the
//    de Casteljau split of the strand's Bezier over [k/8, (k+1)/8]), every control point with the
//    segment's largest active radius: the exact tube, tighter than the capsule (no chord
//    deviation). Embree's sweep surface has no end caps (the segment ends are cut by planes normal
//    to the curve), so hits alone cannot close an interval that leaves through a segment's end.
//
// Before the benchmarks, a correctness report (stderr) compares the crossings of the three on the
// 960x540 camera rays and on random rays: counts, interval agreement with the capsules, and
// coverage of the emission (stratified points of every capsule crossing where the strand emits,
// and whether each method's crossings of that strand contain them).
//
// Run: build/bench/glow_bounds_bench --benchmark_enable_random_interleaving=true
//      (medians of 5 repetitions; --no-report skips the correctness report)
#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>

#include <algorithm>
#include <array>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <random>
#include <span>
#include <vector>

#include "core/error.h"
#include "io/preset.h"
#include "pipeline/scene_glow.h"
#include "render/embree_scene.h"
#include "render/render_scene.h"
#include "support/default_scene.h"

namespace glow {
namespace {

constexpr int kWidth = 960, kHeight = 540;
constexpr int kRandomRays = 200000;
constexpr uint32_t K = GlowStrand::kBoundSegments;

struct Query {
  Ray ray;
  double tMax = kInfinity;  // the first surface along the ray, as the renderer passes it
};

struct Fixture {
  std::shared_ptr<const RenderScene> scene;
  std::vector<Query> camera;  // one per pixel centre, pinhole through the lens centre
  std::vector<Query> random;  // origins uniform in the glow's box grown by 10%, uniform directions
};

const Fixture& fixture() {
  static const Fixture f = [] {
    LoadedScene loaded = test::loadDefaultScene(kWidth, kHeight);
    auto field = std::make_shared<const GlowField>(makeGlowField(loaded.scene, loaded.geometry));
    Fixture fx;
    fx.scene = buildRenderScene(loaded.scene, loaded.geometry, field);
    const RenderScene& s = *fx.scene;
    auto query = [&](const Ray& r) {
      const auto hit = s.surfaces->intersect(r);
      return Query{r, hit ? hit->t : kInfinity};
    };
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x)
        fx.camera.push_back(query(generateRay(s.camera, Vec2((x + 0.5) / kWidth, (y + 0.5) / kHeight), Vec2(0.5))));
    const Bounds3 box = field->bounds().expanded(0.1 * glm::length(field->bounds().hi - field->bounds().lo));
    std::mt19937_64 rng(20240917);
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    for (int i = 0; i < kRandomRays; ++i) {
      const Vec3 o = box.lo + Vec3(u01(rng), u01(rng), u01(rng)) * (box.hi - box.lo);
      const double z = 2.0 * u01(rng) - 1.0, phi = 2.0 * M_PI * u01(rng), rxy = std::sqrt(std::max(0.0, 1.0 - z * z));
      fx.random.push_back(query(Ray{o, Vec3(rxy * std::cos(phi), rxy * std::sin(phi), z), kInfinity}));
    }
    return fx;
  }();
  return f;
}

const GlowAccel& capsules() { return fixture().scene->glow->accel(); }
const GlowField& field() { return fixture().scene->glow->field(); }

std::span<const Query> rays(bool camera) { return camera ? fixture().camera : fixture().random; }

// Control points of the sub-curve over [t0, t1] (de Casteljau, twice), as GlowAccel splits.
std::array<Vec3, 4> subCurve(const CubicBezier& c, double t0, double t1) {
  auto split = [](const std::array<Vec3, 4>& p, double t, bool keepRight) {
    const Vec3 p01 = glm::mix(p[0], p[1], t), p12 = glm::mix(p[1], p[2], t), p23 = glm::mix(p[2], p[3], t);
    const Vec3 p012 = glm::mix(p01, p12, t), p123 = glm::mix(p12, p23, t);
    const Vec3 m = glm::mix(p012, p123, t);
    return keepRight ? std::array<Vec3, 4>{m, p123, p23, p[3]} : std::array<Vec3, 4>{p[0], p01, p012, m};
  };
  std::array<Vec3, 4> right = t0 > 0.0 ? split(c.p, t0, true) : c.p;
  const double u = t0 < 1.0 ? (t1 - t0) / (1.0 - t0) : 1.0;
  return u < 1.0 ? split(right, u, false) : right;
}

float roundedUp(double r) { return std::nextafter(static_cast<float>(r), INFINITY); }


enum class CurveKind { RoundLinear, RoundBezier };

struct CurveHit {
  uint32_t segment;  // strand * K + segment
  float t;
};

// The per-query state the filter appends to (the context is the first member, as GlowAccel's).
struct HitContext {
  RTCIntersectContext base;
  std::vector<CurveHit>* hits;  // null: only count them
  uint64_t count = 0;
};

struct CurveStats {
  uint64_t oddGroups = 0;   // segments with an odd number of hits, read as "origin inside"
  uint64_t manyGroups = 0;  // segments with more than two distinct hits
  uint64_t hits = 0;        // distinct hits
};

// Round curves for the bounds of every emitting strand segment; crossings from the hits alone.
class CurveBounds {
 public:
  CurveBounds(const GlowField& f, const GlowAccel& accel, CurveKind kind) {
    RTCDevice device = embreeDevice();
    scene_ = rtcNewScene(device);
    std::vector<std::array<float, 4>> vertices;
    std::vector<uint32_t> indices;
    auto vertex = [&](const Vec3& p, double r) {
      vertices.push_back({static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z), roundedUp(r)});
    };
    for (uint32_t i = 0; i < f.strandCount(); ++i)
      for (uint32_t k = 0; k < K; ++k) {
        const SegmentCapsule& c = accel.capsule(i, k);
        if (c.radius < 0.0) continue;  // emits nothing: GlowAccel has no capsule either
        const uint32_t base = static_cast<uint32_t>(vertices.size());
        if (kind == CurveKind::RoundLinear) {
          // A lone segment (no neighbour flags): Embree 3.13 then closes it with both spheres.
          vertex(c.a, c.radius);
          vertex(c.b, c.radius);
          indices.push_back(base);
          segmentOf_.push_back(i * K + k);
        } else {
          const std::array<Vec3, 4> q = subCurve(f.strand(i).curve.bezier(), double(k) / K, double(k + 1) / K);
          for (const Vec3& p : q) vertex(p, f.strand(i).segmentRadius[k]);
          indices.push_back(base);
          segmentOf_.push_back(i * K + k);
        }
      }
    if (!indices.empty()) {
      RTCGeometry geom = rtcNewGeometry(device, kind == CurveKind::RoundLinear ? RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE
                                                                               : RTC_GEOMETRY_TYPE_ROUND_BEZIER_CURVE);
      auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                                             4 * sizeof(float), vertices.size()));
      std::memcpy(vb, vertices.data(), vertices.size() * sizeof(vertices[0]));
      auto* ib = static_cast<uint32_t*>(
          rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT, sizeof(uint32_t), indices.size()));
      std::memcpy(ib, indices.data(), indices.size() * sizeof(uint32_t));
      if (kind == CurveKind::RoundLinear) {  // explicit: no segment has a neighbour
        auto* fb = static_cast<uint8_t*>(
            rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_FLAGS, 0, RTC_FORMAT_UCHAR, sizeof(uint8_t), indices.size()));
        std::memset(fb, 0, indices.size());
      }
      rtcSetGeometryUserData(geom, this);
      rtcSetGeometryIntersectFilterFunction(geom, &CurveBounds::filter);
      rtcCommitGeometry(geom);
      rtcAttachGeometry(scene_, geom);
      rtcReleaseGeometry(geom);
    }
    rtcCommitScene(scene_);
    if (rtcGetDeviceError(device) != RTC_ERROR_NONE) throw GlowError("Embree: building the curve bounds failed");
    primitives_ = indices.size();
  }
  ~CurveBounds() { rtcReleaseScene(scene_); }
  CurveBounds(const CurveBounds&) = delete;
  CurveBounds& operator=(const CurveBounds&) = delete;

  size_t primitiveCount() const { return primitives_; }

  // GlowAccel::crossings' contract from the hits: every segment entered within [0, tMax], in
  // (strand, segment) order, t1 not clipped to tMax, so the ray is traced to infinity.
  // clipTfar traces only to tMax: exits beyond it are lost (an invalid query, timed only as the
  // least a curve query could cost).
  void crossings(const Ray& ray, double tMax, bool clipTfar, std::vector<SegmentCrossing>& out,
                 CurveStats* stats = nullptr) const {
    thread_local std::vector<CurveHit> hits;
    hits.clear();
    out.clear();
    HitContext ctx;
    rtcInitIntersectContext(&ctx.base);
    ctx.hits = &hits;
    RTCRayHit rh = toEmbreeRayHit(ray, clipTfar ? tMax : kInfinity);
    rtcIntersect1(scene_, &ctx.base, &rh);
    std::sort(hits.begin(), hits.end(), [](const CurveHit& a, const CurveHit& b) {
      return a.segment != b.segment ? a.segment < b.segment : a.t < b.t;
    });
    // The same surface point can be reported more than once (the sweep's Newton iterations of
    // neighbouring subdivisions converge to it; spatial splits): keep one per 1e-6 (1 + t).
    hits.erase(std::unique(hits.begin(), hits.end(),
                           [](const CurveHit& a, const CurveHit& b) {
                             return a.segment == b.segment && b.t - a.t <= 1e-6f * (1.0f + a.t);
                           }),
               hits.end());
    for (size_t begin = 0, end = 0; begin < hits.size(); begin = end) {
      while (end < hits.size() && hits[end].segment == hits[begin].segment) ++end;
      const bool odd = (end - begin) % 2 == 1;
      const double t0 = odd ? 0.0 : hits[begin].t, t1 = hits[end - 1].t;
      if (stats) {
        stats->oddGroups += odd;
        stats->manyGroups += end - begin > 2;
      }
      if (t0 <= tMax && t1 > t0) out.push_back({hits[begin].segment / K, hits[begin].segment % K, t0, t1});
    }
    if (stats) stats->hits += hits.size();
  }

  // Embree's part alone: traversal and curve intersection to tMax, every hit only counted (the
  // floor under any use of these curves).
  uint64_t countHits(const Ray& ray, double tMax) const {
    HitContext ctx;
    rtcInitIntersectContext(&ctx.base);
    ctx.hits = nullptr;
    RTCRayHit rh = toEmbreeRayHit(ray, tMax);
    rtcIntersect1(scene_, &ctx.base, &rh);
    return ctx.count;
  }

  // Every hit of one ray (probes).
  std::vector<CurveHit> allHits(const Ray& ray) const {
    std::vector<CurveHit> hits;
    HitContext ctx;
    rtcInitIntersectContext(&ctx.base);
    ctx.hits = &hits;
    RTCRayHit rh = toEmbreeRayHit(ray, kInfinity);
    rtcIntersect1(scene_, &ctx.base, &rh);
    std::sort(hits.begin(), hits.end(), [](const CurveHit& a, const CurveHit& b) { return a.t < b.t; });
    return hits;
  }

 private:
  static void filter(const RTCFilterFunctionNArguments* args) {
    const auto* self = static_cast<const CurveBounds*>(args->geometryUserPtr);
    auto* ctx = reinterpret_cast<HitContext*>(args->context);
    for (unsigned i = 0; i < args->N; ++i) {
      if (args->valid[i] == 0) continue;
      if (ctx->hits)
        ctx->hits->push_back(
            {self->segmentOf_[RTCHitN_primID(args->hit, args->N, i)], RTCRayN_tfar(args->ray, args->N, i)});
      else
        ++ctx->count;
      args->valid[i] = 0;  // reject: Embree goes on to the next hit
    }
  }

  std::vector<uint32_t> segmentOf_;  // Embree primitive -> strand * K + segment
  size_t primitives_ = 0;
  RTCScene scene_ = nullptr;
};

const CurveBounds& roundLinear() {
  static const CurveBounds b(field(), capsules(), CurveKind::RoundLinear);
  return b;
}
const CurveBounds& roundBezier() {
  static const CurveBounds b(field(), capsules(), CurveKind::RoundBezier);
  return b;
}

// --- Probes: what Embree reports for one bound ------------------------------------------------

// A one-strand field is overkill for a probe: build the curves directly.
std::vector<float> probeHits(RTCGeometryType type, std::span<const std::array<float, 4>> v,
                             std::span<const uint32_t> idx, std::span<const uint8_t> flags, const Ray& ray) {
  RTCDevice device = embreeDevice();
  RTCScene scene = rtcNewScene(device);
  RTCGeometry geom = rtcNewGeometry(device, type);
  std::memcpy(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4, 16, v.size()), v.data(),
              v.size() * 16);
  std::memcpy(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT, 4, idx.size()), idx.data(),
              idx.size() * 4);
  if (!flags.empty())
    std::memcpy(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_FLAGS, 0, RTC_FORMAT_UCHAR, 1, flags.size()),
                flags.data(), flags.size());
  std::vector<float> ts;
  rtcSetGeometryUserData(geom, &ts);
  rtcSetGeometryIntersectFilterFunction(geom, [](const RTCFilterFunctionNArguments* args) {
    auto* out = static_cast<std::vector<float>*>(args->geometryUserPtr);
    for (unsigned i = 0; i < args->N; ++i)
      if (args->valid[i]) {
        out->push_back(RTCRayN_tfar(args->ray, args->N, i));
        args->valid[i] = 0;
      }
  });
  rtcCommitGeometry(geom);
  rtcAttachGeometry(scene, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(scene);
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh = toEmbreeRayHit(ray, kInfinity);
  rtcIntersect1(scene, &ctx, &rh);
  rtcReleaseScene(scene);
  std::sort(ts.begin(), ts.end());
  return ts;
}

void printProbes() {
  // A capsule from a = (0,0,0) to b = (1,0,0), radius 0.1, and a straight round Bezier on it.
  const std::array<float, 4> a{0, 0, 0, 0.1f}, b{1, 0, 0, 0.1f};
  const std::array<std::array<float, 4>, 3> trick{a, a, b};
  const std::array<uint32_t, 2> trickIdx{0, 1};
  const std::array<uint8_t, 2> trickFlags{RTC_CURVE_FLAG_NEIGHBOR_RIGHT, RTC_CURVE_FLAG_NEIGHBOR_LEFT};
  const std::array<std::array<float, 4>, 2> lone{a, b};
  const std::array<uint32_t, 1> loneIdx{0};
  const std::array<uint8_t, 1> loneFlags{0};
  const std::array<std::array<float, 4>, 4> bez{a, {1.f / 3, 0, 0, 0.1f}, {2.f / 3, 0, 0, 0.1f}, b};
  struct Probe {
    const char* what;
    Ray ray;
  };
  const Probe probes[] = {
      {"across the middle", Ray{Vec3(0.5, -1, 0), Vec3(0, 1, 0), kInfinity}},
      {"along the axis", Ray{Vec3(-1, 0, 0), Vec3(1, 0, 0), kInfinity}},
      {"across the cap at a", Ray{Vec3(-0.05, -1, 0), Vec3(0, 1, 0), kInfinity}},
      {"across the cap at b", Ray{Vec3(1.05, -1, 0), Vec3(0, 1, 0), kInfinity}},
      {"in the side, out at a", Ray{Vec3(0.5, -0.55, 0), glm::normalize(Vec3(-1, 1, 0)), kInfinity}},
      {"origin inside", Ray{Vec3(0.5, 0, 0), Vec3(0, 1, 0), kInfinity}},
  };
  auto show = [](const std::vector<float>& ts) {
    std::string s;
    char buf[32];
    for (size_t i = 0, j = 0; i < ts.size(); i = j) {
      while (j < ts.size() && ts[j] - ts[i] <= 1e-6f * (1.0f + ts[i])) ++j;
      if (j - i > 1)
        std::snprintf(buf, sizeof buf, " %.4f (x%zu)", ts[i], j - i);
      else
        std::snprintf(buf, sizeof buf, " %.4f", ts[i]);
      s += buf;
    }
    return ts.empty() ? std::string(" (none)") : s;
  };
  std::fprintf(stderr, "Probes: capsule a=(0,0,0) b=(1,0,0) r=0.1; hits t reported to a reject-all filter\n");
  std::fprintf(stderr, "  %-22s | %-16s | %-18s | %-22s | %s\n", "ray", "capsule (exact)", "round linear a,a,b",
               "round linear a,b alone", "round Bezier (straight)");
  for (const Probe& p : probes) {
    const Ray& ray = p.ray;
    double t0 = 0.0, t1 = 0.0;
    const bool hit = rayCapsuleInterval(ray, SegmentCapsule{Vec3(0.0), Vec3(1, 0, 0), 0.1}, t0, t1);
    char exact[40];
    std::snprintf(exact, sizeof exact, hit ? "%.4f %.4f" : "(none)", t0, t1);
    std::fprintf(stderr, "  %-22s | %-16s |%-19s |%-23s |%s\n", p.what, exact,
                 show(probeHits(RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE, trick, trickIdx, trickFlags, ray)).c_str(),
                 show(probeHits(RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE, lone, loneIdx, loneFlags, ray)).c_str(),
                 show(probeHits(RTC_GEOMETRY_TYPE_ROUND_BEZIER_CURVE, bez, loneIdx, {}, ray)).c_str());
  }
}

// --- Correctness on the default scene ----------------------------------------------------------

struct Comparison {
  uint64_t rays = 0, reference = 0, found = 0, matched = 0, onlyReference = 0, onlyFound = 0;
  uint64_t intervalOff = 0;  // matched crossings whose ends differ by more than the tolerance
  double maxEndError = 0.0;  // largest |t0 - t0'|, |t1 - t1'| over matched crossings
  uint64_t notInside = 0;    // matched crossings not inside the capsule's interval (tolerance)
  double length = 0.0;       // total crossing length, clipped to tMax
  uint64_t emittingSamples = 0, missedSamples = 0;
  CurveStats curve;
};

bool keyLess(const SegmentCrossing& a, const SegmentCrossing& b) {
  return a.strand != b.strand ? a.strand < b.strand : a.segment < b.segment;
}

void compare(std::span<const SegmentCrossing> ref, std::span<const SegmentCrossing> got, double tMax, Comparison& c) {
  c.reference += ref.size();
  c.found += got.size();
  for (const SegmentCrossing& g : got) c.length += std::min(g.t1, tMax) - g.t0;
  size_t i = 0, j = 0;
  while (i < ref.size() || j < got.size()) {
    if (j == got.size() || (i < ref.size() && keyLess(ref[i], got[j]))) {
      ++c.onlyReference;
      ++i;
    } else if (i == ref.size() || keyLess(got[j], ref[i])) {
      ++c.onlyFound;
      ++j;
    } else {
      ++c.matched;
      const double tol = 1e-4 * (1.0 + std::abs(ref[i].t1));  // float geometry and float t against double
      const double err = std::max(std::abs(ref[i].t0 - got[j].t0), std::abs(ref[i].t1 - got[j].t1));
      c.maxEndError = std::max(c.maxEndError, err);
      c.intervalOff += err > tol;
      c.notInside += got[j].t0 < ref[i].t0 - tol || got[j].t1 > ref[i].t1 + tol;
      ++i;
      ++j;
    }
  }
}

// Stratified points of every capsule crossing (clipped to tMax) where the strand emits: each
// method's crossings of that strand must contain them (any segment).
void coverage(const GlowField& f, std::span<const SegmentCrossing> ref, std::span<const SegmentCrossing> got[],
              int methods, const Ray& ray, double tMax, Comparison* c) {
  constexpr int kSamples = 8;
  for (const SegmentCrossing& r : ref) {
    const double t1 = std::min(r.t1, tMax);
    if (!(t1 > r.t0)) continue;
    for (int s = 0; s < kSamples; ++s) {
      const double t = r.t0 + (s + 0.5) / kSamples * (t1 - r.t0);
      if (f.strandEmission(r.strand, ray.at(t)) == Vec3(0.0)) continue;
      for (int m = 0; m < methods; ++m) {
        ++c[m].emittingSamples;
        bool covered = false;
        for (const SegmentCrossing& g : got[m]) covered |= g.strand == r.strand && g.t0 <= t && t <= g.t1;
        c[m].missedSamples += !covered;
      }
    }
  }
}

void printReport() {
  printProbes();
  const GlowField& f = field();
  const GlowAccel& accel = capsules();
  // Embree's sweep needs the radius below the curvature radius: how often the bounds break it.
  uint64_t segments = 0, tooThick = 0;
  for (uint32_t i = 0; i < f.strandCount(); ++i)
    for (uint32_t k = 0; k < K; ++k) {
      if (accel.capsule(i, k).radius < 0.0) continue;
      ++segments;
      double kappa = 0.0;
      for (int s = 0; s <= 16; ++s)
        kappa = std::max(kappa, glm::length(f.strand(i).curve.curvatureVector((k + s / 16.0) / K)));
      tooThick += f.strand(i).segmentRadius[k] * kappa >= 1.0;
    }
  std::fprintf(stderr,
               "\nDefault scene: %zu strands, %" PRIu64
               " emitting segments; GlowAccel %zu capsules, round linear %zu "
               "primitives, round Bezier %zu primitives\n"
               "  segments whose radius reaches the curvature radius (the sweep folds): %" PRIu64 "\n",
               f.strandCount(), segments, accel.primitiveCount(), roundLinear().primitiveCount(),
               roundBezier().primitiveCount(), tooThick);
  for (bool camera : {true, false}) {
    Comparison c[2];  // round linear, round Bezier; each against the capsules
    std::vector<SegmentCrossing> ref, lin, bez;
    for (const Query& q : rays(camera)) {
      accel.crossings(q.ray, q.tMax, ref);
      roundLinear().crossings(q.ray, q.tMax, false, lin, &c[0].curve);
      roundBezier().crossings(q.ray, q.tMax, false, bez, &c[1].curve);
      compare(ref, lin, q.tMax, c[0]);
      compare(ref, bez, q.tMax, c[1]);
      std::span<const SegmentCrossing> got[2] = {lin, bez};
      coverage(f, ref, got, 2, q.ray, q.tMax, c);
      ++c[0].rays;
    }
    double refLength = 0.0;
    uint64_t originInside = 0;
    for (const Query& q : rays(camera)) {
      accel.crossings(q.ray, q.tMax, ref);
      for (const SegmentCrossing& r : ref) {
        refLength += std::min(r.t1, q.tMax) - r.t0;
        originInside += r.t0 == 0.0;
      }
    }
    std::fprintf(stderr,
                 "\n%s rays: %" PRIu64 ", capsule crossings %" PRIu64 " (total length %.4g, origin inside %" PRIu64
                 ")\n",
                 camera ? "Camera (960x540)" : "Random", c[0].rays, c[0].reference, refLength, originInside);
    const char* names[2] = {"round linear capsules", "round Bezier tubes"};
    for (int m = 0; m < 2; ++m)
      std::fprintf(stderr,
                   "  %-22s crossings %" PRIu64 " (same segment as a capsule %" PRIu64 ", capsule only %" PRIu64
                   ", curve only %" PRIu64 ")\n  %-22s distinct hits %" PRIu64
                   ", segments hit an odd number of "
                   "times %" PRIu64 ", more than twice %" PRIu64 "\n  %-22s ends off by > 1e-4 (1 + t1): %" PRIu64
                   ", largest end difference %.3g, not inside the "
                   "capsule's interval %" PRIu64
                   ", total length %.4g\n"
                   "  %-22s emitting sample points %" PRIu64 ", not covered %" PRIu64 " (%.3f%%)\n",
                   names[m], c[m].found, c[m].matched, c[m].onlyReference, c[m].onlyFound, "", c[m].curve.hits,
                   c[m].curve.oddGroups, c[m].curve.manyGroups, "", c[m].intervalOff, c[m].maxEndError, c[m].notInside,
                   c[m].length, "", c[m].emittingSamples, c[m].missedSamples,
                   c[m].emittingSamples ? 100.0 * c[m].missedSamples / c[m].emittingSamples : 0.0);
  }
  std::fprintf(stderr, "\n");
}

// --- Timing ------------------------------------------------------------------------------------

template <typename Query1>
void timeQueries(benchmark::State& state, bool camera, Query1&& query) {
  const std::span<const Query> qs = rays(camera);
  std::vector<SegmentCrossing> out;
  uint64_t found = 0;
  for (auto _ : state) {
    for (const Query& q : qs) {
      query(q, out);
      found += out.size();
    }
  }
  benchmark::DoNotOptimize(found);
  state.SetItemsProcessed(state.iterations() * qs.size());
  // Seconds per query (printed with an SI prefix: 250n is 250 ns).
  state.counters["per_query"] = benchmark::Counter(
      static_cast<double>(qs.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["crossings_per_query"] = static_cast<double>(found) / (state.iterations() * qs.size());
}

// The engine's full query: Embree traversal, the exact capsule interval, the sort.
void BM_Capsules_GlowAccel(benchmark::State& state) {
  const GlowAccel& a = capsules();
  timeQueries(state, state.range(0),
              [&](const Query& q, std::vector<SegmentCrossing>& out) { a.crossings(q.ray, q.tMax, out); });
}
// Round linear capsules, traced to infinity (the exits beyond tMax are needed).
void BM_RoundLinear(benchmark::State& state) {
  const CurveBounds& b = roundLinear();
  timeQueries(state, state.range(0),
              [&](const Query& q, std::vector<SegmentCrossing>& out) { b.crossings(q.ray, q.tMax, false, out); });
}
// The same traced only to tMax: loses the exits beyond it, the least a curve query costs.
void BM_RoundLinear_TfarClipped(benchmark::State& state) {
  const CurveBounds& b = roundLinear();
  timeQueries(state, state.range(0),
              [&](const Query& q, std::vector<SegmentCrossing>& out) { b.crossings(q.ray, q.tMax, true, out); });
}
void BM_RoundLinear_TraversalOnly(benchmark::State& state) {
  const CurveBounds& b = roundLinear();
  timeQueries(state, state.range(0), [&](const Query& q, std::vector<SegmentCrossing>& out) {
    out.clear();
    benchmark::DoNotOptimize(b.countHits(q.ray, q.tMax));
  });
}
void BM_RoundBezier(benchmark::State& state) {
  const CurveBounds& b = roundBezier();
  timeQueries(state, state.range(0),
              [&](const Query& q, std::vector<SegmentCrossing>& out) { b.crossings(q.ray, q.tMax, false, out); });
}
void BM_RoundBezier_TfarClipped(benchmark::State& state) {
  const CurveBounds& b = roundBezier();
  timeQueries(state, state.range(0),
              [&](const Query& q, std::vector<SegmentCrossing>& out) { b.crossings(q.ray, q.tMax, true, out); });
}

// Arg 1: the 960x540 camera rays; 0: the random rays. Medians of 5 (the machine is shared).
#define GLOW_BOUNDS_BENCH(fn)         \
  BENCHMARK(fn)                       \
      ->ArgName("camera")             \
      ->Arg(1)                        \
      ->Arg(0)                        \
      ->Unit(benchmark::kMillisecond) \
      ->UseRealTime()                 \
      ->MinTime(1.0)                  \
      ->Repetitions(5)                \
      ->ReportAggregatesOnly(true)
GLOW_BOUNDS_BENCH(BM_Capsules_GlowAccel);
GLOW_BOUNDS_BENCH(BM_RoundLinear);
GLOW_BOUNDS_BENCH(BM_RoundLinear_TfarClipped);
GLOW_BOUNDS_BENCH(BM_RoundLinear_TraversalOnly);
GLOW_BOUNDS_BENCH(BM_RoundBezier);
GLOW_BOUNDS_BENCH(BM_RoundBezier_TfarClipped);

}  // namespace
}  // namespace glow

int main(int argc, char** argv) {
  bool report = true;
  int n = 0;
  for (int i = 0; i < argc; ++i) {
    if (std::strcmp(argv[i], "--no-report") == 0)
      report = false;
    else
      argv[n++] = argv[i];
  }
  argc = n;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (report) glow::printReport();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
