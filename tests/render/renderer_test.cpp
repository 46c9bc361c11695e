// The renderer as a whole (render/renderer.h, render/path_tracer.h): the white furnace, bit-for-bit
// determinism across thread counts and pass sizes, cancellation, and the Monte Carlo convergence
// rate against a high-sample reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <thread>

#include "glow_scenes.h"
#include "render/query_log.h"

namespace glow {
namespace {

using testing::furnaceScene;
using testing::materialsScene;
using testing::render;

TEST(WhiteFurnace, ConvexDiffuseObjectInAConstantEnvironmentReflectsItsAlbedo) {
  // Every path leaving a convex object escapes, so each pixel on the sphere sees L = albedo *
  // L_env exactly, and the background sees L_env: any bias in BSDF sampling, light sampling or
  // their MIS weights shows as a departure from that.
  for (const Rgb albedo : {Rgb(1.0), Rgb(0.5, 0.25, 0.8)}) {
    for (LightStrategy strategy : {LightStrategy::Mis, LightStrategy::LightOnly, LightStrategy::BsdfOnly}) {
      const Scene scene = furnaceScene(albedo, Rgb(1.0));
      RendererOptions options = rendererOptions(scene.render);
      options.integrator.lightStrategy = strategy;
      const Film film = render(scene, 64, options);
      // Per pixel: within five standard errors (edge pixels mix sphere and background, so
      // between albedo and 1); over the sphere's central disk: the albedo to 0.5%.
      Rgb centreSum(0.0);
      int centreCount = 0;
      for (int y = 0; y < film.height(); ++y)
        for (int x = 0; x < film.width(); ++x) {
          const Rgb L = film.mean(x, y);
          // The film's variance is the luminance's, so the per-pixel bound is on luminance.
          const double tol = 5.0 * std::sqrt(film.varianceOfMean(x, y)) + 1e-3;
          EXPECT_GE(luminance(L), luminance(albedo) - tol) << x << "," << y;
          EXPECT_LE(luminance(L), 1.0 + tol) << x << "," << y;
          if (sqr(x + 0.5 - film.width() / 2.0) + sqr(y + 0.5 - film.height() / 2.0) < sqr(film.width() / 5.0)) {
            centreSum += L;
            ++centreCount;
          }
        }
      ASSERT_GT(centreCount, 0);
      const Rgb centre = centreSum / static_cast<double>(centreCount);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(centre[c], albedo[c], 5e-3 * albedo[c]) << "strategy " << static_cast<int>(strategy);
    }
  }
}

bool identical(const Film& a, const Film& b) {
  const FilmBuffers x = a.resolve(), y = b.resolve();
  return x.beauty == y.beauty && x.albedo == y.albedo && x.normal == y.normal && x.variance == y.variance &&
         x.sampleCount == y.sampleCount &&
         std::equal(x.depth.begin(), x.depth.end(), y.depth.begin(), [](float p, float q) {
           return p == q || (std::isinf(p) && std::isinf(q));
         });
}

TEST(Determinism, SameImageBitForBitOnOneAndTwoThreads) {
  // With a glowing strand in the scene, so the glow's line integrals, light sampling and
  // level-set buffers are covered too.
  Scene scene = materialsScene();
  scene.discharge = testing::constantStrandSettings(0.03);
  scene.strands.push_back(ExplicitStrand{testing::straightCurve(Vec3(-1, 1.2, 0.2), Vec3(1, 0.9, -0.2))});
  const auto g = testing::buildGlowScene(scene);
  RendererOptions options = rendererOptions(scene.render);
  options.tileSize = 8;
  auto renderOn = [&](int threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    const Renderer renderer(g.render, options);
    Film film(scene.render.width, scene.render.height);
    renderer.renderPass(film, 8);
    return film;
  };
  const Film one = renderOn(1), two = renderOn(2);
  EXPECT_TRUE(identical(one, two));
  EXPECT_GT(luminance(one.mean(16, 8)), 0.0);
}

TEST(Determinism, PassSizeDoesNotChangeTheImage) {
  // Progressive passes continue each pixel's sample sequence: 8 passes of 1 spp == 1 pass of 8.
  const Scene scene = materialsScene(16, 12);
  const RendererOptions options = rendererOptions(scene.render);
  EXPECT_TRUE(identical(render(scene, 8, options, 1), render(scene, 8, options, 8)));
}

TEST(Determinism, SeedChangesTheNoiseNotTheImage) {
  const Scene scene = materialsScene(16, 12);
  RendererOptions a = rendererOptions(scene.render), b = a;
  b.seed = a.seed + 1;
  const Film fa = render(scene, 4, a), fb = render(scene, 4, b);
  EXPECT_FALSE(identical(fa, fb));
}

// PassResult::rays counts what the tracer traced: one camera ray per sample when nothing
// scatters (max depth 0), more once vertices add bounce and shadow rays, and the same count on
// any thread count (the paths are).
TEST(RayCount, CountsCameraBounceAndShadowRays) {
  const Scene scene = materialsScene(16, 12);
  auto rays = [&](int maxDepth, int threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    RendererOptions options = rendererOptions(scene.render);
    options.integrator.maxDepth = maxDepth;
    const Renderer renderer(testing::build(scene), options);
    Film film(scene.render.width, scene.render.height);
    const PassResult r = renderer.renderPass(film, 2);
    EXPECT_EQ(r.samples, 16u * 12u * 2u);
    return std::pair{r.rays, r.samples};
  };
  const auto [cameraOnly, samples] = rays(0, 2);
  EXPECT_EQ(cameraOnly, samples);
  const auto [paths, samplesAgain] = rays(4, 2);
  EXPECT_GT(paths, samplesAgain);  // hits add bounce rays and, the environment being lit, shadow rays
  EXPECT_EQ(rays(4, 1).first, paths);
}

// IntegratorSettings::glowSurfaceFeatures off: every radiance buffer is the same bit for bit (the
// level-set trace draws no random numbers), and albedo, normal and depth are the first surface's;
// on, the pixels whose camera rays enter the glow before the surface have the glow's zero albedo.
TEST(FeatureBuffers, WithoutTheLevelSetTheRadianceIsTheSameAndTheFeaturesAreTheSurfaces) {
  Scene scene = materialsScene(32, 24);
  scene.discharge = testing::constantStrandSettings(0.08);
  scene.strands.push_back(ExplicitStrand{testing::straightCurve(Vec3(-1, 1.2, 0.2), Vec3(1, 0.9, -0.2))});
  const auto glow = testing::buildGlowScene(scene);
  auto render = [&](bool levelSet) {
    RendererOptions options = rendererOptions(scene.render);
    options.integrator.glowSurfaceFeatures = levelSet;
    Film film(scene.render.width, scene.render.height);
    Renderer(glow.render, options).renderPass(film, 4);
    return film.resolve();
  };
  const FilmBuffers on = render(true), off = render(false);
  EXPECT_EQ(off.beauty, on.beauty);
  EXPECT_EQ(off.variance, on.variance);
  EXPECT_EQ(off.emission, on.emission);
  EXPECT_EQ(off.sampleCount, on.sampleCount);
  EXPECT_EQ(off.surfaceAlbedo, on.surfaceAlbedo);
  EXPECT_EQ(off.albedo, off.surfaceAlbedo);
  EXPECT_EQ(off.normal, off.surfaceNormal);
  EXPECT_EQ(off.depth, off.surfaceDepth);
  size_t glowPixels = 0;
  for (size_t i = 0; i < on.albedo.size(); i += 3) glowPixels += on.albedo[i] < 0.5f * on.surfaceAlbedo[i];
  EXPECT_GT(glowPixels, 0u) << "the strand is not in view";
}

// The query log the ray-replay benchmark records a pass with sees every ray the pass counts,
// closest-hit and any-hit shadow rays both (opaque shadows, so shadow rays are any-hit queries),
// the glow's bound queries of every ray that collects the glow (after that ray's own closest-hit
// query and along the same ray: the line integral, and for camera rays the feature buffers'
// level-set trace), and nothing once it is unset.
TEST(RayCount, TheQueryLogRecordsEveryCountedRay) {
  Scene scene = materialsScene(16, 12);
  scene.discharge = testing::constantStrandSettings(0.03);
  scene.strands.push_back(ExplicitStrand{testing::straightCurve(Vec3(-1, 1.2, 0.2), Vec3(1, 0.9, -0.2))});
  const tbb::global_control oneThread(tbb::global_control::max_allowed_parallelism, 1);
  RendererOptions options = rendererOptions(scene.render);
  options.integrator.transmissiveShadows = false;
  const Renderer renderer(testing::buildGlowScene(scene).render, options);
  Film film(scene.render.width, scene.render.height);
  std::vector<LoggedQuery> log;
  logRayQueriesOfThisThread(&log);
  const PassResult r = renderer.renderPass(film, 2);
  logRayQueriesOfThisThread(nullptr);
  const auto count = [&](RayQuery kind) {
    return std::count_if(log.begin(), log.end(), [&](const LoggedQuery& q) { return q.kind == kind; });
  };
  const long glowQueries = count(RayQuery::GlowCrossings);
  EXPECT_EQ(static_cast<uint64_t>(log.size() - glowQueries), r.rays);
  EXPECT_GE(count(RayQuery::SurfaceClosestHit), static_cast<long>(r.samples));  // a camera ray each
  EXPECT_GT(count(RayQuery::SurfaceAnyHit), 0);
  EXPECT_GE(glowQueries, static_cast<long>(r.samples));  // every camera ray collects the glow
  const LoggedQuery* lastClosestHit = nullptr;
  for (size_t i = 0; i < log.size(); ++i) {
    if (log[i].kind == RayQuery::SurfaceClosestHit) lastClosestHit = &log[i];
    if (log[i].kind != RayQuery::GlowCrossings) continue;
    ASSERT_NE(lastClosestHit, nullptr) << "glow query " << i;
    ASSERT_EQ(log[i].ray.origin, lastClosestHit->ray.origin) << "glow query " << i;
    ASSERT_EQ(log[i].ray.direction, lastClosestHit->ray.direction) << "glow query " << i;
  }
  const size_t recorded = log.size();
  renderer.renderPass(film, 1);
  EXPECT_EQ(log.size(), recorded);
}

TEST(Cancellation, AChangedGenerationStopsThePassBetweenTiles) {
  const Scene scene = materialsScene(64, 64);
  RendererOptions options = rendererOptions(scene.render);
  options.tileSize = 8;
  const Renderer renderer(testing::build(scene), options);
  Film film(64, 64);
  std::atomic<uint64_t> generation{5};
  // Already stale: no tile runs.
  const PassResult stale = renderer.renderPass(film, 4, CancelToken{&generation, 4});
  EXPECT_FALSE(stale.completed);
  EXPECT_EQ(stale.samples, 0u);
  EXPECT_EQ(film.totalSamples(), 0u);
  // Current: the whole pass runs.
  const PassResult current = renderer.renderPass(film, 1, CancelToken{&generation, 5});
  EXPECT_TRUE(current.completed);
  EXPECT_EQ(film.totalSamples(), 64u * 64u);
}

// A pass stopped part-way and finished by renderPassTo gives the film an uninterrupted pass
// gives, bit for bit: the live session finishes a pass an edit interrupted when the edit does not
// change the render (a rename, the exposure) instead of throwing its tiles away.
TEST(Cancellation, APassStoppedPartWayIsFinishedBitForBit) {
  const Scene scene = materialsScene(64, 64);
  RendererOptions options = rendererOptions(scene.render);
  options.tileSize = 8;
  const Renderer renderer(testing::build(scene), options);
  Film reference(64, 64), film(64, 64);
  renderer.renderPassTo(reference, 1);
  renderer.renderPassTo(reference, 3);
  renderer.renderPassTo(film, 1);
  // Stop the second pass soon after it starts (wherever that falls, the property holds).
  std::atomic<uint64_t> generation{1};
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    generation = 2;
  });
  const PassResult partial = renderer.renderPassTo(film, 3, CancelToken{&generation, 1});
  stopper.join();
  const uint64_t before = film.totalSamples();
  std::printf("[ cancel ] %llu of %u samples before the stop\n", static_cast<unsigned long long>(before - 64u * 64u),
              2u * 64u * 64u);
  const PassResult rest = renderer.renderPassTo(film, 3);
  EXPECT_TRUE(rest.completed);
  EXPECT_EQ(rest.samples + before, 3u * 64u * 64u) << "the finished tiles were not rendered again";
  if (!partial.completed) {
    EXPECT_GT(rest.samples, 0u);
  }
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      ASSERT_EQ(film.sampleCount(x, y), 3u);
      ASSERT_EQ(film.mean(x, y), reference.mean(x, y)) << x << ", " << y;
    }
}

