// Adaptive sampling (render/adaptive_sampling.h): the round estimator is unbiased although each
// round's counts depend on the earlier samples, its variance is what the film reports, the shares
// follow the noise, and an adaptive render is the same bit for bit on any thread count and after a
// cancelled round is finished.
#include "render/adaptive_sampling.h"

#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <atomic>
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

// Runs `rounds` adaptive rounds on a synthetic film: pixel i's samples are drawn by draw(i, rng),
// freshly seeded per (trial, pixel, round) as the renderer's per-round scramble is. Returns, per
// pixel, the film's estimate and the plain mean of the same samples (what weighting by count gives).
template <class Draw>
void runSyntheticRounds(Film& film, const std::vector<uint32_t>& averages, uint64_t trial, Draw draw,
                        std::vector<double>& estimate, std::vector<double>& plainMean) {
  const int w = film.width(), h = film.height();
  film.clear();
  std::vector<double> sum(static_cast<size_t>(w) * h, 0.0);
  std::vector<uint32_t> count(sum.size(), 0);
  for (size_t r = 0; r < averages.size(); ++r) {
    const SampleRound plan = planSampleRound(film, averages[r]);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const size_t i = static_cast<size_t>(y) * w + x;
        Pcg32 rng(hashKey(trial, i, r));
        RoundSums sums;
        for (uint32_t s = 0; s < plan.samplesAt(x, y, w); ++s) {
          PixelSample sample;
          sample.radiance = Rgb(draw(i, rng));
          film.addSample(x, y, sample, &sums);
          sum[i] += sample.radiance.x;
          ++count[i];
        }
        film.closeRound(x, y, sums, averages[r]);
      }
  }
  estimate.resize(sum.size());
  plainMean.resize(sum.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      estimate[i] = luminance(film.mean(x, y));
      plainMean[i] = sum[i] / count[i];
    }
}

// The weighted round estimator by hand: rounds of weights 1 and 3 with two and four samples give
// (m0 + 3 m1) / 4 and the variance s^2 (1/2 + 9/4) / 16 (s^2 the pixel's per-sample variance).
TEST(AdaptiveSampling, RoundsWeighTheirPlannedSizes) {
  Film film(1, 1);
  const std::vector<std::vector<double>> rounds = {{1.0, 3.0}, {4.0, 6.0, 8.0, 10.0}};
  const double weights[] = {1.0, 3.0};
  std::vector<double> all;
  for (size_t r = 0; r < rounds.size(); ++r) {
    RoundSums sums;
    for (double v : rounds[r]) {
      PixelSample sample;
      sample.radiance = Rgb(v);
      film.addSample(0, 0, sample, &sums);
      all.push_back(v);
    }
    film.closeRound(0, 0, sums, weights[r]);
  }
  EXPECT_NEAR(luminance(film.mean(0, 0)), (2.0 + 3.0 * 7.0) / 4.0, 1e-12);
  double mean = 0.0, ss = 0.0;
  for (double v : all) mean += v / all.size();
  for (double v : all) ss += (v - mean) * (v - mean);
  const double s2 = ss / (all.size() - 1.0);
  EXPECT_NEAR(film.varianceOfMean(0, 0), s2 * (1.0 / 2.0 + 9.0 / 4.0) / 16.0, 1e-9 * s2);
  RoundSums none;
  EXPECT_THROW(film.closeRound(0, 0, none, 1.0), GlowError);
}

