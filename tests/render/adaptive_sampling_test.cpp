// Adaptive sampling (render/adaptive_sampling.h): the estimate is unbiased although each pixel's
// count depends on its pilot, its variance is what the film reports, the counts follow the noise
// in whole nets, a smooth pixel keeps its net's accuracy, and an adaptive render is the same bit
// for bit on any thread count and after a cancelled pass is finished.
#include "render/adaptive_sampling.h"

#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <thread>

#include "core/error.h"
#include "core/rng.h"
#include "glow_scenes.h"
#include "pipeline/final_render.h"

namespace glow {
namespace {

// An adaptive render of a synthetic film: pixel i's samples drawn by draw(i, rng), the pilot's and
// the main sequence's from generators seeded apart per (trial, pixel), as the renderer's scrambles
// are; the plan for `mainAverage` reached through `fractions`. Returns, per pixel, the film's
// estimate and the plain mean of all its samples (what pooling them by count gives).
template <class Draw>
void runSyntheticPlan(Film& film, uint32_t pilot, uint32_t mainAverage, const std::vector<double>& fractions,
                      uint64_t trial, Draw draw, std::vector<double>& estimate, std::vector<double>& pooled,
                      bool* countsVaried = nullptr) {
  const int w = film.width(), h = film.height();
  film.clear();
  std::vector<double> sum(static_cast<size_t>(w) * h, 0.0);
  std::vector<Pcg32> mainRng;
  auto add = [&](int x, int y, Pcg32& rng, bool toPilot) {
    PixelSample sample;
    sample.radiance = Rgb(draw(static_cast<size_t>(y) * w + x, rng));
    toPilot ? film.addPilotSample(x, y, sample) : film.addSample(x, y, sample);
    sum[static_cast<size_t>(y) * w + x] += sample.radiance.x;
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      Pcg32 rng(hashKey(trial, i, 0));
      for (uint32_t s = 0; s < pilot; ++s) add(x, y, rng, true);
      mainRng.emplace_back(hashKey(trial, i, 1));
    }
  const SamplePlan plan = planSamples(film, mainAverage);
  if (countsVaried)
    *countsVaried = std::any_of(plan.samples.begin(), plan.samples.end(), [&](uint32_t n) { return n != plan.samples[0]; });
  for (double f : fractions)
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const size_t i = plan.index(x, y);
        while (film.mainSamples(x, y) < plan.samplesAt(i, f)) add(x, y, mainRng[i], false);
        film.setPilotWeight(x, y, plan.pilotWeight(i, f));
      }
  estimate.resize(sum.size());
  pooled.resize(sum.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      estimate[i] = luminance(film.mean(x, y));
      pooled[i] = sum[i] / film.sampleCount(x, y);
    }
}

// The blend by hand: a pilot {1, 3} of weight 1/4 and main samples {4, 6, 8, 10} give
// 2 / 4 + 3 * 7 / 4, of variance (1/4)^2 s_P^2 / 2 + (3/4)^2 s_M^2 / 4; unweighted, the pooled mean.
TEST(AdaptiveSampling, APixelBlendsItsPilotAndMainMeansByThePilotsWeight) {
  Film film(1, 1);
  for (double v : {1.0, 3.0}) {
    PixelSample sample;
    sample.radiance = Rgb(v);
    film.addPilotSample(0, 0, sample);
  }
  for (double v : {4.0, 6.0, 8.0, 10.0}) {
    PixelSample sample;
    sample.radiance = Rgb(v);
    film.addSample(0, 0, sample);
  }
  EXPECT_NEAR(luminance(film.mean(0, 0)), 32.0 / 6.0, 1e-12);
  film.setPilotWeight(0, 0, 0.25);
  EXPECT_NEAR(luminance(film.mean(0, 0)), (2.0 + 3.0 * 7.0) / 4.0, 1e-12);
  const double pilotS2 = 2.0, mainS2 = 20.0 / 3.0;  // the two sequences' sample variances
  EXPECT_NEAR(film.varianceOfMean(0, 0), pilotS2 / 16.0 / 2.0 + mainS2 * 9.0 / 16.0 / 4.0, 1e-12);
  EXPECT_EQ(film.sampleCount(0, 0), 6u);
  EXPECT_THROW(film.setPilotWeight(0, 0, 1.5), GlowError);
}

// Rare bright paths, the case where a noise-driven allocation goes wrong (Cycles' far rows): pixel
// i finds a value v_i with probability p_i, so its true mean is p_i v_i. A pixel whose pilot has
// seen nothing looks noiseless and gets the fewest samples; one that has found a path the most.
// 12 x 12 pixels, so four of them set the pilot weights' scale.
TEST(AdaptiveSampling, TheEstimateIsUnbiasedWhereThePlanFollowsRarePaths) {
  constexpr int kW = 12, kH = 12;
  constexpr int kTrials = 4000;
  const std::vector<double> fractions = {0.25, 0.5, 1.0};  // reached in rounds, as a render does
  auto probability = [](size_t i) { return 0.01 + 0.004 * static_cast<double>(i % 7); };
  auto value = [](size_t i) { return 20.0 + 5.0 * static_cast<double>(i % 5); };
  auto draw = [&](size_t i, Pcg32& rng) { return rng.nextDouble() < probability(i) ? value(i) : 0.0; };

  Film film(kW, kH);
  std::vector<double> estimate, pooled;
  std::vector<double> sum(kW * kH, 0.0), sumSq(kW * kH, 0.0), pooledSum(kW * kH, 0.0);
  int varied = 0;
  for (int t = 0; t < kTrials; ++t) {
    bool countsVaried = false;
    runSyntheticPlan(film, 4, 12, fractions, static_cast<uint64_t>(t), draw, estimate, pooled, &countsVaried);
    varied += countsVaried;
    for (size_t i = 0; i < sum.size(); ++i) {
      sum[i] += estimate[i];
      sumSq[i] += estimate[i] * estimate[i];
      pooledSum[i] += pooled[i];
    }
  }
  // The image's mean over the trials against the truth, and each pixel's within 4.5 sigma
  // (144 pixels: a false alarm about once in 1000 runs; the seeds are fixed, so never here).
  double truthSum = 0.0, estimateSum = 0.0, pooledTotal = 0.0, varianceSum = 0.0;
  for (size_t i = 0; i < sum.size(); ++i) {
    const double truth = probability(i) * value(i);
    const double mean = sum[i] / kTrials;
    const double variance = std::max(0.0, sumSq[i] / kTrials - mean * mean) / kTrials;
    EXPECT_NEAR(mean, truth, 4.5 * std::sqrt(variance)) << "pixel " << i;
    truthSum += truth;
    estimateSum += mean;
    pooledTotal += pooledSum[i] / kTrials;
    varianceSum += variance;
  }
  const double sigma = std::sqrt(varianceSum);
  std::printf("[ adaptive ] image mean: truth %.5f, the blend %.5f (%.2f sigma), pooled by count %.5f (%.2f sigma)\n",
              truthSum / sum.size(), estimateSum / sum.size(), (estimateSum - truthSum) / sigma,
              pooledTotal / sum.size(), (pooledTotal - truthSum) / sigma);
  EXPECT_NEAR(estimateSum, truthSum, 4.0 * sigma);
  EXPECT_GT(varied, kTrials * 9 / 10) << "the plan must follow the rare paths, not be uniform";
}

// What the unbiasedness rests on: a pixel's pilot weight does not read its own pilot, though its
// count does. One pixel's pilot changed from quiet to wildly noisy: its count moves, its N^ stays
// to the bit (and so do the other pixels' N^ but its neighbours', which read it).
TEST(AdaptiveSampling, APixelsPilotWeightDoesNotReadItsOwnPilot) {
  constexpr int kW = 24, kH = 16;
  auto pilotFilm = [&](bool noisyPixel) {
    Film film(kW, kH);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        Pcg32 rng(hashKey(7, static_cast<uint64_t>(y) * kW + x));
        const bool noisy = noisyPixel && x == 11 && y == 5;
        for (int s = 0; s < 4; ++s) {
          PixelSample sample;
          sample.radiance = Rgb(noisy ? (s % 2 ? 40.0 : 0.0) : 1.0 + 0.3 * rng.nextDouble());
          film.addPilotSample(x, y, sample);
        }
      }
    return planSamples(film, 16);
  };
  const SamplePlan quiet = pilotFilm(false), noisy = pilotFilm(true);
  const size_t i = quiet.index(11, 5);
  std::printf("[ adaptive ] the changed pixel: count %u -> %u, N^ %.4f -> %.4f\n", quiet.samples[i], noisy.samples[i],
              quiet.neighbourSamples[i], noisy.neighbourSamples[i]);
  EXPECT_GT(noisy.samples[i], quiet.samples[i]);
  EXPECT_EQ(noisy.neighbourSamples[i], quiet.neighbourSamples[i]);
  int neighboursMoved = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const size_t j = quiet.index(x, y);
      const bool neighbour = std::abs(x - 11) <= 1 && std::abs(y - 5) <= 1 && j != i;
      if (neighbour) neighboursMoved += noisy.neighbourSamples[j] != quiet.neighbourSamples[j];
      else EXPECT_EQ(noisy.neighbourSamples[j], quiet.neighbourSamples[j]) << x << "," << y;
    }
  EXPECT_EQ(neighboursMoved, 8);
}

