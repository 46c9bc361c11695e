// Renderer benchmarks (issue 4, docs/renderer.md):
//  * camera-path throughput on resources/default.json at 960x540 (samples per second, with and
//    without its glow), and in the same run the raw Embree primary-ray rate on the same scene
//    and camera (single rays and ray streams), the yardstick the path tracer is held to;
//  * the same pass's rays alone: every query one pass made, recorded and traced again through
//    Embree with no shading around it, the most throughput shading work could ever leave;
//  * time to reach a given RMSE on a glowing tube over a diffuse plane, NEE+MIS against
//    BSDF-only sampling, and on the same tube's own pixels seen across (its line integrals).
// Run: build/bench/render_bench     (medians of 5 repetitions, 3 for BSDF-only; about 15 minutes)
#include <benchmark/benchmark.h>
#include <embree3/rtcore.h>
#include <tbb/blocked_range.h>
#include <tbb/blocked_range2d.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <vector>

#include "core/huge_page_allocator.h"
#include "core/rng.h"
#include "io/preset.h"
#include "pipeline/scene_glow.h"
#include "render/query_log.h"
#include "render/renderer.h"
#include "support/default_scene.h"

namespace glow {
namespace {

constexpr int kWidth = 960, kHeight = 540;

struct DefaultScene {
  std::shared_ptr<const RenderScene> withGlow, withoutGlow;
  RendererOptions options;
};

const DefaultScene& defaultScene() {
  static const DefaultScene scene = [] {
    LoadedScene loaded = test::loadDefaultScene(kWidth, kHeight);
    auto field = std::make_shared<const GlowField>(makeGlowField(loaded.scene, loaded.geometry));
    DefaultScene s;
    s.withGlow = buildRenderScene(loaded.scene, loaded.geometry, field);
    s.withoutGlow = buildRenderScene(loaded.scene, loaded.geometry);
    s.options = rendererOptions(loaded.scene.render);
    return s;
  }();
  return scene;
}

void renderSamples(benchmark::State& state, const std::shared_ptr<const RenderScene>& scene, bool levelSet = true) {
  RendererOptions options = defaultScene().options;
  options.integrator.glowSurfaceFeatures = levelSet;
  const Renderer renderer(scene, options);
  Film film(kWidth, kHeight);
  uint64_t rays = 0;
  for (auto _ : state) rays += renderer.renderPass(film, 1).rays;
  state.SetItemsProcessed(state.iterations() * kWidth * kHeight);
  // Surface rays (camera, bounce, shadow) per second, against the raw primary-ray rate.
  state.counters["rays_per_second"] = benchmark::Counter(static_cast<double>(rays), benchmark::Counter::kIsRate);
  state.counters["rays_per_sample"] = static_cast<double>(rays) / (double(state.iterations()) * kWidth * kHeight);
  state.counters["rejected"] = static_cast<double>(film.rejectedSamples());
}

// One camera sample per pixel per iteration, the full path tracer with the default scene's glow.
void BM_DefaultScene_CameraPaths(benchmark::State& state) { renderSamples(state, defaultScene().withGlow); }
// The same without the glow (strands not solved): what the glow costs.
void BM_DefaultScene_CameraPathsNoGlow(benchmark::State& state) { renderSamples(state, defaultScene().withoutGlow); }
// With the glow but without its level set in the feature buffers (IntegratorSettings::
// glowSurfaceFeatures off: a PNG without the denoiser, the undenoised viewport).
void BM_DefaultScene_CameraPathsNoLevelSet(benchmark::State& state) {
  renderSamples(state, defaultScene().withGlow, false);
}

// The queries of one 1-spp pass of the path tracer, in the order it made them. Recorded on one
// thread (TBB limited to the caller, so one thread-local log sees every tile in turn); the film
// and the queries do not depend on the thread count.
struct RecordedPass {
  std::vector<LoggedQuery> queries;
  uint64_t surfaceRays = 0;  // PassResult::rays of the recorded pass
};

RecordedPass recordPass(const std::shared_ptr<const RenderScene>& scene) {
  RecordedPass pass;
  const tbb::global_control oneThread(tbb::global_control::max_allowed_parallelism, 1);
  Film film(kWidth, kHeight);
  logRayQueriesOfThisThread(&pass.queries);
  pass.surfaceRays = Renderer(scene, defaultScene().options).renderPass(film, 1).rays;
  logRayQueriesOfThisThread(nullptr);
  return pass;
}

const RecordedPass& recordedPass(bool withGlow) {
  static const RecordedPass glow = recordPass(defaultScene().withGlow);
  static const RecordedPass noGlow = recordPass(defaultScene().withoutGlow);
  return withGlow ? glow : noGlow;
}

// Traces a recorded pass again: its surface rays through the surface BVH (rtcIntersect1 and
// rtcOccluded1, as the raw primary-ray rate is measured) and, with `glowBounds`, its glow
// queries through GlowAccel::crossings. Consecutive runs of queries stay together on a thread,
// so the rays keep the coherence they had in the pass. Items: the pass's samples, so the rate is
// the samples per second the path tracer would reach if everything but these queries were free.
void replayPass(benchmark::State& state, bool withGlow, bool glowBounds) {
  const RecordedPass& pass = recordedPass(withGlow);
  const RenderScene& scene = *defaultScene().withGlow;
  const RTCScene rtc = scene.surfaces->handle();
  uint64_t surfaceRays = 0, glowQueries = 0;
  for (const LoggedQuery& q : pass.queries) (q.kind == RayQuery::GlowCrossings ? glowQueries : surfaceRays)++;
  if (surfaceRays != pass.surfaceRays) {
    state.SkipWithError("the recorded pass lost surface rays");
    return;
  }
  constexpr size_t kChunk = 1024;
  const size_t chunks = (pass.queries.size() + kChunk - 1) / kChunk;
  uint64_t hits = 0;
  std::atomic<uint64_t> glowCrossings{0};
  for (auto _ : state) {
    std::atomic<uint64_t> passHits{0};
    tbb::parallel_for(tbb::blocked_range<size_t>(0, chunks, 1), [&](const tbb::blocked_range<size_t>& r) {
      thread_local std::vector<SegmentCrossing> crossings;
      RTCIntersectContext context;
      rtcInitIntersectContext(&context);
      uint64_t h = 0, g = 0;
      for (size_t i = r.begin() * kChunk; i < std::min(pass.queries.size(), r.end() * kChunk); ++i) {
        const LoggedQuery& q = pass.queries[i];
        RTCRayHit rh = toEmbreeRayHit(q.ray, q.ray.tMax);
        switch (q.kind) {
          case RayQuery::SurfaceClosestHit:
            rtcIntersect1(rtc, &context, &rh);
            h += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
            break;
          case RayQuery::SurfaceAnyHit:
            rtcOccluded1(rtc, &context, &rh.ray);
            h += rh.ray.tfar < 0.0f;
            break;
          case RayQuery::GlowCrossings:
            if (!glowBounds) break;
            scene.glow->accel().crossings(q.ray, q.ray.tMax, crossings);
            g += crossings.size();
            break;
        }
      }
      passHits += h;
      glowCrossings += g;
    });
    hits += passHits;
  }
  benchmark::DoNotOptimize(hits);
  state.SetItemsProcessed(state.iterations() * kWidth * kHeight);
  if (glowBounds && glowQueries > 0)  // capsules a glow query enters (line integrals, level-set traces)
    state.counters["crossings_per_glow_query"] =
        static_cast<double>(glowCrossings) / (static_cast<double>(state.iterations()) * glowQueries);
  state.counters["rays_per_sample"] = static_cast<double>(surfaceRays) / (kWidth * kHeight);
  state.counters["glow_queries_per_sample"] = static_cast<double>(glowQueries) / (kWidth * kHeight);
}
// The surface rays of a pass with the glow; the same with its glow-bound queries; the surface
// rays of a pass without the glow.
void BM_DefaultScene_CameraPathRays(benchmark::State& state) { replayPass(state, true, false); }
void BM_DefaultScene_CameraPathRaysAndGlowBounds(benchmark::State& state) { replayPass(state, true, true); }
void BM_DefaultScene_CameraPathRaysNoGlow(benchmark::State& state) { replayPass(state, false, false); }

// GlowField queries at points the renderer asks about: 4096 points drawn by power from the
// default scene's glow (GlowEmissionSampler::sample), so each lies in an active region like a line-integral
// or light sample. Closest point by branch and bound against the exhaustive search, and the
// light sample itself.
struct GlowQueries {
  const GlowField* field = nullptr;
  const GlowEmissionSampler* sampler = nullptr;
  std::vector<EmissionSample> points;
};

const GlowQueries& glowQueries() {
  static const GlowQueries q = [] {
    GlowQueries out;
    out.field = &defaultScene().withGlow->glow->field();
    out.sampler = &defaultScene().withGlow->glow->sampler();
    Pcg32 rng(7);
    for (int i = 0; i < 4096; ++i)
      out.points.push_back(out.sampler->sample(rng.nextDouble(), rng.nextDouble(), {rng.nextDouble(), rng.nextDouble()}));
    return out;
  }();
  return q;
}

template <bool Exhaustive>
void closestPoints(benchmark::State& state) {
  const GlowQueries& q = glowQueries();
  for (auto _ : state)
    for (const EmissionSample& p : q.points) {
      const StrandCurve& curve = q.field->strand(p.strand).curve;
      benchmark::DoNotOptimize(Exhaustive ? curve.closestPointExhaustive(p.position) : curve.closestPoint(p.position));
    }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(q.points.size()));
}
void BM_Glow_ClosestPoint(benchmark::State& state) { closestPoints<false>(state); }
void BM_Glow_ClosestPointExhaustive(benchmark::State& state) { closestPoints<true>(state); }

// A light sample and its emission (as next-event estimation asks for both of a point it sees).
void BM_Glow_SampleEmission(benchmark::State& state) {
  const GlowQueries& q = glowQueries();
  Pcg32 rng(8);
  for (auto _ : state)
    for (size_t i = 0; i < q.points.size(); ++i) {
      const EmissionSample e = q.sampler->sample(rng.nextDouble(), rng.nextDouble(), {rng.nextDouble(), rng.nextDouble()});
      benchmark::DoNotOptimize(e);
      benchmark::DoNotOptimize(q.sampler->emissionOf(e));
    }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(q.points.size()));
}