// Rare bright paths, the case where a noise-driven allocation goes wrong (Cycles' far rows): pixel
// i finds a value v_i with probability p_i, so its true mean is p_i v_i. A pixel that has seen
// nothing looks noiseless and gets the fewest samples; one that has found a path gets the most.
TEST(AdaptiveSampling, TheRoundEstimatorIsUnbiasedWhereTheAllocationFollowsRarePaths) {
  constexpr int kW = 6, kH = 6;
  constexpr int kTrials = 6000;
  const std::vector<uint32_t> rounds = {4, 4, 8, 16};  // growing, as a final render's (finalRoundSamples)
  auto probability = [](size_t i) { return 0.01 + 0.004 * static_cast<double>(i % 7); };
  auto value = [](size_t i) { return 20.0 + 5.0 * static_cast<double>(i % 5); };
  auto draw = [&](size_t i, Pcg32& rng) { return rng.nextDouble() < probability(i) ? value(i) : 0.0; };

  Film film(kW, kH);
  std::vector<double> estimate, plain;
  std::vector<double> sum(kW * kH, 0.0), sumSq(kW * kH, 0.0), plainSum(kW * kH, 0.0);
  for (int t = 0; t < kTrials; ++t) {
    runSyntheticRounds(film, rounds, static_cast<uint64_t>(t), draw, estimate, plain);
    for (size_t i = 0; i < sum.size(); ++i) {
      sum[i] += estimate[i];
      sumSq[i] += estimate[i] * estimate[i];
      plainSum[i] += plain[i];
    }
  }
  // The image's mean over the trials against the truth, and each pixel's within 4.5 sigma
  // (36 pixels: a false alarm about once in 4000 runs; the seeds are fixed, so never here).
  double truthSum = 0.0, estimateSum = 0.0, plainTotal = 0.0, varianceSum = 0.0;
  for (size_t i = 0; i < sum.size(); ++i) {
    const double truth = probability(i) * value(i);
    const double mean = sum[i] / kTrials;
    const double variance = std::max(0.0, sumSq[i] / kTrials - mean * mean) / kTrials;
    EXPECT_NEAR(mean, truth, 4.5 * std::sqrt(variance)) << "pixel " << i;
    truthSum += truth;
    estimateSum += mean;
    plainTotal += plainSum[i] / kTrials;
    varianceSum += variance;
  }
  const double sigma = std::sqrt(varianceSum);
  std::printf("[ adaptive ] image mean: truth %.5f, rounds' means %.5f (%.2f sigma), plain mean %.5f (%.2f sigma)\n",
              truthSum / sum.size(), estimateSum / sum.size(), (estimateSum - truthSum) / sigma,
              plainTotal / sum.size(), (plainTotal - truthSum) / sigma);
  EXPECT_NEAR(estimateSum, truthSum, 4.0 * sigma);
}

// Var(sum_r w_r m_r / W) = s^2 sum_r (w_r^2 / n_r) / W^2: the film's variance of its estimate
// against the spread of the estimate over independent trials, with shares that differ from pixel
// to pixel and rounds of different weights.
TEST(AdaptiveSampling, TheReportedVarianceIsTheEstimatesVariance) {
  constexpr int kW = 8, kH = 4, kTrials = 3000;
  const std::vector<uint32_t> rounds = {4, 4, 8, 16, 4};
  // The left half exponential (relative noise 1), the right half uniform (1 / sqrt 3), each pixel
  // its own scale: the halves take different shares.
  auto draw = [](size_t i, Pcg32& rng) {
    const double u = rng.nextDouble();
    return (i % kW < kW / 2) ? -std::log(1.0 - u) * (1.0 + 0.2 * i) : 2.0 * u * (1.0 + 0.1 * i);
  };
  Film film(kW, kH);
  std::vector<double> estimate, plain;
  std::vector<double> sum(kW * kH, 0.0), sumSq(kW * kH, 0.0), reported(kW * kH, 0.0);
  for (int t = 0; t < kTrials; ++t) {
    runSyntheticRounds(film, rounds, 1000000u + t, draw, estimate, plain);
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        const size_t i = static_cast<size_t>(y) * kW + x;
        sum[i] += estimate[i];
        sumSq[i] += estimate[i] * estimate[i];
        reported[i] += film.varianceOfMean(x, y);
      }
  }
  bool sharesDiffer = false;
  const SampleRound last = planSampleRound(film, 4);
  for (uint32_t n : last.samples) sharesDiffer |= n != last.samples[0];
  EXPECT_TRUE(sharesDiffer) << "the test needs pixels of different shares";
  for (size_t i = 0; i < sum.size(); ++i) {
    const double mean = sum[i] / kTrials;
    const double empirical = sumSq[i] / kTrials - mean * mean;
    // The sample variance of 3000 trials is within about 10% (heavier tails: a little more).
    EXPECT_NEAR(reported[i] / kTrials / empirical, 1.0, 0.15) << "pixel " << i;
  }
}

// A glowing strand over the materials scene: the strand's and the glass's pixels are the noisy ones.
testing::GlowTestScene strandScene(int width = 32, int height = 24) {
  Scene scene = testing::materialsScene(width, height);
  scene.discharge = testing::constantStrandSettings(0.03);
  scene.strands.push_back(ExplicitStrand{testing::straightCurve(Vec3(-1, 1.2, 0.2), Vec3(1, 0.9, -0.2))});
  return testing::buildGlowScene(scene);
}

