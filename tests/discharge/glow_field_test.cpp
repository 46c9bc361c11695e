// GlowField's queries (MODEL.md sections 2 and 4): closest points against brute force, the
// level-set distance as a lower bound for sphere tracing (tests/support/glow_queries.h), the
// emission formula, the power CDF, and the renderer's light sampling of the glow
// (render/glow_emission.h) against the closed-form power distribution.
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "closed_form.h"
#include "core/rng.h"
#include "discharge/glow_field.h"
#include "render/glow_emission.h"
#include "support/glow_queries.h"

namespace glow {
namespace {

CubicBezier straightStrand() { return {{Vec3(0, 0, 0), Vec3(0, 0, 1.0 / 3), Vec3(0, 0, 2.0 / 3), Vec3(0, 0, 1)}}; }
CubicBezier curvedStrand() {
  return {{Vec3(0, 0, 0), Vec3(0.5, 0, 0.3), Vec3(-0.3, 0.4, 0.7), Vec3(0.2, 0.1, 1.0)}};
}

// Direct coefficients, kappa = 0, so tests/discharge/closed_form.h applies.
DischargeSettings testSettings(FieldProfile field = FieldProfile::Tip) {
  DischargeSettings s;
  s.gas = "neon";
  s.ionization = IonizationSource::Direct;
  s.alpha0 = 4.0;
  s.kappa = 0.0;
  s.eta = 1.0;
  s.beta = 1e-10;
  s.ionDensity = 5e14;  // beta P / v0 = 0.5 per metre
  s.driftSpeed = 1e5;
  s.diffusion = 1e-2;   // 4 D / v0 = 4e-7 m: w grows from 10 mm to ~15 mm
  s.field = field;
  s.falloffLength = 0.5;
  s.rootWidth = 0.01;
  s.rootCurrent = 1.0;
  s.intensityScale = 1.0;
  s.cutoff = 1e-3;
  s.solver.steps = 256;
  return s;
}

GlowField fieldOf(std::vector<CubicBezier> curves, const DischargeSettings& settings) {
  std::vector<GlowStrandInput> inputs;
  for (const CubicBezier& c : curves) inputs.push_back({c, settings});
  return GlowField(inputs);
}

Vec3 randomPoint(Pcg32& rng, const Bounds3& box) {
  return Vec3(glm::mix(box.lo.x, box.hi.x, rng.nextDouble()), glm::mix(box.lo.y, box.hi.y, rng.nextDouble()),
              glm::mix(box.lo.z, box.hi.z, rng.nextDouble()));
}

// Brute force: the minimum distance over densely sampled t.
double bruteForceDistance(const CubicBezier& c, const Vec3& x, int samples = 100000) {
  double best = kInfinity;
  for (int i = 0; i <= samples; ++i) best = std::min(best, glm::length(c.position(double(i) / samples) - x));
  return best;
}

// discharge.colour replaces the gas's colour, scaled to its largest component 1, and leaves the
// physics alone: the same power, the same emission up to the colour (issue 15).
TEST(GlowField, AnArtistsColourReplacesTheGasColourAndKeepsTheBrightness) {
  const CubicBezier line{{Vec3(0, 0, 0), Vec3(0, 0.1, 0), Vec3(0, 0.2, 0), Vec3(0, 0.3, 0)}};
  DischargeSettings own = testSettings();
  own.colour = Vec3(2.0, 1.0, 0.0);
  const GlowField gas = fieldOf({line}, testSettings()), coloured = fieldOf({line}, own);
  EXPECT_EQ(gas.colour(0), GasLibrary::builtin().find("neon").colour);
  EXPECT_EQ(coloured.colour(0), Vec3(1.0, 0.5, 0.0));
  EXPECT_EQ(coloured.totalPower(), gas.totalPower());
  const Vec3 x(0.002, 0.15, 0.0);
  const Vec3 a = gas.strandEmission(0, x), b = coloured.strandEmission(0, x);
  ASSERT_GT(a.x, 0.0);
  // The emission density before colour is the same: b = a / gasColour * (1, 0.5, 0).
  EXPECT_NEAR(b.x, a.x / gas.colour(0).x, 1e-12 * b.x);
  EXPECT_NEAR(b.y, 0.5 * a.x / gas.colour(0).x, 1e-12 * b.x);
  EXPECT_EQ(b.z, 0.0);
}

TEST(GlowField, ArcLengthMatchesAPolyline) {
  for (const CubicBezier& c : {straightStrand(), curvedStrand()}) {
    const StrandCurve curve(c);
    double polyline = 0.0;
    const int n = 100000;
    for (int i = 0; i < n; ++i) polyline += glm::length(c.position(double(i + 1) / n) - c.position(double(i) / n));
    EXPECT_NEAR(curve.length(), polyline, 1e-8);
    for (double t : {0.0, 0.1, 0.37, 0.5, 0.93, 1.0}) EXPECT_NEAR(curve.parameterAt(curve.arcLength(t)), t, 1e-10);
  }
}

TEST(GlowField, ClosestPointOnAStraightStrandIsTheProjection) {
  const StrandCurve curve(straightStrand());
  Pcg32 rng(1);
  for (int i = 0; i < 500; ++i) {
    const Vec3 x(rng.nextSigned(), rng.nextSigned(), 1.5 * rng.nextSigned() + 0.5);
    const CurvePoint p = curve.closestPoint(x);
    const double s = std::clamp(x.z, 0.0, 1.0);
    EXPECT_NEAR(p.s, s, 1e-9);
    EXPECT_NEAR(p.distance, glm::length(x - Vec3(0, 0, s)), 1e-9);
  }
}

TEST(GlowField, ClosestPointOnACurvedStrandMatchesBruteForce) {
  const CubicBezier c = curvedStrand();
  const StrandCurve curve(c);
  Pcg32 rng(2);
  Bounds3 box;
  for (const Vec3& p : c.p) box.extend(p);
  box = box.expanded(0.5);
  for (int i = 0; i < 150; ++i) {
    const Vec3 x = randomPoint(rng, box);
    const CurvePoint p = curve.closestPoint(x);
    const double brute = bruteForceDistance(c, x);
    // The sampled minimum can only be above the true one, by at most (spacing * speed)^2 / (2 r).
    EXPECT_LE(p.distance, brute + 1e-12);
    EXPECT_GE(p.distance, brute - 1e-8);
    EXPECT_NEAR(glm::length(curve.position(p.t) - x), p.distance, 1e-12);
    EXPECT_EQ(p.t, curve.closestPointExhaustive(x).t);
  }
}

// A hairpin whose ends nearly touch: near the root the closest point is often on the far end,
// so the branch-and-bound search must not stop at the first segment it refines.
TEST(GlowField, ClosestPointOnAHairpinMatchesBruteForce) {
  const CubicBezier c{{Vec3(0, 0, 0), Vec3(0, 0, 1.5), Vec3(0.05, 0, 1.5), Vec3(0.05, 0, 0)}};
  const StrandCurve curve(c);
  Pcg32 rng(3);
  int farEnd = 0;
  for (int i = 0; i < 200; ++i) {
    const Vec3 x = randomPoint(rng, Bounds3{Vec3(-0.05, -0.05, -0.02), Vec3(0.1, 0.05, 0.3)});
    const CurvePoint p = curve.closestPoint(x);
    const double brute = bruteForceDistance(c, x);
    // Sampling at spacing h along a curve of speed at most v (3 x the longest control leg)
    // overestimates the minimum by at most min(h v / 2, (h v)^2 / (2 r)).
    const double hv = 1e-5 * 3.0 * 1.5;
    EXPECT_LE(p.distance, brute + 1e-12);
    EXPECT_GE(p.distance, brute - std::min(0.5 * hv, hv * hv / (2.0 * brute)) - 1e-12)
        << "at " << x.x << " " << x.y << " " << x.z;
    if (p.t > 0.5) ++farEnd;
    const CurvePoint all = curve.closestPointExhaustive(x);
    EXPECT_EQ(p.t, all.t);  // branch and bound skips only what cannot win
    EXPECT_EQ(p.distance, all.distance);
  }
  EXPECT_GT(farEnd, 50);  // both branches are really tested
  EXPECT_LT(farEnd, 150);
}

TEST(GlowField, RayClosestApproachMatchesBruteForce) {
  const CubicBezier c = curvedStrand();
  const StrandCurve curve(c);
  Pcg32 rng(11);
  for (int i = 0; i < 100; ++i) {
    const Vec3 target = c.position(rng.nextDouble()) + 0.05 * Vec3(rng.nextSigned(), rng.nextSigned(), rng.nextSigned());
    const Vec3 origin = target + 2.0 * glm::normalize(Vec3(rng.nextSigned(), rng.nextSigned(), rng.nextSigned()));
    const Vec3 dir = glm::normalize(target - origin + 0.3 * Vec3(rng.nextSigned(), rng.nextSigned(), rng.nextSigned()));
    const double tauMax = 4.0;
    const RayApproach a = curve.closestApproach(origin, dir, tauMax);
    // Brute force: the exact ray projection of densely sampled curve points.
    double brute = kInfinity;
    for (int k = 0; k <= 20000; ++k) {
      const Vec3 p = c.position(k / 20000.0);
      const double tau = std::clamp(glm::dot(p - origin, dir), 0.0, tauMax);
      brute = std::min(brute, glm::length(origin + tau * dir - p));
    }
    EXPECT_LE(a.curve.distance, brute + 1e-12);
    EXPECT_GE(a.curve.distance, brute - 1e-6);
    EXPECT_NEAR(glm::length(origin + a.tau * dir - a.curve.position), a.curve.distance, 1e-12);
  }
}

TEST(GlowField, EmissionMatchesTheClosedForm) {
  // Straight strand in a uniform column: emission at distance r from the axis at height s is
  // c_x alpha0 Gamma(s) exp(-r^2 / w^2) / (pi w^2) times the gas colour (MODEL.md section 2).
  const GlowField field = fieldOf({straightStrand()}, testSettings(FieldProfile::Uniform));
  const test::GlowQueries queries(field);
  const StrandCoefficients& c = field.strand(0).solver.coefficients();
  for (double s : {0.0, 0.13, 0.5, 0.77, 1.0})
    for (double r : {0.0, 0.004, 0.012, 0.02}) {
      const double w2 = test::exactWidthSq(c, s);
      const double expected = c.intensityScale * c.alpha0 * test::exactGamma(c, s) * std::exp(-r * r / w2) / (kPi * w2);
      const Vec3 e = queries.emission(Vec3(r, 0.0, s));
      EXPECT_NEAR(e.x, expected * field.colour(0).x, 1e-9 * expected) << s << " " << r;
    }
  // Outside the active region R = w sqrt(ln 1/tau), and beyond the end planes, nothing.
  const double radius = std::sqrt(test::exactWidthSq(c, 0.5) * std::log(1.0 / c.cutoff));
  EXPECT_EQ(queries.emission(Vec3(radius * 1.001, 0, 0.5)), Vec3(0.0));
  EXPECT_GT(queries.emission(Vec3(radius * 0.999, 0, 0.5)).x, 0.0);
  EXPECT_EQ(queries.emission(Vec3(0, 0, -0.001)), Vec3(0.0));
  EXPECT_EQ(queries.emission(Vec3(0, 0, 1.001)), Vec3(0.0));
}

TEST(GlowField, OverlappingStrandsAdd) {
  const DischargeSettings s = testSettings();
  const GlowField one = fieldOf({curvedStrand()}, s);
  const GlowField two = fieldOf({curvedStrand(), curvedStrand()}, s);
  Pcg32 rng(3);
  int inside = 0;
  for (int i = 0; i < 2000; ++i) {
    const Vec3 x = randomPoint(rng, one.bounds());
    const Vec3 e = test::GlowQueries(one).emission(x);
    EXPECT_NEAR(glm::length(test::GlowQueries(two).emission(x) - 2.0 * e), 0.0, 1e-12 * glm::length(e));
    inside += e.x > 0.0;
  }
  EXPECT_GT(inside, 10);
}

// Points of the active region: on circles of radius fraction * R(s) in the normal planes, kept
// where the field agrees they emit.
std::vector<Vec3> activePoints(const GlowField& field, size_t strand) {
  std::vector<Vec3> points;
  const GlowStrand& g = field.strand(strand);
  for (int i = 0; i <= 200; ++i) {
    const double s = g.curve.length() * i / 200.0;
    const double t = g.curve.parameterAt(s);
    const Vec3 tangent = g.curve.unitTangent(t);
    const Vec3 a = glm::normalize(glm::cross(tangent, std::abs(tangent.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0)));
    const Vec3 b = glm::cross(tangent, a);
    const double radius = field.profile(strand, s).activeRadius;
    for (double fraction : {0.999, 0.6})
      for (int j = 0; j < 24; ++j) {
        const double phi = 2 * kPi * j / 24.0;
        const Vec3 p = g.curve.position(t) + fraction * radius * (std::cos(phi) * a + std::sin(phi) * b);
        if (field.strandEmission(strand, p).x > 0.0) points.push_back(p);
      }
  }
  return points;
}

TEST(GlowField, LevelSetDistanceNeverOvershoots) {
  DischargeSettings s = testSettings();
  s.diffusion = 0.2;  // R grows along the strand: the bound must hold where R varies
  const GlowField field = fieldOf({curvedStrand()}, s);
  const test::GlowQueries queries(field);
  const std::vector<Vec3> inside = activePoints(field, 0);
  ASSERT_GT(inside.size(), 5000u);
  Pcg32 rng(4);
  const Bounds3 box = field.bounds().expanded(0.3);
  int tight = 0;
  for (int i = 0; i < 1500; ++i) {
    const Vec3 x = randomPoint(rng, box);
    const double d = queries.activeRegionDistance(x);
    double nearest = kInfinity;
    for (const Vec3& p : inside) nearest = std::min(nearest, glm::length(x - p));
    ASSERT_LE(d, nearest + 1e-12) << "overshoot at " << x.x << " " << x.y << " " << x.z;
    if (queries.emission(x).x > 0.0) {
      EXPECT_EQ(d, 0.0);
    }
    tight += nearest < 0.5 && d > 0.5 * nearest;
  }
  EXPECT_GT(tight, 100);  // and it is a useful bound, not zero everywhere
}

TEST(GlowField, SphereTracingStopsAtTheActiveRegion) {
  DischargeSettings s = testSettings();
  s.diffusion = 0.2;
  const GlowField field = fieldOf({curvedStrand(), straightStrand()}, s);
  const test::GlowQueries queries(field);
  Pcg32 rng(5);
  int hits = 0;
  for (int i = 0; i < 300; ++i) {
    const Vec3 target = field.strand(i % 2).curve.position(rng.nextDouble());
    const Vec3 origin = target + 1.5 * glm::normalize(Vec3(rng.nextSigned(), rng.nextSigned(), rng.nextSigned()));
    const Vec3 dir = glm::normalize(target - origin);
    double t = 0.0;
    for (int step = 0; step < 500 && t < 3.0; ++step) {
      const Vec3 x = origin + t * dir;
      const double d = queries.activeRegionDistance(x);
      if (d < 1e-7) {
        ++hits;
        break;
      }
      // Nothing of the glow lies inside the step just taken.
      for (int k = 1; k <= 8; ++k) ASSERT_EQ(queries.emission(x + (d * k / 8.0 * 0.999) * dir), Vec3(0.0));
      t += d;
    }
  }
  EXPECT_GT(hits, 250);
}

TEST(GlowField, BoundsContainTheActiveRegion) {
  DischargeSettings s = testSettings();
  s.diffusion = 0.2;
  const GlowField field = fieldOf({curvedStrand()}, s);
  const GlowStrand& g = field.strand(0);
  for (const Vec3& p : activePoints(field, 0)) {
    EXPECT_TRUE(g.bounds.contains(p));
    bool inSegment = false;
    for (int i = 0; i < GlowStrand::kBoundSegments; ++i) inSegment |= g.segmentBounds(i).contains(p);
    EXPECT_TRUE(inSegment);
  }
}

TEST(GlowField, PowerCdfIsMonotoneAndNormalised) {
  const GlowField field = fieldOf({curvedStrand()}, testSettings());
  const StrandTable& table = field.strand(0).table;
  const double length = table.length();
  EXPECT_EQ(table.powerCdf(0.0), 0.0);
  EXPECT_DOUBLE_EQ(table.powerCdf(length), 1.0);
  double previous = 0.0;
  for (int i = 0; i <= 10000; ++i) {
    const double cdf = table.powerCdf(length * i / 10000.0);
    ASSERT_GE(cdf, previous);
    previous = cdf;
  }
  for (double u : {0.0, 0.01, 0.3, 0.5, 0.99, 0.999999}) EXPECT_NEAR(table.powerCdf(table.samplePower(u).s), u, 1e-12);
  // The pdf integrates to the CDF.
  double integral = 0.0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) integral += table.powerPdf(length * (i + 0.5) / n) * length / n;
  EXPECT_NEAR(integral, 1.0, 1e-6);
}

TEST(GlowField, SampledArcLengthsFollowTheClosedFormPower) {
  // Straight strand, tip field, kappa = 0: the power density c_x alpha0 Gamma(s) has the
  // closed form of closed_form.h. Chi-square of 200000 samples in 20 bins of s against it;
  // 43.82 is the 0.999 quantile of chi-square with 19 degrees of freedom.
  const GlowField field = fieldOf({straightStrand()}, testSettings());
  const StrandCoefficients& c = field.strand(0).solver.coefficients();
  const int bins = 20, samples = 200000;
  std::vector<double> expected(bins);
  for (int b = 0; b < bins; ++b)
    expected[b] = (test::exactPower(c, (b + 1.0) / bins) - test::exactPower(c, double(b) / bins)) /
                  test::exactPower(c, 1.0) * samples;
  std::vector<int> counts(bins, 0);
  const GlowEmissionSampler sampler(field);
  Pcg32 rng(6);
  for (int i = 0; i < samples; ++i) {
    const EmissionSample e = sampler.sample(rng.nextDouble(), rng.nextDouble(), Vec2(rng.nextDouble(), rng.nextDouble()));
    ASSERT_GT(e.pdf, 0.0);
    counts[std::min(bins - 1, static_cast<int>(e.s * bins))]++;
  }
  double chi2 = 0.0;
  for (int b = 0; b < bins; ++b) chi2 += sqr(counts[b] - expected[b]) / expected[b];
  std::printf("[ sample] chi-square of s over %d bins: %.2f\n", bins, chi2);
  EXPECT_LT(chi2, 43.82);
}

TEST(GlowField, SamplingPdfIsConsistentAndUnbiased) {
  // emission / pdf estimates the total emitted power: the Gaussian cross-section truncated at
  // R integrates to 1 - tau, so the expectation is (1 - tau) sum_i Q_i(L) colour_i. Two
  // overlapping strands of different gases.
  DischargeSettings neon = testSettings();
  DischargeSettings argon = testSettings();
  argon.gas = "argon";
  argon.alpha0 = 6.0;
  const GlowField field(std::vector<GlowStrandInput>{{curvedStrand(), neon}, {straightStrand(), argon}});
  Vec3 expected(0.0);
  for (size_t i = 0; i < 2; ++i)
    expected += (1.0 - field.strand(i).solver.coefficients().cutoff) * field.strand(i).power() * field.colour(i);
  const GlowEmissionSampler sampler(field);
  const test::GlowQueries queries(field);
  Pcg32 rng(7);
  Vec3 estimate(0.0);
  const int samples = 100000;
  int consistent = 0, sameEmission = 0;
  for (int i = 0; i < samples; ++i) {
    const EmissionSample e = sampler.sample(rng.nextDouble(), rng.nextDouble(), Vec2(rng.nextDouble(), rng.nextDouble()));
    const Vec3 emission = sampler.emissionOf(e);
    estimate += emission / e.pdf / double(samples);
    // The sample's emission, from its (s, r), is the field's at its position (closest point).
    const Vec3 atPosition = field.strandEmission(e.strand, e.position);
    sameEmission += glm::length(emission - atPosition) <= 1e-6 * glm::length(atPosition) + 1e-300;
    // The mixture pdf at the point is this strand's pdf plus the other's (zero unless they overlap).
    consistent += queries.emissionPdf(sampler, e.position) >= e.pdf * (1.0 - 1e-6);
  }
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(estimate[k], expected[k], 0.015 * glm::length(expected)) << k;
  std::printf("[ sample] emission / pdf: (%.4f, %.4f, %.4f), expected (%.4f, %.4f, %.4f)\n", estimate.x,
              estimate.y, estimate.z, expected.x, expected.y, expected.z);
  EXPECT_GT(consistent, samples * 0.999);
  EXPECT_GT(sameEmission, samples * 0.999);
}

TEST(GlowField, TheActiveRadiusAloneIsTheProfilesInEveryEvaluationMode) {
  // GlowField::activeRadius serves the level-set trace without Gamma, alpha or Q; it must be the
  // profile's own R(s) bit for bit: cached, point-wise, and point-wise where the accuracy target
  // lets the table answer.
  DischargeSettings cached = testSettings();
  cached.solver.steps = 64;
  DischargeSettings pointwise = cached;
  pointwise.solver.mode = EvaluationMode::PointWise;
  DischargeSettings targeted = pointwise;
  targeted.solver.accuracy = 1e-3;
  for (const DischargeSettings& settings : {cached, pointwise, targeted}) {
    const GlowField field = fieldOf({curvedStrand()}, settings);
    const double length = field.strand(0).curve.length();
    for (int i = 0; i <= 97; ++i) {
      const double s = length * i / 97.0;
      EXPECT_EQ(field.activeRadius(0, s), field.profile(0, s).activeRadius) << "s = " << s;
    }
  }
}

TEST(GlowField, PointWiseAndCachedAgree) {
  DischargeSettings cached = testSettings();
  DischargeSettings pointwise = cached;
  pointwise.solver.mode = EvaluationMode::PointWise;
  pointwise.solver.steps = 64;
  cached.solver.steps = 64;
  const GlowField a = fieldOf({curvedStrand()}, cached);
  const GlowField b = fieldOf({curvedStrand()}, pointwise);
  const StrandTable& table = a.strand(0).table;
  for (int64_t n = 0; n <= table.intervals(); n += 7) {
    const double s = table.nodePosition(n);
    EXPECT_NEAR(b.profile(0, s).gamma, a.profile(0, s).gamma, 1e-12 * a.profile(0, s).gamma);
    EXPECT_NEAR(b.profile(0, s).widthSq, a.profile(0, s).widthSq, 1e-12 * a.profile(0, s).widthSq);
  }
  Pcg32 rng(8);
  for (int i = 0; i < 300; ++i) {
    const Vec3 x = randomPoint(rng, a.bounds());
    const Vec3 ea = test::GlowQueries(a).emission(x), eb = test::GlowQueries(b).emission(x);
    if (ea.x > 0.0 && eb.x > 0.0) {
      EXPECT_NEAR(ea.x, eb.x, 1e-3 * ea.x);
    }
  }
}

TEST(GlowField, ResolveIsDeterministicAndKeepsGeometry) {
  std::vector<GlowStrandInput> inputs;
  Pcg32 rng(9);
  for (int i = 0; i < 300; ++i) {
    CubicBezier c = curvedStrand();
    for (Vec3& p : c.p) p += Vec3(rng.nextSigned(), rng.nextSigned(), rng.nextSigned()) * 0.2;
    inputs.push_back({c, testSettings()});
  }
  GlowField field(inputs);
  const GlowField before = field;
  std::vector<DischargeSettings> settings(inputs.size(), testSettings());
  for (DischargeSettings& s : settings) s.alpha0 = 2.0;
  field.resolve(settings);
  EXPECT_NE(field.totalPower(), before.totalPower());
  for (DischargeSettings& s : settings) s.alpha0 = 4.0;
  field.resolve(settings);
  for (size_t i = 0; i < inputs.size(); ++i) {
    ASSERT_EQ(field.strand(i).table.nodes().size(), before.strand(i).table.nodes().size());
    for (size_t n = 0; n < field.strand(i).table.nodes().size(); ++n)
      ASSERT_EQ(field.strand(i).table.nodes()[n].power, before.strand(i).table.nodes()[n].power);
    EXPECT_EQ(field.strand(i).curve.length(), before.strand(i).curve.length());
  }
  EXPECT_EQ(field.totalPower(), before.totalPower());
  // The refitted tree answers like the one built from scratch.
  for (int i = 0; i < 300; ++i) {
    const Vec3 x = randomPoint(rng, field.bounds());
    EXPECT_EQ(test::GlowQueries(field).emission(x), test::GlowQueries(before).emission(x));
    EXPECT_EQ(test::GlowQueries(field).activeRegionDistance(x), test::GlowQueries(before).activeRegionDistance(x));
  }
}

TEST(GlowField, DegenerateStrandsAreSkipped) {
  const CubicBezier point{{Vec3(1, 2, 3), Vec3(1, 2, 3), Vec3(1, 2, 3), Vec3(1, 2, 3)}};
  const GlowField field = fieldOf({point, straightStrand()}, testSettings());
  EXPECT_TRUE(field.strand(0).degenerate());
  EXPECT_EQ(field.strand(0).power(), 0.0);
  EXPECT_EQ(field.strandEmission(0, Vec3(1, 2, 3)), Vec3(0.0));
  EXPECT_EQ(field.activeRegionDistance(0, Vec3(1, 2, 3)), kInfinity);
  EXPECT_TRUE(std::isfinite(test::GlowQueries(field).activeRegionDistance(Vec3(1, 2, 3))));
  const GlowEmissionSampler sampler(field);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(sampler.sample(i / 100.0, 0.5, Vec2(0.5)).strand, 1u);
}

TEST(GlowField, UnknownGasIsAnError) {
  DischargeSettings s = testSettings();
  s.gas = "unobtainium";
  EXPECT_THROW(fieldOf({straightStrand()}, s), GlowError);
}

}  // namespace
}  // namespace glow