// Primary rays only: the camera rays of one sample per pixel, closest hit, tile-parallel on TBB
// like the renderer. `stream`: rtcIntersect1M over each tile's rays (coherent context).
void primaryRays(benchmark::State& state, bool stream) {
  const RenderScene& scene = *defaultScene().withGlow;
  const RTCScene rtc = scene.surfaces->handle();
  uint64_t hits = 0;
  for (auto _ : state) {
    std::atomic<uint64_t> passHits{0};
    tbb::parallel_for(tbb::blocked_range2d<int>(0, kHeight, 16, 0, kWidth, 16), [&](const tbb::blocked_range2d<int>& r) {
      // blocked_range2d splits down to between one and two grains per side.
      thread_local std::vector<RTCRayHit> rays;
      rays.resize(r.rows().size() * r.cols().size());
      int n = 0;
      for (int y = r.rows().begin(); y < r.rows().end(); ++y)
        for (int x = r.cols().begin(); x < r.cols().end(); ++x) {
          const Ray ray = generateRay(scene.camera, Vec2((x + 0.5) / kWidth, (y + 0.5) / kHeight), Vec2(0.5));
          rays[n++] = toEmbreeRayHit(ray, kInfinity);
        }
      RTCIntersectContext context;
      rtcInitIntersectContext(&context);
      uint64_t h = 0;
      if (stream) {
        context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
        rtcIntersect1M(rtc, &context, rays.data(), static_cast<unsigned>(n), sizeof(RTCRayHit));
      } else {
        for (int i = 0; i < n; ++i) rtcIntersect1(rtc, &context, &rays[i]);
      }
      for (int i = 0; i < n; ++i) h += rays[i].hit.geomID != RTC_INVALID_GEOMETRY_ID;
      passHits += h;
    });
    hits += passHits;
  }
  benchmark::DoNotOptimize(hits);
  state.SetItemsProcessed(state.iterations() * kWidth * kHeight);
}
void BM_DefaultScene_PrimaryRays(benchmark::State& state) { primaryRays(state, false); }
void BM_DefaultScene_PrimaryRayStreams(benchmark::State& state) { primaryRays(state, true); }