// The film's variance of its estimate against the spread of the estimate over independent
// trials, with counts that differ from pixel to pixel, at a fraction of the plan and at its end.
TEST(AdaptiveSampling, TheReportedVarianceIsTheEstimatesVariance) {
  constexpr int kW = 8, kH = 4, kTrials = 3000;
  // The left half exponential (relative noise 1), the right half uniform (1 / sqrt 3), each pixel
  // its own scale: the halves take different counts.
  auto draw = [](size_t i, Pcg32& rng) {
    const double u = rng.nextDouble();
    return (i % kW < kW / 2) ? -std::log(1.0 - u) * (1.0 + 0.2 * i) : 2.0 * u * (1.0 + 0.1 * i);
  };
  for (double fraction : {0.5, 1.0}) {
    Film film(kW, kH);
    std::vector<double> estimate, pooled;
    std::vector<double> sum(kW * kH, 0.0), sumSq(kW * kH, 0.0), reported(kW * kH, 0.0);
    for (int t = 0; t < kTrials; ++t) {
      runSyntheticPlan(film, 4, 16, {fraction}, 1000000u + t, draw, estimate, pooled);
      for (int y = 0; y < kH; ++y)
        for (int x = 0; x < kW; ++x) {
          const size_t i = static_cast<size_t>(y) * kW + x;
          sum[i] += estimate[i];
          sumSq[i] += estimate[i] * estimate[i];
          reported[i] += film.varianceOfMean(x, y);
        }
    }
    bool countsDiffer = false;
    const SamplePlan last = planSamples(film, 16);
    for (uint32_t n : last.samples) countsDiffer |= n != last.samples[0];
    EXPECT_TRUE(countsDiffer) << "the test needs pixels of different counts";
    for (size_t i = 0; i < sum.size(); ++i) {
      const double mean = sum[i] / kTrials;
      const double empirical = sumSq[i] / kTrials - mean * mean;
      // The sample variance of 3000 trials is within about 10% (heavier tails: a little more).
      EXPECT_NEAR(reported[i] / kTrials / empirical, 1.0, 0.15) << "pixel " << i << ", fraction " << fraction;
    }
  }
}