// RMSE of a film's luminance against a reference film's, with the reference's own Monte Carlo
// error (its variance of the mean) taken out so that it does not flatten the curve at large N.
double rmse(const Film& film, const Film& reference) {
  double sum = 0.0;
  for (int y = 0; y < film.height(); ++y)
    for (int x = 0; x < film.width(); ++x)
      sum += sqr(luminance(film.mean(x, y)) - luminance(reference.mean(x, y))) - reference.varianceOfMean(x, y);
  return std::sqrt(std::max(sum, 0.0) / (film.width() * film.height()));
}

// Least-squares slope of log(rmse) against log(N).
double logLogSlope(const std::vector<double>& n, const std::vector<double>& e) {
  double mx = 0, my = 0;
  for (size_t i = 0; i < n.size(); ++i) {
    mx += std::log(n[i]);
    my += std::log(e[i]);
  }
  mx /= n.size();
  my /= n.size();
  double sxy = 0, sxx = 0;
  for (size_t i = 0; i < n.size(); ++i) {
    sxy += (std::log(n[i]) - mx) * (std::log(e[i]) - my);
    sxx += sqr(std::log(n[i]) - mx);
  }
  return sxy / sxx;
}

struct ConvergenceCurve {
  double slope = 0.0;     // fitted log-log slope of RMSE against N, averaged over seeds
  double finalRmse = 0.0; // at the largest N, averaged over seeds
};