// A glowing tube (a straight neon column, constant coefficients) over a diffuse floor, lit only
// by the glow: how long each light strategy takes to bring the image's relative RMSE against a
// converged reference below kTargetRmse.
constexpr double kTargetRmse = 0.05;
constexpr int kTubeWidth = 64, kTubeHeight = 40;

Scene glowingTube() {
  Scene s;
  // Looking down at the floor under the tube, the tube itself just above the frame: every pixel
  // is a surface lit only by the glow (the tube's own pixels would measure pixel coverage, not
  // light sampling).
  s.camera.position = Vec3(0, 1.6, 1.4);
  s.camera.target = Vec3(0, 0, 0.6);
  s.camera.fov_deg = 40.0;
  s.environment.color = Vec3(0.0);
  s.render.width = kTubeWidth;
  s.render.height = kTubeHeight;
  s.render.max_depth = 4;
  DischargeSettings& d = s.discharge;
  d.gas = "neon";
  d.ionization = IonizationSource::Direct;
  d.alpha0 = d.eta = 2.0;
  d.kappa = 0.0;
  d.beta = d.ionDensity = d.diffusion = 0.0;
  d.field = FieldProfile::Uniform;
  d.rootWidth = 0.015;
  d.intensityScale = 0.05;
  const Vec3 a(-0.7, 0.35, 0), b(0.7, 0.35, 0);
  s.strands.push_back(ExplicitStrand{CubicBezier{{a, a + (b - a) / 3.0, a + 2.0 * (b - a) / 3.0, b}}});
  SceneMesh floor;
  floor.name = "floor";
  floor.source = ProceduralMesh{PlaneMesh{Vec2(6, 6), 0}};
  floor.material = DiffuseMaterial{Vec3(0.6)};
  s.meshes.push_back(floor);
  return s;
}