// A glowing strand over the materials scene: the strand's and the glass's pixels are the noisy ones.
testing::GlowTestScene strandScene(int width = 32, int height = 24) {
  Scene scene = testing::materialsScene(width, height);
  scene.discharge = testing::constantStrandSettings(0.03);
  scene.strands.push_back(ExplicitStrand{testing::straightCurve(Vec3(-1, 1.2, 0.2), Vec3(1, 0.9, -0.2))});
  return testing::buildGlowScene(scene);
}

// A vertical strand over a diffuse floor under a black sky, seen from the side (the race's scene,
// docs/performance.md): the strand's own pixels are the noisiest, the floor is lit by it alone.
testing::GlowTestScene columnScene(int width, int height) {
  Scene s;
  s.camera.position = Vec3(0, 0.75, 2.2);
  s.camera.target = Vec3(0, 0.55, 0);
  s.camera.fov_deg = 40.0;
  s.environment.color = Rgb(0.0);
  s.render.width = width;
  s.render.height = height;
  s.render.max_depth = 1;
  s.discharge = testing::constantStrandSettings(0.04);
  s.strands.push_back(ExplicitStrand{testing::straightCurve(Vec3(0, 0.15, 0), Vec3(0, 1.15, 0))});
  SceneMesh floor;
  floor.name = "floor";
  floor.source = ProceduralMesh{PlaneMesh{Vec2(8, 8), 0}};
  floor.material = DiffuseMaterial{Vec3(0.8)};
  s.meshes.push_back(floor);
  return testing::buildGlowScene(s);
}