TEST(AdaptiveSampling, NoisierPixelsTakeMoreSamplesAndTheAverageIsTheBudget) {
  const auto g = strandScene();
  RendererOptions options = rendererOptions(g.scene.render);
  const Renderer renderer(g.render, options);
  Film film(32, 24);
  for (int r = 0; r < 4; ++r) renderer.renderRound(film, planSampleRound(film, 8));
  const SampleRound next = planSampleRound(film, 8);
  // Shares ranked by the pixels' own noise as the shares measure it, sigma / sqrt(mu + eps) (no
  // neighbourhood): the noisiest tenth against the quietest.
  std::vector<std::pair<double, uint32_t>> byNoise;
  double total = 0.0;
  for (int y = 0; y < 24; ++y)
    for (int x = 0; x < 32; ++x) {
      const double mu = luminance(film.mean(x, y));
      byNoise.emplace_back(std::sqrt(film.sampleVariance(x, y) / (mu + 1e-3)), next.samplesAt(x, y, 32));
      total += next.samplesAt(x, y, 32);
    }
  std::sort(byNoise.begin(), byNoise.end());
  const size_t tenth = byNoise.size() / 10;
  double quiet = 0.0, noisy = 0.0;
  for (size_t i = 0; i < tenth; ++i) {
    quiet += byNoise[i].second;
    noisy += byNoise[byNoise.size() - 1 - i].second;
  }
  std::printf("[ adaptive ] shares: quietest tenth %.2f, noisiest tenth %.2f, average %.2f samples\n", quiet / tenth,
              noisy / tenth, total / byNoise.size());
  EXPECT_GT(noisy, 3.0 * quiet);
  EXPECT_LE(*std::max_element(next.samples.begin(), next.samples.end()), 128u);
  EXPECT_GE(*std::min_element(next.samples.begin(), next.samples.end()), 2u);
  // The shares are brought to the budget, as near as whole samples allow.
  EXPECT_NEAR(total / byNoise.size(), 8.0, 0.05);
}

bool sameEstimates(const Film& a, const Film& b) {
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      if (a.mean(x, y) != b.mean(x, y) || a.sampleCount(x, y) != b.sampleCount(x, y) ||
          a.varianceOfMean(x, y) != b.varianceOfMean(x, y))
        return false;
  return true;
}

TEST(AdaptiveSampling, EachRoundOfTheRendererDrawsSamplesOfItsOwn) {
  // What keeps a round's mean unbiased is that its samples are independent of the earlier rounds'
  // (render/film.h), which chose its counts: each round r > 0 of Renderer::renderRound must draw
  // from a scramble of its own. Rounds 1 and 2 are given the first round's plan (4 samples
  // everywhere): reusing round 0's scramble would repeat its means exactly, and continuing its
  // sequence (samples 4..7) would balance them, a negative correlation of the rounds' errors. Both
  // are measured on the pixels that are noisy at all, against a 256-spp uniform reference of
  // another seed (whose own error, shared by the rounds, adds a correlation of 4/256).
  const int w = 64, h = 48;
  const auto g = strandScene(w, h);
  const RendererOptions options = rendererOptions(g.scene.render);
  const Renderer renderer(g.render, options);
  RendererOptions referenceOptions = options;
  referenceOptions.seed = options.seed + 1;
  Film reference(w, h);
  Renderer(g.render, referenceOptions).renderPass(reference, 256);
  Film film(w, h);
  std::vector<std::vector<double>> roundMeans;
  for (uint32_t r = 0; r < 3; ++r) {
    SampleRound plan{r, 4, std::vector<uint32_t>(static_cast<size_t>(w) * h, 4)};
    std::vector<double> sumBefore(plan.samples.size());
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) sumBefore[static_cast<size_t>(y) * w + x] = luminance(film.mean(x, y)) * r;
    renderer.renderRound(film, plan);
    std::vector<double> m(plan.samples.size());
    // The film's estimate is the mean of its rounds' means: round r's mean is what it added.
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const size_t i = static_cast<size_t>(y) * w + x;
        m[i] = luminance(film.mean(x, y)) * (r + 1) - sumBefore[i];
      }
    roundMeans.push_back(std::move(m));
  }
  int noisy = 0, repeated = 0;
  double c01 = 0.0, c12 = 0.0, v0 = 0.0, v1 = 0.0, v2 = 0.0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      if (!(reference.sampleVariance(x, y) > 1e-6)) continue;
      ++noisy;
      const double truth = luminance(reference.mean(x, y)), sd = std::sqrt(reference.sampleVariance(x, y) / 4.0);
      const double e0 = (roundMeans[0][i] - truth) / sd, e1 = (roundMeans[1][i] - truth) / sd,
                   e2 = (roundMeans[2][i] - truth) / sd;
      repeated += std::abs(roundMeans[1][i] - roundMeans[0][i]) <= 1e-12 * std::abs(truth) ||
                  std::abs(roundMeans[2][i] - roundMeans[1][i]) <= 1e-12 * std::abs(truth);
      c01 += e0 * e1;
      c12 += e1 * e2;
      v0 += e0 * e0;
      v1 += e1 * e1;
      v2 += e2 * e2;
    }
  const double r01 = c01 / std::sqrt(v0 * v1), r12 = c12 / std::sqrt(v1 * v2);
  std::printf("[ adaptive ] %d noisy pixels: %d repeat a round's mean; error correlation of rounds 0 and 1 %.3f, "
              "1 and 2 %.3f\n", noisy, repeated, r01, r12);
  ASSERT_GT(noisy, 1000);
  EXPECT_LT(repeated, noisy / 20);
  // Independent rounds: correlations within about 3 standard errors (1 / sqrt(noisy)) of zero.
  EXPECT_LT(std::abs(r01), 3.0 / std::sqrt(noisy));
  EXPECT_LT(std::abs(r12), 3.0 / std::sqrt(noisy));
}