// The same tube seen across from the front, close enough that it spans a third of the frame and
// nothing else is in view: every pixel's noise is the line integral's through the channel (the
// sampler of glow_line_sampler.h), not the floor's light sampling.
Scene glowingTubeSeenAcross() {
  Scene s = glowingTube();
  s.camera.position = Vec3(0, 0.35, 1.2);
  s.camera.target = Vec3(0, 0.35, 0);
  s.camera.fov_deg = 6.0;
  return s;
}

// A vertical column over the floor, seen from the side: the column's pixels (a tenth of the frame)
// are the noisy ones, the floor is lit by it, the sky is black. What adaptive sampling is for.
Scene glowingColumnOverFloor() {
  Scene s = glowingTube();
  s.camera.position = Vec3(0, 0.5, 2.4);
  s.camera.target = Vec3(0, 0.35, 0);
  s.camera.fov_deg = 35.0;
  const Vec3 a(0, 0.05, 0), b(0, 0.75, 0);
  s.strands = {ExplicitStrand{CubicBezier{{a, a + (b - a) / 3.0, a + 2.0 * (b - a) / 3.0, b}}}};
  return s;
}

struct TubeScene {
  std::shared_ptr<const RenderScene> scene;
  FilmBuffers reference;
  double referenceMean = 0.0;
};

// The scene and its converged reference (4096 spp, its own seed).
TubeScene makeTubeScene(const Scene& s) {
  const SceneGeometry geometry = loadSceneGeometry(s);
  TubeScene t;
  t.scene = buildRenderScene(s, geometry, std::make_shared<const GlowField>(makeGlowField(s, geometry)));
  RendererOptions options = rendererOptions(s.render);
  options.seed = 999;  // independent of the measured renders
  const Renderer renderer(t.scene, options);
  Film film(kTubeWidth, kTubeHeight);
  renderer.renderPass(film, 4096);
  t.reference = film.resolve();
  for (float v : t.reference.beauty) t.referenceMean += v;
  t.referenceMean /= t.reference.beauty.size();
  return t;
}
const TubeScene& tubeScene() {
  static const TubeScene tube = makeTubeScene(glowingTube());
  return tube;
}
const TubeScene& tubeSeenAcrossScene() {
  static const TubeScene tube = makeTubeScene(glowingTubeSeenAcross());
  return tube;
}