// An adaptive film of the renderer: the pilot, the plan for `mainAverage`, its fractions.
void renderPlanned(const Renderer& renderer, Film& film, uint32_t pilot, uint32_t mainAverage,
                   const std::vector<double>& fractions) {
  renderer.renderPilotTo(film, pilot);
  const SamplePlan plan = planSamples(film, mainAverage);
  for (double f : fractions) renderer.renderPlanTo(film, plan, f);
}

TEST(AdaptiveSampling, NoisierPixelsTakeMoreSamplesInWholeNetsAndTheAverageIsTheBudget) {
  const auto g = strandScene();
  RendererOptions options = rendererOptions(g.scene.render);
  const Renderer renderer(g.render, options);
  Film film(32, 24);
  renderer.renderPilotTo(film, 4);
  const SamplePlan plan = planSamples(film, 8);
  // Counts ranked by the pixels' own noise as the plan measures it, sigma / sqrt(mu + eps) (no
  // neighbourhood): the noisiest tenth against the quietest.
  std::vector<std::pair<double, uint32_t>> byNoise;
  double total = 0.0;
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 32; ++x) {
      const double mu = luminance(film.pilotMean(x, y));
      const uint32_t n = plan.samples[plan.index(x, y)];
      byNoise.emplace_back(std::sqrt(film.pilotSampleVariance(x, y) / (mu + 1e-3)), n);
      total += n;
      ASSERT_TRUE(std::has_single_bit(n)) << "pixel " << x << "," << y << ": " << n << " samples, not a whole net";
    }
  std::sort(byNoise.begin(), byNoise.end());
  const size_t tenth = byNoise.size() / 10;
  double quiet = 0.0, noisy = 0.0;
  for (size_t i = 0; i < tenth; ++i) {
    quiet += byNoise[i].second;
    noisy += byNoise[byNoise.size() - 1 - i].second;
  }
  std::printf("[ adaptive ] counts: quietest tenth %.2f, noisiest tenth %.2f, average %.3f samples\n", quiet / tenth,
              noisy / tenth, total / byNoise.size());
  EXPECT_GT(noisy, 3.0 * quiet);
  EXPECT_LE(*std::max_element(plan.samples.begin(), plan.samples.end()), 128u);
  EXPECT_GE(*std::min_element(plan.samples.begin(), plan.samples.end()), 2u);
  // The counts are brought to the budget, as near as one pixel's step (at most 64) allows.
  EXPECT_LE(std::abs(total - 8.0 * byNoise.size()), 64.0);
}