ConvergenceCurve convergence(const Scene& scene, const Film& reference, SamplerKind sampler) {
  const auto renderScene = testing::build(scene);
  ConvergenceCurve curve;
  const uint64_t seeds[] = {1, 2, 3};
  for (uint64_t seed : seeds) {
    RendererOptions options = rendererOptions(scene.render);
    options.seed = seed;
    options.sampler = sampler;
    const Renderer renderer(renderScene, options);
    Film film(reference.width(), reference.height());
    std::vector<double> counts, errors;
    int done = 0;
    for (int n : {4, 8, 16, 32, 64, 128, 256}) {
      renderer.renderPass(film, n - done);
      done = n;
      counts.push_back(n);
      errors.push_back(rmse(film, reference));
    }
    curve.slope += logLogSlope(counts, errors) / 3.0;
    curve.finalRmse += errors.back() / 3.0;
  }
  return curve;
}

TEST(Convergence, RmseFallsAsTheInverseSquareRootOfTheSampleCount) {
  // Against a 2048 spp reference of another seed, slopes averaged over three seeds (one seed's
  // curve wobbles). With independent random numbers the error is plain Monte Carlo's, N^-1/2.
  // The renderer's Owen-scrambled Sobol points do at least as well and end lower: the low-
  // dimensional parts of the integrand (camera jitter, direct light) converge faster.
  const Scene scene = materialsScene(24, 18);
  RendererOptions referenceOptions = rendererOptions(scene.render);
  referenceOptions.seed = 12345;
  const Film reference = render(scene, 2048, referenceOptions);
  const ConvergenceCurve independent = convergence(scene, reference, SamplerKind::Independent);
  const ConvergenceCurve sobol = convergence(scene, reference, SamplerKind::Sobol);
  std::printf("RMSE log-log slope: independent %.3f, Sobol %.3f; RMSE at 256 spp: %.5f vs %.5f\n",
              independent.slope, sobol.slope, independent.finalRmse, sobol.finalRmse);
  EXPECT_NEAR(independent.slope, -0.5, 0.1);
  EXPECT_LT(sobol.slope, -0.4);
  EXPECT_LT(sobol.finalRmse, independent.finalRmse);
}