const TubeScene& columnOverFloorScene() {
  static const TubeScene column = makeTubeScene(glowingColumnOverFloor());
  return column;
}

double relativeRmse(const Film& film, const TubeScene& tube) {
  const FilmBuffers f = film.resolve();
  double sum = 0.0;
  for (size_t i = 0; i < f.beauty.size(); ++i) sum += sqr(f.beauty[i] - tube.reference.beauty[i]);
  return std::sqrt(sum / f.beauty.size()) / tube.referenceMean;
}

void timeToRmse(benchmark::State& state, LightStrategy strategy, const TubeScene& tube = tubeScene()) {
  RendererOptions options = rendererOptions(glowingTube().render);
  options.integrator.lightStrategy = strategy;
  const Renderer renderer(tube.scene, options);
  int spp = 0;
  for (auto _ : state) {
    Film film(kTubeWidth, kTubeHeight);
    const auto start = std::chrono::steady_clock::now();
    double seconds = 0.0;
    for (spp = 0; spp < (1 << 16);) {
      const int pass = std::max(1, spp / 4);  // geometric passes: few RMSE checks
      renderer.renderPass(film, pass);
      spp += pass;
      if (relativeRmse(film, tube) < kTargetRmse) break;
    }
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    state.SetIterationTime(seconds);
  }
  state.counters["spp"] = spp;
}
// Uniform against adaptive sampling (render/adaptive_sampling.h), to the same relative RMSE of the
// whole image: each budget of the ladder 8, 12, 16, 24, 32, ... rendered afresh (an adaptive plan
// is made for its budget), the time of the first that reaches it.
void columnTimeToRmse(benchmark::State& state, std::optional<NoiseMeasure> adaptive) {
  const TubeScene& column = columnOverFloorScene();
  const Renderer renderer(column.scene, rendererOptions(glowingColumnOverFloor().render));
  for (auto _ : state) {
    for (int budget = 8;; budget = budget % 3 == 0 ? budget / 3 * 4 : budget / 2 * 3) {
      Film film(kTubeWidth, kTubeHeight);
      const auto start = std::chrono::steady_clock::now();
      if (adaptive) {
        const uint32_t pilot = adaptivePilotSamples(budget);
        renderer.renderPilotTo(film, pilot);
        renderer.renderPlanTo(film, planSamples(film, budget - pilot, *adaptive), 1.0);
      } else {
        renderer.renderPass(film, budget);
      }
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (relativeRmse(film, column) < kTargetRmse || budget >= (1 << 14)) {
        state.SetIterationTime(seconds);
        // The samples taken, on average per pixel.
        state.counters["spp"] = static_cast<double>(film.totalSamples()) / (kTubeWidth * kTubeHeight);
        break;
      }
    }
  }
}
// The relative RMSE is of the linear image, so Linear is the shares' best case here, and Display
// (Glow's: the error a viewer sees) a compromise; Relative starves the bright column.
void BM_ColumnOverFloor_TimeToRmse_Uniform(benchmark::State& state) { columnTimeToRmse(state, std::nullopt); }
void BM_ColumnOverFloor_TimeToRmse_Adaptive(benchmark::State& state) { columnTimeToRmse(state, NoiseMeasure::Display); }
void BM_ColumnOverFloor_TimeToRmse_AdaptiveLinear(benchmark::State& state) {
  columnTimeToRmse(state, NoiseMeasure::Linear);
}
void BM_ColumnOverFloor_TimeToRmse_AdaptiveRelative(benchmark::State& state) {
  columnTimeToRmse(state, NoiseMeasure::Relative);
}