// A thin glow on a black sky: one noisy pixel, every other pilot black. Even at 16a the noisy
// pixel leaves the budget short, so the floor rises, to the budget and not past it (doubling
// alone would give every pixel 64 of an average of 33).
TEST(AdaptiveSampling, AThinGlowOnABlackSkySpendsItsBudgetAndNoMore) {
  constexpr int kW = 32, kH = 32;
  Film film(kW, kH);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x)
      for (int s = 0; s < 4; ++s) {
        PixelSample sample;
        sample.radiance = Rgb(x == 20 && y == 9 && s % 2 ? 5.0 : 0.0);
        film.addPilotSample(x, y, sample);
      }
  for (uint32_t average : {33u, 60u, 100u}) {
    const SamplePlan plan = planSamples(film, average);
    uint64_t total = 0;
    for (uint32_t n : plan.samples) total += n;
    const double budget = static_cast<double>(average) * kW * kH;
    std::printf("[ adaptive ] average %u: %.4f of the budget\n", average, total / budget);
    EXPECT_LE(std::abs(total - budget), 8.0 * average) << average;  // one pixel doubling, at most
  }
}

bool sameEstimates(const Film& a, const Film& b) {
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      if (a.mean(x, y) != b.mean(x, y) || a.sampleCount(x, y) != b.sampleCount(x, y) ||
          a.varianceOfMean(x, y) != b.varianceOfMean(x, y))
        return false;
  return true;
}

TEST(AdaptiveSampling, ThePilotDrawsSamplesOfItsOwnAndTheMainSequenceIsTheUniformOne) {
  // What keeps the estimate unbiased is that the pilot, which chose the main sequence's count, is
  // independent of it: the pilot must draw from a scramble of its own. Its means against the main
  // sequence's first four (a uniform render's 4 spp), on the pixels that are noisy at all, against
  // a 256-spp uniform reference of another seed (whose own error, shared by both, adds a
  // correlation of about 4/256): reusing the main scramble would repeat the means exactly.
  const int w = 64, h = 48;
  const auto g = strandScene(w, h);
  const RendererOptions options = rendererOptions(g.scene.render);
  const Renderer renderer(g.render, options);
  RendererOptions referenceOptions = options;
  referenceOptions.seed = options.seed + 1;
  Film reference(w, h);
  Renderer(g.render, referenceOptions).renderPass(reference, 256);
  Film pilot(w, h), uniform(w, h);
  renderer.renderPilotTo(pilot, 4);
  renderer.renderPass(uniform, 4);
  int noisy = 0, repeated = 0;
  double c = 0.0, vp = 0.0, vu = 0.0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!(reference.sampleVariance(x, y) > 1e-6)) continue;
      ++noisy;
      const double truth = luminance(reference.mean(x, y)), sd = std::sqrt(reference.sampleVariance(x, y) / 4.0);
      const double mp = luminance(pilot.mean(x, y)), mu = luminance(uniform.mean(x, y));
      repeated += std::abs(mp - mu) <= 1e-12 * std::abs(truth);
      const double ep = (mp - truth) / sd, eu = (mu - truth) / sd;
      c += ep * eu;
      vp += ep * ep;
      vu += eu * eu;
    }
  const double r = c / std::sqrt(vp * vu);
  std::printf("[ adaptive ] %d noisy pixels: %d repeat the main sequence's mean; error correlation %.3f\n", noisy,
              repeated, r);
  ASSERT_GT(noisy, 1000);
  EXPECT_LT(repeated, noisy / 20);
  EXPECT_LT(std::abs(r), 3.0 / std::sqrt(noisy) + 4.0 / 256.0);

  // A plan of 4 everywhere draws the main sequence a uniform render draws, bit for bit.
  const SamplePlan four{w, h, 0, 4, std::vector<uint32_t>(static_cast<size_t>(w) * h, 4),
                        std::vector<double>(static_cast<size_t>(w) * h, 4.0)};
  Film planned(w, h);
  renderer.renderPlanTo(planned, four, 1.0);
  EXPECT_TRUE(sameEstimates(planned, uniform));
}

