// Next-event estimation of the glow toward a receiver (render/irradiance_arc_density.h,
// render/glow_emission.h): the arc-length density against its own samples by chi-square and
// against its normalisation, the emission sampler's pdf against what it samples, and what it is
// for: a floor point beside a column, whose irradiance by light sampling is nearly noise-free per
// sample where drawing by power alone is not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/rng.h"
#include "discharge/glow_field.h"
#include "render/glow_emission.h"
#include "render/irradiance_arc_density.h"
#include "support/chi_square.h"
#include "glow_scenes.h"

namespace glow {
namespace {

// A column of constant coefficients (glow_scenes.h) of width 0.04, or, tipped, one whose field
// falls off from a tip, so its power per unit length changes along it, and whose channel widens.
DischargeSettings columnSettings(FieldProfile field) {
  DischargeSettings s = testing::constantStrandSettings(0.04);
  if (field == FieldProfile::Tip) {
    s.field = FieldProfile::Tip;
    s.falloffLength = 0.5;
    s.eta = 1.0;
    s.diffusion = 1e-2;
    s.driftSpeed = 1e5;
  }
  return s;
}

GlowField fieldOf(const CubicBezier& curve, const DischargeSettings& settings) {
  return GlowField(std::vector<GlowStrandInput>{{curve, settings}});
}

CubicBezier bentStrand() { return {{Vec3(0, 0, 0), Vec3(0.5, 0, 0.3), Vec3(-0.3, 0.4, 0.7), Vec3(0.2, 0.1, 1.0)}}; }
CubicBezier column() { return {{Vec3(0, 0, 0.15), Vec3(0, 0, 0.15 + 1.0 / 3), Vec3(0, 0, 0.15 + 2.0 / 3), Vec3(0, 0, 1.15)}}; }

TEST(IrradianceArcDensity, ItsSamplesFollowItsDensityWhichIntegratesToOne) {
  // A bent, widening strand seen from points beside it, below it with a normal that leaves part
  // of it behind, and inside its glow at the root: the density integrates to 1 over s (midpoint
  // rule), and 200000 samples in 40 bins of s match its integral over each bin (Simpson).
  const GlowField field = fieldOf(bentStrand(), columnSettings(FieldProfile::Tip));
  const GlowStrand& g = field.strand(0);
  const double length = g.curve.length();
  const Receiver receivers[] = {
      {Vec3(0.4, -0.2, 0.5), glm::normalize(Vec3(-1, 0.5, 0))},
      {Vec3(0.0, 0.0, -0.3), glm::normalize(Vec3(0.3, 0.0, 1.0))},
      {Vec3(0.1, 0.2, 0.6), glm::normalize(Vec3(0, 1, 0.2))},  // the strand partly behind it
      {Vec3(0.005, 0.0, 0.0), Vec3(0, 0, 1)},                  // in the glow, at the root
  };
  for (const Receiver& receiver : receivers) {
    SCOPED_TRACE(::testing::Message() << "receiver at " << receiver.position.x << ", " << receiver.position.y << ", "
                                    << receiver.position.z);
    const IrradianceArcDensity density(g, receiver);
    ASSERT_TRUE(density.usable());
    double integral = 0.0;
    const int m = 200000;
    for (int i = 0; i < m; ++i) integral += density.pdf(length * (i + 0.5) / m) * length / m;
    EXPECT_NEAR(integral, 1.0, 2e-3);
    const int bins = 40, n = 200000;
    std::vector<double> observed(bins, 0.0), expected(bins, 0.0);
    Pcg32 rng(11);
    for (int i = 0; i < n; ++i) {
      const ArcLengthSample a = density.sample(rng.nextDouble());
      ASSERT_GE(a.s, 0.0);
      ASSERT_LE(a.s, length);
      observed[std::min(bins - 1, static_cast<int>(a.s / length * bins))] += 1.0;
    }
    for (int k = 0; k < bins; ++k) {
      const int q = 256;
      double sum = 0.0;
      for (int j = 0; j <= q; ++j) {
        const double wq = (j == 0 || j == q) ? 1.0 : (j % 2 ? 4.0 : 2.0);
        sum += wq * density.pdf(length * (k + double(j) / q) / bins);
      }
      expected[k] = sum * length / bins / (3.0 * q) * n;
    }
    const auto r = testing::chiSquareTest(observed, expected);
    EXPECT_GT(r.pValue, 0.001) << r.describe();
  }
  // A receiver facing away from the whole strand has no density of its own.
  EXPECT_FALSE(IrradianceArcDensity(g, {Vec3(0, 0, -0.5), Vec3(0, 0, -1)}).usable());
}

TEST(IrradianceArcDensity, TheEmissionSamplersPdfTowardAReceiverIsWhatItSamples) {
  // sample() toward a receiver reports the density strandPdf gives the same point for the same
  // receiver (what the MIS weights of a BSDF-sampled ray ask), and emission / pdf still estimates
  // the strand's whole emission: (1 - tau) Q(L) colour.
  const GlowField field = fieldOf(bentStrand(), columnSettings(FieldProfile::Tip));
  const GlowEmissionSampler sampler(field);
  const Receiver receiver{Vec3(0.4, -0.2, 0.5), glm::normalize(Vec3(-1, 0.5, 0))};
  const Vec3 expected = (1.0 - field.strand(0).solver.coefficients().cutoff) * field.strand(0).power() * field.colour(0);
  Pcg32 rng(12);
  Vec3 estimate(0.0);
  const int n = 200000;
  int consistent = 0;
  for (int i = 0; i < n; ++i) {
    const EmissionSample e =
        sampler.sample(rng.nextDouble(), rng.nextDouble(), Vec2(rng.nextDouble(), rng.nextDouble()), receiver);
    ASSERT_GT(e.pdf, 0.0);
    estimate += sampler.emissionOf(e) / e.pdf / double(n);
    consistent += std::abs(sampler.strandPdf(0, e.position, receiver) - e.pdf) <= 1e-6 * e.pdf;
  }
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(estimate[k], expected[k], 0.01 * glm::length(expected)) << k;
  EXPECT_GT(consistent, n * 0.999);
}

// The irradiance a floor point gets from the glow by next-event estimation, one point per
// sample: cos(theta) e(x) / (|x - p|^2 p(x)), mean and relative spread over n samples.
struct IrradianceEstimate {
  double mean = 0.0, spread = 0.0;
};
IrradianceEstimate floorIrradiance(const GlowField& field, const Receiver& receiver, bool towardReceiver, int n,
                                   uint64_t seed) {
  const GlowEmissionSampler sampler(field);
  Pcg32 rng(seed);
  double sum = 0.0, sumSq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double u0 = rng.nextDouble(), u1 = rng.nextDouble();
    const Vec2 disc(rng.nextDouble(), rng.nextDouble());
    const EmissionSample e = towardReceiver ? sampler.sample(u0, u1, disc, receiver) : sampler.sample(u0, u1, disc);
    const Vec3 v = e.position - receiver.position;
    const double d2 = glm::dot(v, v);
    const double value = std::max(0.0, glm::dot(v, receiver.normal)) / std::sqrt(d2) * sampler.emissionOf(e)[0] / (d2 * e.pdf);
    sum += value;
    sumSq += value * value;
  }
  const double mean = sum / n;
  return {mean, std::sqrt(std::max(0.0, sumSq / n - mean * mean)) / mean};
}

TEST(IrradianceArcDensity, AFloorBesideAColumnIsLitNearlyWithoutNoisePerSample) {
  // A straight column of constant power from 0.15 to 1.15 over a floor: at floor distance rho
  // from its foot the irradiance integrand along it is z / (rho^2 + z^2)^(3/2), which varies by
  // up to 30x along the column, so drawing z by power leaves a spread per sample of 0.4-1.3;
  // toward the receiver the chord model is exact but for the glow's width and the power density's
  // share of the mixture (GlowEmissionSampler::kPowerShare). Both means agree (the same integral,
  // unbiased both ways); the spread toward the receiver is at most a third of power sampling's
  // (0.12-0.17 against 0.42-1.30, printed).
  const GlowField field = fieldOf(column(), columnSettings(FieldProfile::Uniform));
  for (double rho : {0.05, 0.1, 0.2, 0.4}) {
    SCOPED_TRACE("rho " + std::to_string(rho));
    const Receiver floor{Vec3(rho, 0, 0), Vec3(0, 0, 1)};
    const int n = 200000;
    const IrradianceEstimate byPower = floorIrradiance(field, floor, false, n, 13);
    const IrradianceEstimate toward = floorIrradiance(field, floor, true, n, 14);
    // Independent: the difference's standard error from both spreads.
    const double se = std::hypot(byPower.mean * byPower.spread, toward.mean * toward.spread) / std::sqrt(n);
    EXPECT_NEAR(toward.mean, byPower.mean, 4.0 * se);
    EXPECT_GT(byPower.spread, 0.35);
    EXPECT_LT(toward.spread, byPower.spread / 3.0) << "power " << byPower.spread << ", toward " << toward.spread;
    std::printf("[ sample] rho %.2f: relative spread per sample by power %.3f, toward the receiver %.3f\n", rho,
                byPower.spread, toward.spread);
  }
}

}  // namespace
}  // namespace glow