// A 960x540 film's construction, and a buffer of the same bytes (about sizeof(Pixel) x 518400)
// value-initialised in transparent huge pages against ordinary 4 KB ones: what
// core/huge_page_allocator.h saves each film (docs/renderer.md, Benchmarks).
void BM_Film_Construct(benchmark::State& state) {
  for (auto _ : state) {
    Film film(kWidth, kHeight);
    benchmark::DoNotOptimize(&film);
  }
}
constexpr size_t kFilmDoubles = size_t{174} << 17;  // 174 MB
void BM_FilmSizedBuffer_HugePages(benchmark::State& state) {
  for (auto _ : state) {
    std::vector<double, HugePageAllocator<double>> buffer(kFilmDoubles);
    benchmark::DoNotOptimize(buffer.data());
  }
}
void BM_FilmSizedBuffer_SmallPages(benchmark::State& state) {
  for (auto _ : state) {
    std::vector<double> buffer(kFilmDoubles);
    benchmark::DoNotOptimize(buffer.data());
  }
}

// Resolving a rendered 960x540 film into the buffers the viewport shows and the EXR holds (after
// every viewport pass and at the end of a render): rows on the TBB threads, buffers in huge pages.
void BM_Film_Resolve(benchmark::State& state) {
  Film film(kWidth, kHeight);
  Renderer(defaultScene().withGlow, defaultScene().options).renderPass(film, 1);
  for (auto _ : state) {
    const FilmBuffers buffers = film.resolve();
    benchmark::DoNotOptimize(buffers.beauty.data());
  }
}

void BM_GlowTube_TimeToRmse_NeeMis(benchmark::State& state) { timeToRmse(state, LightStrategy::Mis); }
void BM_GlowTube_TimeToRmse_BsdfOnly(benchmark::State& state) { timeToRmse(state, LightStrategy::BsdfOnly); }
void BM_GlowTubeSeenAcross_TimeToRmse(benchmark::State& state) {
  timeToRmse(state, LightStrategy::Mis, tubeSeenAcrossScene());
}

// Medians of repetitions (the machine is shared; means would follow its load).
BENCHMARK(BM_DefaultScene_PrimaryRays)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0)
    ->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_DefaultScene_PrimaryRayStreams)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0)
    ->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_DefaultScene_CameraPathsNoGlow)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0)
    ->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_DefaultScene_CameraPathsNoLevelSet)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0)
    ->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_DefaultScene_CameraPaths)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0)
    ->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_DefaultScene_CameraPathRaysNoGlow)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0)
    ->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_DefaultScene_CameraPathRays)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0)
    ->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_DefaultScene_CameraPathRaysAndGlowBounds)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0)
    ->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Film_Construct)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Film_Resolve)->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_FilmSizedBuffer_HugePages)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_FilmSizedBuffer_SmallPages)->Unit(benchmark::kMillisecond)->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_Glow_ClosestPoint)->Unit(benchmark::kMicrosecond)->MinTime(0.5);
BENCHMARK(BM_Glow_ClosestPointExhaustive)->Unit(benchmark::kMicrosecond)->MinTime(0.5);
BENCHMARK(BM_Glow_SampleEmission)->Unit(benchmark::kMicrosecond)->MinTime(0.5);
BENCHMARK(BM_GlowTube_TimeToRmse_NeeMis)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(1)
    ->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_GlowTubeSeenAcross_TimeToRmse)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(1)
    ->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_ColumnOverFloor_TimeToRmse_Uniform)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(1)
    ->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_ColumnOverFloor_TimeToRmse_Adaptive)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(1)
    ->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_ColumnOverFloor_TimeToRmse_AdaptiveLinear)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(1)
    ->Repetitions(5)->ReportAggregatesOnly(true);
BENCHMARK(BM_ColumnOverFloor_TimeToRmse_AdaptiveRelative)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(1)
    ->Repetitions(5)->ReportAggregatesOnly(true);
// BSDF-only takes minutes per run: three are enough for its median.
BENCHMARK(BM_GlowTube_TimeToRmse_BsdfOnly)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(1)
    ->Repetitions(3)->ReportAggregatesOnly(true);

}  // namespace
}  // namespace glow

BENCHMARK_MAIN();