// The point of one main sequence per pixel: a strand's own pixels, seen across, have line
// integrals that are nearly noise-free, so their noise is where the pixel's footprint falls, which
// a Sobol net integrates fast. They take more than the average and must come out less noisy than
// a uniform render's at the same budget. Rounds each of a scramble of their own, weighted by plan,
// had left them at about twice uniform's RMSE at 16 spp (docs/renderer.md "Adaptive sampling").
TEST(AdaptiveSampling, AStrandsOwnPixelsAreLessNoisyThanAUniformRendersAtTheSameBudget) {
  const int w = 60, h = 34;
  const auto g = columnScene(w, h);
  RendererOptions options = rendererOptions(g.scene.render);
  RendererOptions referenceOptions = options;
  referenceOptions.seed = options.seed + 1;
  Film reference(w, h);
  Renderer(g.render, referenceOptions).renderPass(reference, 4096);
  const FilmBuffers ref = reference.resolve();
  double adaptiveSq = 0.0, uniformSq = 0.0, adaptiveCount = 0.0;
  int strandPixels = 0;
  constexpr int kSeeds = 4;
  for (uint64_t seed = 0; seed < kSeeds; ++seed) {
    options.seed = 100 + seed;
    const Renderer renderer(g.render, options);
    FinalRenderRequest request;
    request.spp = 16;
    const FinalRender adaptive = renderFinal(renderer, request);
    Film uniform(w, h);
    renderer.renderPass(uniform, 16);
    const FilmBuffers u = uniform.resolve();
    for (size_t i = 0; i < ref.sampleCount.size(); ++i) {
      if (!(ref.emission[3 * i] > 0.0f)) continue;  // the strand's own pixels
      strandPixels += seed == 0;
      adaptiveCount += adaptive.film.sampleCount[i];
      for (int c = 0; c < 3; ++c) {
        adaptiveSq += std::pow(adaptive.film.beauty[3 * i + c] - ref.beauty[3 * i + c], 2);
        uniformSq += std::pow(u.beauty[3 * i + c] - ref.beauty[3 * i + c], 2);
      }
    }
  }
  ASSERT_GT(strandPixels, 40);
  const double n = 3.0 * kSeeds * strandPixels;
  std::printf("[ adaptive ] %d strand pixels at 16 spp: RMSE adaptive %.3g (%.1f samples each), uniform %.3g\n",
              strandPixels, std::sqrt(adaptiveSq / n), adaptiveCount / strandPixels / kSeeds, std::sqrt(uniformSq / n));
  EXPECT_GT(adaptiveCount / strandPixels / kSeeds, 16.0);
  EXPECT_LT(adaptiveSq, uniformSq);
}

TEST(AdaptiveSampling, TheSameImageBitForBitOnOneAndTwoThreads) {
  const auto g = strandScene();
  RendererOptions options = rendererOptions(g.scene.render);
  options.tileSize = 8;
  auto renderOn = [&](int threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    const Renderer renderer(g.render, options);
    Film film(32, 24);
    renderPlanned(renderer, film, 4, 12, {0.25, 0.5, 1.0});
    return film;
  };
  EXPECT_TRUE(sameEstimates(renderOn(1), renderOn(2)));
}