TEST(AdaptiveSampling, TheSameImageBitForBitOnOneAndTwoThreads) {
  const auto g = strandScene();
  RendererOptions options = rendererOptions(g.scene.render);
  options.tileSize = 8;
  auto renderOn = [&](int threads) {
    const tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    const Renderer renderer(g.render, options);
    Film film(32, 24);
    for (int r = 0; r < 3; ++r) renderer.renderRound(film, planSampleRound(film, 4));
    return film;
  };
  EXPECT_TRUE(sameEstimates(renderOn(1), renderOn(2)));
}

TEST(AdaptiveSampling, ACancelledRoundIsFinishedBitForBitWithItsPlan) {
  const Scene scene = testing::materialsScene(64, 64);
  RendererOptions options = rendererOptions(scene.render);
  options.tileSize = 8;
  const Renderer renderer(testing::build(scene), options);
  Film reference(64, 64), film(64, 64);
  for (Film* f : {&reference, &film}) renderer.renderRound(*f, planSampleRound(*f, 2));
  renderer.renderRound(reference, planSampleRound(reference, 2));

  const SampleRound plan = planSampleRound(film, 2);
  std::atomic<uint64_t> generation{1};
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    generation = 2;
  });
  const PassResult partial = renderer.renderRound(film, plan, CancelToken{&generation, 1});
  stopper.join();
  std::printf("[ cancel ] the round was %s\n", partial.completed ? "done before the stop" : "cut part-way");
  // The film has rounds 1 and 2 mixed now; planning again would read the part-done round, so the
  // plan is what finishes it.
  const PassResult rest = renderer.renderRound(film, plan);
  EXPECT_TRUE(rest.completed);
  EXPECT_TRUE(sameEstimates(film, reference));
}

TEST(AdaptiveSampling, AFinalRendersRoundsGrowAndSpendTheBudgetExactly) {
  // 4, 4, 8, 16, 32, 64, 64, ...: every budget spent exactly, the first two rounds 4 (up to 4 spp
  // a final render is the uniform one), each later round twice the one before up to 64, only the
  // last one cut.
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
}

TEST(AdaptiveSampling, AFinalRenderAdaptsAndItsTilesSampleUniformly) {
  const auto g = strandScene();
  RendererOptions options = rendererOptions(g.scene.render);
  ASSERT_TRUE(options.adaptive) << "render.adaptive defaults to true";
  const Renderer renderer(g.render, options);
  FinalRenderRequest request;
  request.spp = 10;  // rounds of 4, 4 and 2 (finalRoundSamples)
  const FinalRender whole = renderFinal(renderer, request);
  EXPECT_EQ(whole.spp, 10);
  const auto [lo, hi] = std::minmax_element(whole.film.sampleCount.begin(), whole.film.sampleCount.end());
  EXPECT_LT(*lo, 10u);
  EXPECT_GT(*hi, 10u);
  request.region = PixelBounds{0, 0, 32, 12};
  const FinalRender tile = renderFinal(renderer, request);
  for (uint32_t n : tile.film.sampleCount) ASSERT_EQ(n, 10u);
}

}  // namespace
}  // namespace glow
