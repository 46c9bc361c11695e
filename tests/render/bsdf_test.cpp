// BSDFs (render/bsdf.h): sampling densities against their pdf by chi-square goodness of fit (as
// pbrt and Mitsuba test theirs), sample values against eval/pdf, reciprocity, energy
// conservation, the smooth lobes' discrete probabilities against Fresnel, and the metal table.
#include <gtest/gtest.h>

#include "chi2.h"
#include "core/error.h"
#include "core/rng.h"
#include "render/bsdf.h"
#include "render/fresnel.h"
#include "render/metals.h"

namespace glow {
namespace {

using testing::chiSquareTest;
using testing::SphereHistogram;

Vec3 directionAt(double thetaDeg, double phiDeg = 30.0) {
  const double t = glm::radians(thetaDeg), p = glm::radians(phiDeg);
  return Vec3(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t));
}

struct Case {
  std::string name;
  Bsdf bsdf;
  Vec3 wo;
};

std::vector<Case> roughCases() {
  std::vector<Case> cases;
  const DiffuseBsdf diffuse{Rgb(0.7)};
  const ConductorBsdf gold{Rgb(0.17, 0.35, 1.5), Rgb(3.1, 2.7, 1.9), TrowbridgeReitz{0.25}};
  const ConductorBsdf rough{Rgb(1.5), Rgb(7.0), TrowbridgeReitz{0.64}};
  const DielectricBsdf glass{1.5, TrowbridgeReitz{0.25}, Rgb(1.0)};
  const DielectricBsdf frosted{1.33, TrowbridgeReitz{0.6}, Rgb(1.0)};
  for (double theta : {10.0, 45.0, 75.0}) {
    const std::string t = std::to_string(static_cast<int>(theta));
    cases.push_back({"diffuse wo " + t, diffuse, directionAt(theta)});
    cases.push_back({"diffuse below wo " + t, diffuse, -directionAt(theta)});
    cases.push_back({"conductor a=0.25 wo " + t, gold, directionAt(theta)});
    cases.push_back({"conductor a=0.64 wo " + t, rough, directionAt(theta)});
    cases.push_back({"dielectric a=0.25 outside wo " + t, glass, directionAt(theta)});
    cases.push_back({"dielectric a=0.25 inside wo " + t, glass, -directionAt(theta)});
    cases.push_back({"dielectric a=0.6 outside wo " + t, frosted, directionAt(theta)});
    cases.push_back({"dielectric a=0.6 inside wo " + t, frosted, -directionAt(theta)});
  }
  return cases;
}

TEST(BsdfSampling, DensityMatchesPdfByChiSquare) {
  const auto cases = roughCases();
  // Sidak-corrected significance so the whole family is tested at 1%.
  const double alpha = 1.0 - std::pow(0.99, 1.0 / cases.size());
  const SphereHistogram histogram;
  const int n = 200000;
  for (const Case& c : cases) {
    std::vector<double> observed(histogram.size() + 1, 0.0);
    Pcg32 rng(hashKey(7, std::hash<std::string>{}(c.name)));
    for (int i = 0; i < n; ++i) {
      const double uc = rng.nextDouble();
      const Vec2 u(rng.nextDouble(), rng.nextDouble());
      const auto s = sampleBsdf(c.bsdf, c.wo, uc, u);
      if (!s) {
        observed.back() += 1.0;
        continue;
      }
      ASSERT_FALSE(s->specular) << c.name;
      observed[histogram.bin(s->wi)] += 1.0;
    }
    std::vector<double> expected = histogram.integrate([&](const Vec3& wi) { return pdfBsdf(c.bsdf, c.wo, wi); });
    double total = 0.0;
    for (double& e : expected) total += (e *= n);
    // Samples the BSDF declines (masked directions, total internal reflection of a sampled
    // microfacet) are the pdf's missing mass.
    expected.push_back(std::max(0.0, n - total));
    const auto r = chiSquareTest(observed, expected);
    EXPECT_GT(r.pValue, alpha) << c.name << ": " << r.describe();
    EXPECT_LT(total, 1.0005 * n) << c.name << ": the pdf integrates above 1";
  }
}

TEST(BsdfSampling, SampleValuesAgreeWithEvalAndPdf) {
  for (const Case& c : roughCases()) {
    Pcg32 rng(11);
    for (int i = 0; i < 2000; ++i) {
      const auto s = sampleBsdf(c.bsdf, c.wo, rng.nextDouble(), Vec2(rng.nextDouble(), rng.nextDouble()));
      if (!s) continue;
      const Rgb f = evalBsdf(c.bsdf, c.wo, s->wi);
      const double pdf = pdfBsdf(c.bsdf, c.wo, s->wi);
      EXPECT_NEAR(pdf, s->pdf, 1e-6 * s->pdf + 1e-9) << c.name;
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(f[k], s->f[k], 1e-6 * s->f[k] + 1e-9) << c.name;
    }
  }
}

TEST(BsdfEval, ReflectionIsReciprocal) {
  // f(wo, wi) = f(wi, wo) for reflection (Helmholtz reciprocity).
  const ConductorBsdf conductor{Rgb(0.2, 0.9, 1.1), Rgb(3.6, 2.6, 2.4), TrowbridgeReitz{0.3}};
  const DielectricBsdf glass{1.5, TrowbridgeReitz{0.4}, Rgb(1.0)};
  Pcg32 rng(5);
  for (int i = 0; i < 1000; ++i) {
    const Vec3 a = directionAt(80.0 * rng.nextDouble(), 360.0 * rng.nextDouble());
    const Vec3 b = directionAt(80.0 * rng.nextDouble(), 360.0 * rng.nextDouble());
    const Rgb f1 = evalBsdf(conductor, a, b), f2 = evalBsdf(conductor, b, a);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(f1[k], f2[k], 1e-9 * (1.0 + f1[k]));
    const double g1 = evalBsdf(glass, a, b).x, g2 = evalBsdf(glass, b, a).x;
    EXPECT_NEAR(g1, g2, 1e-9 * (1.0 + g1));
  }
}

// Directional albedo rho(wo) = integral of f |cos| = E[f |cos| / pdf] over BSDF samples.
Rgb directionalAlbedo(const Bsdf& bsdf, const Vec3& wo, int n = 200000) {
  Pcg32 rng(3);
  Rgb sum(0.0);
  for (int i = 0; i < n; ++i) {
    const auto s = sampleBsdf(bsdf, wo, rng.nextDouble(), Vec2(rng.nextDouble(), rng.nextDouble()));
    if (s) sum += s->f * std::abs(s->wi.z) / s->pdf;
  }
  return sum / static_cast<double>(n);
}

TEST(BsdfEnergy, DiffuseWhiteFurnaceReflectsItsAlbedo) {
  for (double theta : {0.0, 40.0, 85.0}) {
    const Rgb rho = directionalAlbedo(DiffuseBsdf{Rgb(1.0, 0.5, 0.25)}, directionAt(theta));
    EXPECT_NEAR(rho.x, 1.0, 1e-9);
    EXPECT_NEAR(rho.y, 0.5, 1e-9);
    EXPECT_NEAR(rho.z, 0.25, 1e-9);
  }
}

TEST(BsdfEnergy, NoBsdfCreatesEnergy) {
  // A perfect mirror (k large, F = 1) loses energy only to the multiple bounces single-scattering
  // GGX leaves out: little when smooth, a lot when rough (at alpha = 0.5 a fifth of the visible
  // normals already reflect below the horizon at normal incidence: P(tan^2 theta_m > 1) =
  // alpha^2 / (1 + alpha^2)).
  const ConductorBsdf mirror{Rgb(1e-3), Rgb(1e3), TrowbridgeReitz{0.5}};
  const ConductorBsdf polished{Rgb(1e-3), Rgb(1e3), TrowbridgeReitz{0.05}};
  const DielectricBsdf glass{1.5, TrowbridgeReitz{0.5}, Rgb(1.0)};
  for (double theta : {0.0, 45.0, 80.0}) {
    const Rgb m = directionalAlbedo(mirror, directionAt(theta));
    EXPECT_LE(m.x, 1.0 + 5e-3) << theta;
    EXPECT_GT(m.x, 0.6) << theta;
    const Rgb p = directionalAlbedo(polished, directionAt(theta));
    EXPECT_LE(p.x, 1.0 + 5e-3) << theta;
    EXPECT_GT(p.x, theta < 60.0 ? 0.98 : 0.94) << theta;
    // Seen from outside, radiance entering glass is compressed by 1/eta^2, so the sum of
    // reflection and transmission cannot exceed 1.
    const Rgb gOut = directionalAlbedo(glass, directionAt(theta));
    EXPECT_LE(gOut.x, 1.0 + 5e-3) << theta;
  }
  const Rgb smoothMirror = directionalAlbedo(ConductorBsdf{Rgb(1e-3), Rgb(1e3), TrowbridgeReitz{0.0}}, directionAt(30));
  EXPECT_NEAR(smoothMirror.x, 1.0, 1e-3);
}

TEST(SmoothDielectric, ChoosesReflectionWithTheFresnelProbability) {
  const DielectricBsdf glass{1.5, TrowbridgeReitz{0.0}, Rgb(1.0)};
  for (double theta : {0.0, 30.0, 60.0, 85.0}) {
    for (double side : {1.0, -1.0}) {
      const Vec3 wo = side * directionAt(theta);
      const double R = frDielectric(wo.z, 1.5);
      int reflected = 0;
      const int n = 100000;
      Pcg32 rng(9);
      for (int i = 0; i < n; ++i) {
        const auto s = sampleBsdf(glass, wo, rng.nextDouble(), Vec2(0.5));
        ASSERT_TRUE(s.has_value() || R < 1.0);
        if (!s) continue;
        ASSERT_TRUE(s->specular);
        if (s->wi.z * wo.z > 0.0) {
          ++reflected;
          EXPECT_NEAR(s->wi.x, -wo.x, 1e-12);
        } else {
          // Snell: eta_o sin theta_o = eta_i sin theta_i.
          const double etaO = wo.z > 0 ? 1.0 : 1.5, etaI = wo.z > 0 ? 1.5 : 1.0;
          EXPECT_NEAR(etaO * std::sqrt(1 - wo.z * wo.z), etaI * std::sqrt(1 - s->wi.z * s->wi.z), 1e-9);
        }
      }
      const double sigma = std::sqrt(R * (1 - R) / n) + 1e-9;
      EXPECT_NEAR(static_cast<double>(reflected) / n, R, 5 * sigma + 1e-9) << theta << " " << side;
    }
  }
}

TEST(Metals, EveryNamedMetalHasAPhysicalEntry) {
  for (const std::string& name : metalNames()) {
    if (name == "custom") continue;
    const auto ior = findMetal(name);
    ASSERT_TRUE(ior.has_value()) << name;
    const Rgb F0 = frComplex(1.0, ior->eta, ior->k);
    for (int c = 0; c < 3; ++c) {
      EXPECT_GT(F0[c], 0.3) << name;
      EXPECT_LT(F0[c], 1.0) << name;
    }
  }
  // Gold and copper are warm: red reflects more than blue.
  for (const char* warm : {"gold", "copper"}) {
    const auto ior = findMetal(warm);
    const Rgb F0 = frComplex(1.0, ior->eta, ior->k);
    EXPECT_GT(F0.x, F0.z + 0.3) << warm;
  }
  ConductorMaterial custom;
  custom.metal = "custom";
  custom.eta = Rgb(1.1, 1.2, 1.3);
  EXPECT_EQ(metalIor(custom).eta, custom.eta);
  ConductorMaterial unknown;
  unknown.metal = "unobtainium";
  EXPECT_THROW(metalIor(unknown), GlowError);
}

TEST(Fresnel, ConductorWithZeroExtinctionIsTheDielectricFormula) {
  for (double c : {1.0, 0.8, 0.5, 0.2, 0.01}) EXPECT_NEAR(frComplex(c, 1.5, 0.0), frDielectric(c, 1.5), 1e-12);
  // Normal incidence: ((n-1)^2 + k^2) / ((n+1)^2 + k^2).
  EXPECT_NEAR(frComplex(1.0, 0.2, 3.6), (sqr(0.2 - 1) + sqr(3.6)) / (sqr(1.2) + sqr(3.6)), 1e-12);
}

}  // namespace
}  // namespace glow