TEST(AdaptiveSampling, ACancelledPassIsFinishedBitForBitWithItsPlan) {
  const Scene scene = testing::materialsScene(64, 64);
  RendererOptions options = rendererOptions(scene.render);
  options.tileSize = 8;
  const Renderer renderer(testing::build(scene), options);
  Film reference(64, 64), film(64, 64);
  renderPlanned(renderer, reference, 2, 8, {0.5, 1.0});
  renderer.renderPilotTo(film, 2);
  const SamplePlan plan = planSamples(film, 8);
  renderer.renderPlanTo(film, plan, 0.5);

  std::atomic<uint64_t> generation{1};
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    generation = 2;
  });
  const PassResult partial = renderer.renderPlanTo(film, plan, 1.0, CancelToken{&generation, 1});
  stopper.join();
  std::printf("[ cancel ] the pass was %s\n", partial.completed ? "done before the stop" : "cut part-way");
  const PassResult rest = renderer.renderPlanTo(film, plan, 1.0);
  EXPECT_TRUE(rest.completed);
  EXPECT_TRUE(sameEstimates(film, reference));
}

TEST(AdaptiveSampling, AFinalRendersRoundsGrowAndSpendTheBudgetExactly) {
  // 4, 4, 8, 16, 32, 64, 64, ...: every budget spent exactly, the first two rounds 4, each later
  // round twice the one before up to 64, only the last one cut.
  for (int64_t spp = 1; spp <= 700; ++spp) {
    std::vector<int64_t> rounds;
    for (int64_t done = 0; done < spp; done += rounds.back()) rounds.push_back(finalRoundSamples(spp, done));
    int64_t total = 0;
    for (size_t r = 0; r < rounds.size(); ++r) {
      total += rounds[r];
      const int64_t planned = r < 2 ? kFinalRoundSamples : std::min<int64_t>(kFinalRoundSamples << (r - 1), kFinalRoundSamplesMax);
      if (r + 1 < rounds.size()) ASSERT_EQ(rounds[r], planned) << spp << " spp, round " << r;
      else ASSERT_TRUE(rounds[r] >= 1 && rounds[r] <= planned) << spp << " spp, last round " << rounds[r];
    }
    ASSERT_EQ(total, spp);
  }
  EXPECT_EQ(finalRoundSamples(17, 16), 1);
  // The pilot: none below 8 spp (uniform), 2 below 16, then 4.
  EXPECT_EQ(adaptivePilotSamples(7), 0u);
  EXPECT_EQ(adaptivePilotSamples(8), 2u);
  EXPECT_EQ(adaptivePilotSamples(15), 2u);
  EXPECT_EQ(adaptivePilotSamples(16), 4u);
}

TEST(AdaptiveSampling, AFinalRenderAdaptsAndItsTilesSampleUniformly) {
  const auto g = strandScene();
  RendererOptions options = rendererOptions(g.scene.render);
  ASSERT_TRUE(options.adaptive) << "render.adaptive defaults to true";
  const Renderer renderer(g.render, options);
  FinalRenderRequest request;
  request.spp = 10;  // a pilot of 2, a sample a pass, then 8 on average in rounds of 4 and 4
  std::vector<int64_t> passes;
  request.progress = [&](const FinalRenderProgress& p) { passes.push_back(p.spp); };
  const FinalRender whole = renderFinal(renderer, request);
  EXPECT_EQ(whole.spp, 10);
  EXPECT_EQ(passes, (std::vector<int64_t>{1, 2, 6, 10}));
  request.progress = nullptr;
  const auto [lo, hi] = std::minmax_element(whole.film.sampleCount.begin(), whole.film.sampleCount.end());
  EXPECT_LT(*lo, 10u);
  EXPECT_GT(*hi, 10u);
  double total = 0.0;
  for (uint32_t n : whole.film.sampleCount) {
    ASSERT_TRUE(std::has_single_bit(n - 2)) << n << " samples: the pilot's 2 and a whole net";
    total += n;
  }
  EXPECT_LE(std::abs(total - 10.0 * whole.film.sampleCount.size()), 64.0);
  request.region = PixelBounds{0, 0, 32, 12};
  const FinalRender tile = renderFinal(renderer, request);
  for (uint32_t n : tile.film.sampleCount) ASSERT_EQ(n, 10u);
}

}  // namespace
}  // namespace glow