TEST(Film, RejectsNonFiniteSamplesAndCountsThem) {
  Film film(2, 1);
  PixelSample bad;
  bad.radiance = Rgb(std::nan(""), 1.0, 1.0);
  film.addSample(0, 0, bad);
  bad.radiance = Rgb(INFINITY, 0.0, 0.0);
  film.addSample(0, 0, bad);
  PixelSample good;
  good.radiance = Rgb(2.0, 4.0, 6.0);
  film.addSample(0, 0, good);
  EXPECT_EQ(film.rejectedSamples(), 2u);
  EXPECT_EQ(film.sampleCount(0, 0), 3u);
  EXPECT_EQ(film.mean(0, 0), Rgb(2.0 / 3.0, 4.0 / 3.0, 2.0));
  const FilmBuffers b = film.resolve();
  for (float v : b.beauty) EXPECT_TRUE(std::isfinite(v));
  EXPECT_TRUE(std::isinf(b.depth[0]));
}

TEST(Film, VarianceIsTheVarianceOfTheMean) {
  Film film(1, 1);
  const double values[] = {1.0, 2.0, 4.0, 7.0};
  for (double v : values) {
    PixelSample s;
    s.radiance = Rgb(v);  // luminance v
    film.addSample(0, 0, s);
  }
  // Sample variance of {1, 2, 4, 7} is 7, over N = 4.
  EXPECT_NEAR(film.varianceOfMean(0, 0), 7.0 / 4.0, 1e-12);
}

}  // namespace
}  // namespace glow
