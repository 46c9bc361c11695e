// The glow in the renderer (MODEL.md section 4): the line integral against its closed form, the
// light a diffuse plane receives against quadrature of the emission over the volume, the three
// light strategies against each other, the line sampler's density by chi-square and against the
// density light sampling assumes for it, the level-set feature buffers, and extreme discharge
// settings without a non-finite pixel.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/chi_square.h"
#include "core/rng.h"
#include "glow_scenes.h"
#include "render/glow_light.h"
#include "render/glow_level_set.h"
#include "render/glow_line_sampler.h"
#include "render/truncated_normal.h"

namespace glow {
namespace {

using testing::axialEmission;
using testing::buildGlowScene;
using testing::constantStrandSettings;
using testing::straightCurve;

Film renderFilm(const std::shared_ptr<const RenderScene>& scene, int spp, RendererOptions options) {
  const Renderer renderer(scene, options);
  Film film(scene->width, scene->height);
  renderer.renderPass(film, spp);
  return film;
}

// A straight strand along x through the origin (constant coefficients, root width 0.05) seen
// by an orthographic camera looking down -z, 0.4 high, `width` x 40 pixels.
Scene orthographicStrandScene(int width) {
  Scene scene;
  scene.camera.projection = Projection::Orthographic;
  scene.camera.position = Vec3(0, 0, 5);
  scene.camera.target = Vec3(0, 0, 0);
  scene.camera.ortho_height = 0.4;
  scene.render.width = width;
  scene.render.height = 40;
  scene.discharge = constantStrandSettings(0.05);
  scene.strands.push_back(ExplicitStrand{straightCurve(Vec3(-1, 0, 0), Vec3(1, 0, 0))});
  return scene;
}

// Gauss-Legendre nodes and weights on [-1, 1] (Golub-Welsch would do; Newton on P_n suffices).
void gaussLegendre(int n, std::vector<double>& x, std::vector<double>& w) {
  x.assign(n, 0.0);
  w.assign(n, 0.0);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0, p1 = z;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * z * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (z * p1 - p0) / (z * z - 1.0);
      const double dz = p1 / dp;
      z -= dz;
      if (std::abs(dz) < 1e-15) break;
    }
    x[i] = z;
    w[i] = 2.0 / ((1.0 - z * z) * dp * dp);
  }
}

TEST(GlowLineIntegral, StraightStrandUnderAnOrthographicCameraMatchesTheClosedForm) {
  // Strand along x at the origin, camera looking down -z: a pixel at height y sees
  //   integral e dt = axial * integral exp(-(y^2 + t^2) / w^2) dt over |t| <= sqrt(R^2 - y^2)
  //                 = axial * sqrt(pi) w erf(sqrt(R^2 - y^2) / w) exp(-y^2 / w^2),
  // which is sqrt(pi) w exp(-r0^2 / w^2) * axial up to the cut-off's erf (within 1% for
  // r0 < 0.7 R at tau = 1e-3). Pixels are box-filtered, so the expectation is averaged over
  // the pixel's footprint.
  const Scene scene = orthographicStrandScene(8);
  const DischargeSettings& d = scene.discharge;
  const auto g = buildGlowScene(scene);
  ASSERT_TRUE(g.render->glow);
  const Film film = renderFilm(g.render, 1024, rendererOptions(scene.render));

  const double w = d.rootWidth, R = w * std::sqrt(std::log(1.0 / d.cutoff));
  const Rgb colour = g.field->colour(0);
  auto truncated = [&](double y) {
    return std::abs(y) >= R ? 0.0
                            : std::sqrt(kPi) * w * std::erf(std::sqrt(R * R - y * y) / w) * std::exp(-y * y / (w * w));
  };
  auto untruncated = [&](double y) { return std::sqrt(kPi) * w * std::exp(-y * y / (w * w)); };
  std::vector<double> gx, gw;
  gaussLegendre(48, gx, gw);
  const double pixel = scene.camera.ortho_height / scene.render.height;
  int compared = 0;
  for (int j = 0; j < film.height(); ++j) {
    const double yTop = 0.5 * scene.camera.ortho_height - j * pixel;
    double exact = 0.0, plain = 0.0;
    for (size_t q = 0; q < gx.size(); ++q) {
      const double y = yTop - pixel * 0.5 * (gx[q] + 1.0);
      exact += 0.5 * gw[q] * truncated(y);
      plain += 0.5 * gw[q] * untruncated(y);
    }
    const double yCentre = yTop - 0.5 * pixel;
    const double nearest = std::abs(yCentre) - 0.5 * pixel, farthest = std::abs(yCentre) + 0.5 * pixel;
    for (int i = 0; i < film.width(); ++i) {
      const Rgb L = film.mean(i, j);
      for (int c = 0; c < 3; ++c) {
        const double expected = axialEmission(d) * colour[c] * exact;
        if (farthest < R) {
          // Inside the active region: within 1%.
          EXPECT_NEAR(L[c], expected, 0.01 * expected) << "row " << j << " channel " << c;
        } else if (nearest > R) {
          EXPECT_EQ(L[c], 0.0) << "row " << j;
        } else {
          // The cut-off r = R crosses the pixel: the pixel's jittered rays estimate how much of
          // it is inside, a discontinuity no line sampler can smooth; looser.
          EXPECT_NEAR(L[c], expected, 0.1 * expected) << "row " << j << " channel " << c;
        }
        if (farthest < 0.7 * R && colour[c] > 0.0) {
          EXPECT_NEAR(L[c], axialEmission(d) * colour[c] * plain, 0.01 * axialEmission(d) * colour[c] * plain);
          ++compared;
        }
      }
    }
  }
  EXPECT_GT(compared, 30);
}

// A straight strand at height h over a diffuse floor, seen from straight above.
Scene stripOverFloor(int size) {
  Scene scene;
  scene.camera.projection = Projection::Orthographic;
  scene.camera.position = Vec3(0, 3, 0);
  scene.camera.target = Vec3(0, 0, 0);
  scene.camera.up = Vec3(0, 0, -1);
  scene.camera.ortho_height = 2.0;
  scene.render.width = scene.render.height = size;
  scene.render.max_depth = 1;  // the floor's direct light: the irradiance of the test
  scene.discharge = constantStrandSettings(0.03);
  scene.strands.push_back(ExplicitStrand{straightCurve(Vec3(-0.5, 0.3, 0), Vec3(0.5, 0.3, 0))});
  scene.meshes.push_back(testing::sceneMesh("floor", PlaneMesh{Vec2(4, 4), 0}, DiffuseMaterial{Rgb(0.6)}));
  return scene;
}

// E(p) = integral over the active region of e(x) cos(theta_p) / |x - p|^2 dV, by Gauss-Legendre
// in (s, r, phi) with dV = r dr dphi ds (straight strand): independent of the renderer's code.
double quadratureIrradiance(const DischargeSettings& d, const Vec3& p, double height) {
  const double w = d.rootWidth, R = w * std::sqrt(std::log(1.0 / d.cutoff));
  std::vector<double> gx, gw;
  gaussLegendre(24, gx, gw);
  double sum = 0.0;
  for (size_t a = 0; a < gx.size(); ++a) {
    const double x = 0.5 * gx[a];  // s over [-0.5, 0.5]
    for (size_t b = 0; b < gx.size(); ++b) {
      const double r = 0.5 * R * (gx[b] + 1.0);
      const double e = axialEmission(d) * std::exp(-r * r / (w * w));
      for (size_t c = 0; c < gx.size(); ++c) {
        const double phi = kPi * (gx[c] + 1.0);
        const Vec3 q(x, height + r * std::cos(phi), r * std::sin(phi));
        const Vec3 v = q - p;
        const double dist2 = glm::dot(v, v);
        const double cosTheta = v.y / std::sqrt(dist2);
        sum += gw[a] * 0.5 * gw[b] * 0.5 * R * gw[c] * kPi * e * r * std::max(cosTheta, 0.0) / dist2;
      }
    }
  }
  return sum;
}

struct StrategyEstimate {
  double mean = 0.0;
  double standardError = 0.0;
};

TEST(GlowLighting, FloorIrradianceMatchesQuadratureAndStrategiesAgree) {
  const int size = 16;
  const Scene scene = stripOverFloor(size);
  const auto g = buildGlowScene(scene);
  const DischargeSettings& d = scene.discharge;
  const double albedo = 0.6;
  const Rgb colour = g.field->colour(0);
  // Pixels whose camera ray passes the strand far outside its active region, so they hold only
  // reflected light: L = albedo / pi * E(p) * colour.
  std::vector<std::pair<int, int>> pixels;
  for (int j = 0; j < size; ++j)
    for (int i = 2; i < size - 2; ++i) {
      const double z = -1.0 + (j + 0.5) * 2.0 / size;  // image rows run along +z (up = -z)
      if (std::abs(z) > 0.25 && std::abs(z) < 0.8) pixels.push_back({i, j});
    }
  ASSERT_GT(pixels.size(), 50u);
  // Expected value at each pixel: E averaged over its footprint (3 x 3 Gauss points).
  std::vector<double> expectations;
  for (const auto& [i, j] : pixels) {
    const double px = 2.0 / size;
    const double x0 = -1.0 + i * px, z0 = -1.0 + j * px;
    const double gp[3] = {0.5 - 0.5 * std::sqrt(0.6), 0.5, 0.5 + 0.5 * std::sqrt(0.6)};
    const double gwt[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
    double E = 0.0;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        E += gwt[a] * gwt[b] * quadratureIrradiance(d, Vec3(x0 + gp[a] * px, 0.0, z0 + gp[b] * px), 0.3);
    expectations.push_back(luminance(albedo / kPi * E * colour));
  }

  StrategyEstimate estimates[3];
  const LightStrategy strategies[3] = {LightStrategy::Mis, LightStrategy::LightOnly, LightStrategy::BsdfOnly};
  for (int k = 0; k < 3; ++k) {
    RendererOptions options = rendererOptions(scene.render);
    options.integrator.lightStrategy = strategies[k];
    const Film film = renderFilm(g.render, 256, options);
    double sum = 0.0, var = 0.0;
    for (size_t p = 0; p < pixels.size(); ++p) {
      const auto [i, j] = pixels[p];
      const double expected = expectations[p];
      const double measured = luminance(film.mean(i, j));
      if (strategies[k] != LightStrategy::BsdfOnly) {
        EXPECT_NEAR(measured, expected, 4.0 * std::sqrt(film.varianceOfMean(i, j)) + 5e-3 * expected) << i << "," << j;
      }
      sum += measured / expected;
      var += film.varianceOfMean(i, j) / (expected * expected);
    }
    estimates[k].mean = sum / pixels.size();
    estimates[k].standardError = std::sqrt(var) / pixels.size();
    // Over all the pixels, the mean ratio to the quadrature is 1 within 2% for the strategies
    // that sample the light (BSDF sampling alone is far noisier: checked against them below).
    if (strategies[k] != LightStrategy::BsdfOnly) {
      EXPECT_NEAR(estimates[k].mean, 1.0, 0.02) << "strategy " << k;
    }
    std::printf("strategy %d: mean ratio to quadrature %.5f +- %.5f\n", k, estimates[k].mean, estimates[k].standardError);
  }
  for (int a = 0; a < 3; ++a)
    for (int b = a + 1; b < 3; ++b) {
      const double se = std::hypot(estimates[a].standardError, estimates[b].standardError);
      EXPECT_LT(std::abs(estimates[a].mean - estimates[b].mean), 3.0 * se)
          << "strategies " << a << " and " << b << ": " << estimates[a].mean << " vs " << estimates[b].mean
          << " (standard errors " << estimates[a].standardError << ", " << estimates[b].standardError << ")";
    }
  // The point of light sampling: MIS is much less noisy than BSDF sampling alone.
  EXPECT_LT(estimates[0].standardError, 0.5 * estimates[2].standardError);
}

TEST(TruncatedNormal, SamplesMatchTheDensityByChiSquare) {
  struct Config {
    double a, b, mu, sigma;
  };
  const Config configs[] = {{-1, 1, 0, 0.2}, {-1, 3, 0.5, 0.05}, {2, 3, 0, 0.4}, {-5, -4, 0, 0.3}, {0, 1, 0.5, 50}};
  for (const Config& c : configs) {
    const TruncatedNormal density(c.a, c.b, c.mu, c.sigma);
    const int bins = 40, n = 100000;
    std::vector<double> observed(bins, 0.0), expected(bins, 0.0);
    Pcg32 rng(4);
    for (int i = 0; i < n; ++i) {
      const double t = density.sample(rng.nextDouble());
      ASSERT_GE(t, c.a);
      ASSERT_LE(t, c.b);
      observed[std::min(bins - 1, static_cast<int>((t - c.a) / (c.b - c.a) * bins))] += 1.0;
    }
    double total = 0.0;
    for (int k = 0; k < bins; ++k) {
      // Simpson on each bin.
      const double lo = c.a + (c.b - c.a) * k / bins, hi = c.a + (c.b - c.a) * (k + 1) / bins;
      double sum = 0.0;
      const int m = 64;
      for (int q = 0; q <= m; ++q) {
        const double wq = (q == 0 || q == m) ? 1.0 : (q % 2 ? 4.0 : 2.0);
        sum += wq * density.pdf(lo + (hi - lo) * q / m);
      }
      expected[k] = sum * (hi - lo) / (3.0 * m) * n;
      total += expected[k];
    }
    EXPECT_NEAR(total, n, 1e-6 * n);
    const auto r = testing::chiSquareTest(observed, expected);
    EXPECT_GT(r.pValue, 0.002) << c.a << " " << c.b << " " << c.mu << " " << c.sigma << ": " << r.describe();
  }
  for (double p : {1e-300, 1e-12, 0.01, 0.3, 0.5, 0.9, 1.0 - 1e-10})
    EXPECT_NEAR(normalCdf(inverseNormalCdf(p)), p, 1e-12 * std::max(p, 1e-3)) << p;
}

TEST(GlowBounds, ACapsulesIntervalIsWhereTheRayIsWithinItsRadiusOfTheChord) {
  // rayCapsuleInterval against its definition, point by point along the ray: t is in [t0, t1]
  // exactly where |x(t) - chord| <= radius (the capsule is convex, so that set is one interval).
  // Rays from anywhere: through the middle, through an end sphere only, along the axis, and
  // missing; origins inside and outside.
  Pcg32 rng(5);
  int entered = 0, missed = 0;
  for (int i = 0; i < 3000; ++i) {
    auto point = [&](double scale) {
      return Vec3(2.0 * rng.nextDouble() - 1.0, 2.0 * rng.nextDouble() - 1.0, 2.0 * rng.nextDouble() - 1.0) * scale;
    };
    SegmentCapsule cap{point(1.0), point(1.0), 0.05 + 0.5 * rng.nextDouble()};
    if (i % 10 == 0) cap.b = cap.a;  // a sphere
    Vec3 target = glm::mix(cap.a, cap.b, 1.4 * rng.nextDouble() - 0.2) + point(cap.radius);
    Vec3 origin = target + point(3.0);
    if (i % 7 == 0 && glm::length(cap.b - cap.a) > 0.0) {  // along the axis, off it by up to 1.5 r
      const Vec3 axis = glm::normalize(cap.b - cap.a);
      const Vec3 side = glm::normalize(glm::cross(axis, glm::normalize(point(1.0))));
      origin = cap.a - 2.0 * axis + side * (1.5 * cap.radius * rng.nextDouble());
      target = origin + axis;
    }
    const Ray ray{origin, glm::normalize(target - origin), kInfinity};
    double t0 = 0.0, t1 = 0.0;
    const bool hit = rayCapsuleInterval(ray, cap, t0, t1);
    (hit ? entered : missed)++;
    for (int k = 0; k <= 400; ++k) {
      const double t = 8.0 * k / 400.0;
      const double margin = distanceToSegment(ray.at(t), cap.a, cap.b) - cap.radius;
      if (std::abs(margin) < 1e-9) continue;  // on the surface: either answer
      const bool inside = margin < 0.0;
      const bool inInterval = hit && t >= t0 - 1e-9 && t <= t1 + 1e-9;
      ASSERT_EQ(inside, inInterval) << "case " << i << " t " << t << " interval " << hit << " [" << t0 << ", " << t1
                                    << "] margin " << margin;
    }
  }
  EXPECT_GT(entered, 1000);
  EXPECT_GT(missed, 300);
}

TEST(GlowLineSampler, DensityOfOwnedSamplesIsWhatLightSamplingAssumes) {
  // The MIS weights of light sampling evaluate lineSamplingPdf for a point: it must be the
  // density with which the line integral's per-crossing sampling (with the ownership rule)
  // lands there. A curved strand seen along a ray that crosses several of its capsules.
  Scene scene;
  DischargeSettings d = constantStrandSettings(0.04);
  scene.discharge = d;
  scene.strands.push_back(
      ExplicitStrand{CubicBezier{{Vec3(-0.6, 0, 0), Vec3(-0.2, 0.3, 0.1), Vec3(0.2, -0.3, -0.1), Vec3(0.6, 0.05, 0)}}});
  scene.render.width = scene.render.height = 4;
  const auto g = buildGlowScene(scene);
  const GlowAccel& accel = g.render->glow->accel();
  const Ray ray{Vec3(-0.8, 0.02, 0.5), glm::normalize(Vec3(1.4, 0.0, -1.0)), kInfinity};
  RayCrossings rayCrossings;
  rayCrossings.find(accel, ray, kInfinity);
  const std::span<const SegmentCrossing> crossings = rayCrossings.crossings();
  ASSERT_GE(crossings.size(), 2u);
  double lo = kInfinity, hi = 0.0;
  for (const auto& c : crossings) {
    lo = std::min(lo, c.t0);
    hi = std::max(hi, c.t1);
  }
  const int bins = 50, n = 200000;
  std::vector<double> observed(bins, 0.0), expected(bins, 0.0);
  Pcg32 rng(8);
  for (size_t k = 0; k < crossings.size(); ++k) {
    const SegmentCrossing& c = crossings[k];
    const CrossingDensity density = segmentLineDensity(*g.field, rayCrossings, k, {});  // as an MIS-weighted ray
    if (density.empty()) continue;
    for (int i = 0; i < n; ++i) {
      const double t = density.sample(rng.nextDouble());
      if (!ownsPoint(c, crossings, t)) continue;
      observed[std::min(bins - 1, static_cast<int>((t - lo) / (hi - lo) * bins))] += 1.0;
    }
  }
  for (int k = 0; k < bins; ++k) {
    const int m = 200;
    double sum = 0.0;
    for (int q = 0; q < m; ++q) {
      const double t = lo + (hi - lo) * (k + (q + 0.5) / m) / bins;
      sum += lineSamplingPdf(*g.field, accel, 0, ray, t);
    }
    expected[k] = sum / m * (hi - lo) / bins * n;
  }
  const auto r = testing::chiSquareTest(observed, expected);
  EXPECT_GT(r.pValue, 0.001) << r.describe();
}

// The line integral along `ray` over n stratified numbers (i + 1/2) / n: its mean, and the
// relative spread of one sample's estimate.
struct LineEstimate {
  double mean = 0.0, spread = 0.0;
};
LineEstimate stratifiedLineIntegral(const GlowLight& light, const Ray& ray, int n) {
  double sum = 0.0, sumSq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double v = light.lineIntegral(ray, kInfinity, (i + 0.5) / n)[0];
    sum += v;
    sumSq += v * v;
  }
  const double mean = sum / n;
  return {mean, mean > 0.0 ? std::sqrt(std::max(0.0, sumSq / n - mean * mean)) / mean : 0.0};
}

TEST(GlowLineSampler, AStraightChannelSeenAcrossIsNearlyNoiseFreePerSample) {
  // Across a straight strand of constant width the emission along a ray is the sampler's own
  // Gaussian (crossing_density.h), so one sample's estimate of the line integral is nearly the
  // integral itself: sqrt(pi) w exp(-y^2 / w^2) erf(sqrt(R^2 - y^2) / w) axial (as in the
  // orthographic test above), with a relative spread per sample of about the square root of the
  // small defensive fraction (truncated_normal.h). Rays at a joint of two segments (x = 0, where
  // their capsules overlap) and inside one; at heights up to 0.9 R.
  Scene scene = orthographicStrandScene(4);
  const DischargeSettings& d = scene.discharge;
  const auto g = buildGlowScene(scene);
  const GlowLight& light = *g.render->glow;
  const double w = d.rootWidth, R = w * std::sqrt(std::log(1.0 / d.cutoff));
  const double colour = g.field->colour(0)[0];
  for (double x : {0.0, 0.01, 0.125})
    for (double yOverR : {0.0, 0.3, 0.6, 0.9}) {
      const double y = yOverR * R;
      const Ray ray{Vec3(x, y, 5), Vec3(0, 0, -1), kInfinity};
      const double exact = axialEmission(d) * colour * std::sqrt(kPi) * w * std::exp(-y * y / (w * w)) *
                           std::erf(std::sqrt(R * R - y * y) / w);
      const auto [mean, spread] = stratifiedLineIntegral(light, ray, 4096);
      SCOPED_TRACE("x " + std::to_string(x) + ", y / R " + std::to_string(yOverR));
      EXPECT_NEAR(mean, exact, 2e-3 * exact);
      EXPECT_LT(spread, 0.05);  // 17% with the defensive mixture of a bent strand's 0.1
    }
}

TEST(GlowLineSampler, ARayThroughAStrandsFlatEndIsNearlyNoiseFreePerSample) {
  // The glow is cut flat at a strand's end (GlowField::tubePoint), so a ray crossing the end
  // plane sees only part of the Gaussian: x(t) = (1 - delta + a t, y, -c t) meets the strand along
  // x in [-1, 1] up to t = delta / a, and
  //   integral e dt = axial e^(-y^2/w^2) (w / c) (sqrt(pi) / 2) [erf(c t1 / w) - erf(c t0 / w)],
  //   t0 = -sqrt(R^2 - y^2) / c, t1 = min(-t0, delta / a).
  // The line sampler aims its Gaussian only between the end planes (crossing_density.h); one
  // aimed at the whole capsule wastes the samples past the plane, and each sample's estimate is
  // then either 0 or the integral over the mass it hit: a spread of 25-260% on these rays
  // (measured by aiming at the whole capsule).
  Scene scene = orthographicStrandScene(4);
  const DischargeSettings& d = scene.discharge;
  const auto g = buildGlowScene(scene);
  const GlowLight& light = *g.render->glow;
  ASSERT_TRUE(g.field->strand(0).endPlanes[1].boundsGlow);  // the end at x = 1
  const double w = d.rootWidth, R = w * std::sqrt(std::log(1.0 / d.cutoff));
  const double axial = axialEmission(d) * g.field->colour(0)[0];
  for (double angle : {0.3, 0.8, 1.4})  // from the strand's axis
    for (double deltaOverR : {-0.3, 0.0, 0.4})
      for (double yOverR : {0.0, 0.5}) {
        const double a = std::cos(angle), c = std::sin(angle), y = yOverR * R, delta = deltaOverR * R;
        const Vec3 through(1.0 - delta, y, 0.0), direction(a, 0.0, -c);
        const Ray ray{through - 3.0 * direction, direction, kInfinity};
        const double t0 = -std::sqrt(R * R - y * y) / c, t1 = std::min(-t0, delta / a);
        const double exact = t1 <= t0 ? 0.0
                                       : axial * std::exp(-y * y / (w * w)) * (w / c) * 0.5 * std::sqrt(kPi) *
                                             (std::erf(c * t1 / w) - std::erf(c * t0 / w));
        const auto [mean, spread] = stratifiedLineIntegral(light, ray, 4096);
        SCOPED_TRACE("angle " + std::to_string(angle) + ", delta / R " + std::to_string(deltaOverR) + ", y / R " +
                     std::to_string(yOverR));
        if (exact == 0.0) {
          EXPECT_EQ(mean, 0.0);
          continue;
        }
        EXPECT_NEAR(mean, exact, 2e-3 * exact);
        EXPECT_LT(spread, 0.05);
      }
}

TEST(GlowLineSampler, AStrandAlongItsEndPlaneIsNotAimedInFrontOfIt) {
  // A strand whose control points all lie in front of its start plane, yet whose body runs along
  // that plane 0.002 in front of it, so it lights the ray past the plane: the sampler must not aim
  // its Gaussian only in front there (GlowStrand::EndPlane::boundsGlow), or that light would be
  // left to the 0.1% defensive part, 1000x fireflies. The mean over stratified numbers against
  // Gauss-Legendre quadrature of the emission along the ray (GlowField's strandEmission, whatever
  // the sampler), and the spread over independent numbers: 0.004 here, 25 when aimed in front of
  // the plane anyway (measured by setting boundsGlow).
  Scene scene;
  scene.discharge = constantStrandSettings(0.03);
  scene.strands.push_back(
      ExplicitStrand{CubicBezier{{Vec3(0, 0, 0), Vec3(0.002, 0, 0), Vec3(0.002, 1, 0), Vec3(0.004, 1.2, 0)}}});
  scene.render.width = scene.render.height = 4;
  const auto g = buildGlowScene(scene);
  EXPECT_FALSE(g.field->strand(0).endPlanes[0].boundsGlow);
  const GlowLight& light = *g.render->glow;
  const Ray ray{Vec3(-0.5, 0.5, 0.01), Vec3(1, 0, 0), kInfinity};  // crosses the start plane x = 0 at the strand
  std::vector<double> gx, gw;
  gaussLegendre(8, gx, gw);
  double exact = 0.0, pastPlane = 0.0;
  constexpr int pieces = 800;  // t in [0.3, 0.7], the strand at t = 0.5; the cut-off r = R inside a piece
  for (int k = 0; k < pieces; ++k) {
    const double lo = 0.3 + 0.4 * k / pieces, h = 0.4 / pieces;
    for (size_t q = 0; q < gx.size(); ++q) {
      const double t = lo + h * 0.5 * (gx[q] + 1.0);
      const double e = 0.5 * h * gw[q] * g.field->strandEmission(0, ray.at(t))[0];
      exact += e;
      if (t < 0.5) pastPlane += e;
    }
  }
  ASSERT_GT(pastPlane, 0.2 * exact);  // the case is what it says: much of the light is past the plane
  EXPECT_NEAR(stratifiedLineIntegral(light, ray, 1 << 16).mean, exact, 0.01 * exact);
  constexpr int n = 1 << 16;
  Pcg32 rng(9);
  double sum = 0.0, sumSq = 0.0;
  for (int i = 0; i < n; ++i) {
    const double v = light.lineIntegral(ray, kInfinity, rng.nextDouble())[0];
    sum += v;
    sumSq += v * v;
  }
  const double mean = sum / n, spread = std::sqrt(std::max(0.0, sumSq / n - mean * mean)) / mean;
  std::printf("[ sample] a ray past the start plane of a strand along it: spread per sample %.3f\n", spread);
  EXPECT_LT(spread, 0.1);
}

TEST(GlowFeatures, CameraRaysIntoTheGlowStoreTheLevelSetNormalAndZeroAlbedo) {
  // Orthographic view of a straight strand in front of a white wall: pixels whose ray enters
  // the active region hold albedo 0, the level-set normal (facing the camera on the axis) and
  // the distance to r = R; the others the wall's albedo and normal.
  Scene scene = orthographicStrandScene(4);
  Transform wall;
  wall.translate = Vec3(0, 0, -1);
  wall.rotate_deg = Vec3(90, 0, 0);  // the plane's +y normal turned to +z
  scene.meshes.push_back(testing::sceneMesh("wall", PlaneMesh{Vec2(10, 10), 0}, DiffuseMaterial{Rgb(0.9)}, wall));
  const auto g = buildGlowScene(scene);
  const FilmBuffers b = renderFilm(g.render, 4, rendererOptions(scene.render)).resolve();
  const double R = 0.05 * std::sqrt(std::log(1000.0));
  for (int j = 0; j < 40; ++j) {
    const double y = 0.2 - (j + 0.5) * 0.01;
    const size_t i = static_cast<size_t>(j) * 4 + 1;
    if (std::abs(y) < R - 0.006) {
      EXPECT_EQ(b.albedo[3 * i], 0.0f) << j;
      // Normal of the cylinder r = R at height y: (0, y/R, sqrt(1 - y^2/R^2)), averaged over the
      // pixel; depth 5 - sqrt(R^2 - y^2).
      EXPECT_NEAR(b.normal[3 * i + 1], y / R, 0.05) << j;
      EXPECT_GT(b.normal[3 * i + 2], 0.0f) << j;
      EXPECT_NEAR(b.depth[i], 5.0 - std::sqrt(R * R - y * y), 0.01) << j;
    } else if (std::abs(y) > R + 0.006) {
      EXPECT_NEAR(b.albedo[3 * i], 0.9f, 1e-6) << j;
      EXPECT_NEAR(b.normal[3 * i + 2], 1.0f, 1e-6) << j;
      EXPECT_NEAR(b.depth[i], 6.0f, 1e-4) << j;
    }
  }
}

TEST(GlowFeatures, ObliqueRaysFindTheActiveRegionsEntryWhereverTheyMeetIt) {
  // The level-set trace against the closed form: a straight strand of constant width is the
  // cylinder r = R between its end planes. Rays from all sides at every angle to the axis (head
  // on to nearly grazing, where sphere tracing alone crawls), aimed to pass within R of the axis
  // away from the ends: each must report the cylinder's entry, r within the trace's tolerance
  // (1e-3 R) of R, at the analytic distance.
  Scene scene = orthographicStrandScene(4);
  const auto g = buildGlowScene(scene);
  const GlowLight& light = *g.render->glow;
  const double R = 0.05 * std::sqrt(std::log(1000.0));
  ASSERT_NEAR(g.field->activeRadius(0, 1.0), R, 1e-12);
  Pcg32 rng(21);
  RayCrossings crossings;
  int traced = 0;
  for (int i = 0; i < 4000; ++i) {
    // A point inside the cylinder near the middle, and a direction at angle theta to the axis.
    const double cosTheta = 2.0 * rng.nextDouble() - 1.0, phi = 2.0 * kPi * rng.nextDouble();
    const double sinTheta = std::sqrt(1.0 - cosTheta * cosTheta);
    if (sinTheta < 0.05) continue;  // along the axis the ray enters through an end plane
    const Vec3 d(cosTheta, sinTheta * std::cos(phi), sinTheta * std::sin(phi));
    const double aim = R * std::sqrt(rng.nextDouble()), psi = 2.0 * kPi * rng.nextDouble();
    const Vec3 inside(0.4 * (2.0 * rng.nextDouble() - 1.0), aim * std::cos(psi), aim * std::sin(psi));
    const Ray ray{inside - 3.0 * d, d, kInfinity};
    // Entry of the infinite cylinder y^2 + z^2 = R^2: |o_perp + t d_perp|^2 = R^2, smaller root.
    const Vec2 o(ray.origin.y, ray.origin.z), v(d.y, d.z);
    const double a = glm::dot(v, v), b = glm::dot(o, v), c = glm::dot(o, o) - R * R;
    const double entry = (-b - std::sqrt(b * b - a * c)) / a;
    if (!(entry > 0.1) || std::abs(ray.at(entry).x) > 0.9) continue;  // not through the side
    crossings.find(light.accel(), ray, kInfinity);
    const std::optional<GlowSurfaceHit> hit = traceActiveRegion(light, crossings);
    ASSERT_TRUE(hit) << "ray " << i << " at sin theta " << sinTheta << " missed the channel";
    const Vec3 x = ray.at(hit->t);
    const double r = std::sqrt(x.y * x.y + x.z * x.z);
    EXPECT_NEAR(r, R, 1.001e-3 * R) << "ray " << i << " at sin theta " << sinTheta;
    // r changes along the ray at rate sin theta times the cosine of the angle to the radial
    // direction, so the distance error is the radial error over that rate.
    const double rate = std::abs(glm::dot(Vec2(ray.at(entry).y, ray.at(entry).z) / R, v));
    EXPECT_NEAR(hit->t, entry, 1.001e-3 * R / rate + 1e-9) << "ray " << i;
    ++traced;
  }
  EXPECT_GT(traced, 2000);
}

TEST(GlowFeatures, OnABentWideningStrandTheTraceStopsAtTheFirstEntryAMarchFinds) {
  // Where the Newton steps' convexity does not hold (a bent strand whose channel widens along s),
  // the trace against a brute-force march of the region itself: x is inside where the strand
  // emits (GlowField::strandEmission, zero outside r <= R(s) and beyond the end planes). Steps of
  // R/20 bracket the first entry, bisection finds it; the trace must stop there, within its own
  // tolerance (|f| <= 1e-3 R, checked at 2e-3 of the largest R): never past it (points inside by
  // more than that before the hit: a stepped-over entry) and never well before it.
  Scene scene;
  DischargeSettings d = testing::constantStrandSettings(0.03);
  d.diffusion = 40.0;  // w^2 grows by 4D/v along s: the radius by about 1.8
  scene.discharge = d;
  scene.strands.push_back(
      ExplicitStrand{CubicBezier{{Vec3(-0.6, 0, 0), Vec3(-0.2, 0.5, 0.1), Vec3(0.2, -0.5, -0.1), Vec3(0.6, 0.05, 0)}}});
  scene.render.width = scene.render.height = 4;
  const auto g = buildGlowScene(scene);
  const GlowField& field = *g.field;
  const GlowLight& light = *g.render->glow;
  const double length = field.strand(0).curve.length();
  const double R0 = field.activeRadius(0, 0.0), R1 = field.activeRadius(0, length);
  std::printf("[ level set ] active radius %.4f at the root, %.4f at the tip\n", R0, R1);
  ASSERT_GT(R1, 1.5 * R0) << "the test needs a widening channel";
  auto inside = [&](double t, const Ray& ray) { return luminance(field.strandEmission(0, ray.at(t))) > 0.0; };
  auto levelSet = [&](const Vec3& x) {  // r - R(s), or the distance past an end plane where larger
    const StrandCurve& curve = field.strand(0).curve;
    const CurvePoint p = field.closestPoint(0, x);
    double f = p.distance - field.activeRadius(0, p.s);
    if (p.t <= 0.0) f = std::max(f, glm::dot(x - p.position, -curve.unitTangent(0.0)));
    if (p.t >= 1.0) f = std::max(f, glm::dot(x - p.position, curve.unitTangent(1.0)));
    return f;
  };
  Pcg32 rng(17);
  RayCrossings crossings;
  int entries = 0, missed = 0;
  for (int i = 0; i < 600; ++i) {
    // Aimed at a point near the curve from 2 away, in any direction.
    const double s = length * (0.05 + 0.9 * rng.nextDouble());
    const Vec3 target = field.strand(0).curve.position(field.strand(0).curve.parameterAt(s)) +
                        Vec3(rng.nextDouble() - 0.5, rng.nextDouble() - 0.5, rng.nextDouble() - 0.5) * (2.0 * R1);
    const double z = 2.0 * rng.nextDouble() - 1.0, phi = 2.0 * kPi * rng.nextDouble();
    const Vec3 d(std::sqrt(1.0 - z * z) * std::cos(phi), std::sqrt(1.0 - z * z) * std::sin(phi), z);
    const Ray ray{target - 2.0 * d, d, kInfinity};
    crossings.find(light.accel(), ray, kInfinity);
    const std::optional<GlowSurfaceHit> hit = traceActiveRegion(light, crossings);
    const double dt = R0 / 20.0;
    double entry = -1.0;
    for (double t = 0.0; t < 4.0; t += dt)
      if (inside(t, ray)) {
        double lo = std::max(0.0, t - dt), hi = t;
        for (int k = 0; k < 60; ++k) (inside(0.5 * (lo + hi), ray) ? hi : lo) = 0.5 * (lo + hi);
        entry = hi;
        break;
      }
    if (entry <= 0.0) {
      // A grazing touch thinner than the march's step: the trace may find it, on the surface.
      if (hit) {
        EXPECT_LT(std::abs(levelSet(ray.at(hit->t))), 2e-3 * R1) << "ray " << i;
      }
      continue;
    }
    ++entries;
    if (!hit) {
      ++missed;
      continue;
    }
    // Past the entry, every point up to the hit is at most the tolerance inside (else the trace
    // stepped over the region); before it, the hit is within the tolerance of the surface.
    const double toleranceF = 2e-3 * R1;
    if (hit->t <= entry) {
      EXPECT_LE(levelSet(ray.at(hit->t)), toleranceF) << "ray " << i << ": stopped before the entry at " << entry;
    } else {
      for (int k = 0; k <= 20; ++k)
        EXPECT_GE(levelSet(ray.at(entry + (hit->t - entry) * k / 20.0)), -toleranceF)
            << "ray " << i << ": stepped over the entry at " << entry << " to " << hit->t;
    }
  }
  std::printf("[ level set ] %d rays entering the channel, %d missed\n", entries, missed);
  EXPECT_GT(entries, 200);
  EXPECT_LE(missed, entries / 100);  // a feature buffer: rare misses on bent segments show the floor
}

// The film's light-path split (PixelSample::emission): the emission is exactly what the camera
// sees of the glow, the rest is light the wall scatters, and the surface buffers see through the
// glow to the wall.
TEST(LightPathSplit, EmissionIsTheGlowTheCameraSeesAndTheSurfaceBuffersSeeThroughIt) {
  const Scene alone = orthographicStrandScene(4);
  Scene withWall = alone;
  Transform wall;
  wall.translate = Vec3(0, 0, -1);
  wall.rotate_deg = Vec3(90, 0, 0);
  withWall.meshes.push_back(testing::sceneMesh("wall", PlaneMesh{Vec2(10, 10), 0}, DiffuseMaterial{Rgb(0.9)}, wall));
  const auto a = buildGlowScene(alone), b = buildGlowScene(withWall);
  const FilmBuffers strand = renderFilm(a.render, 4, rendererOptions(alone.render)).resolve();
  const FilmBuffers lit = renderFilm(b.render, 4, rendererOptions(withWall.render)).resolve();
  const double R = 0.05 * std::sqrt(std::log(1000.0));
  int glowPixels = 0;
  for (size_t i = 0; i < strand.depth.size(); ++i) {
    const double y = 0.2 - (static_cast<double>(i / 4) + 0.5) * 0.01;
    for (int c = 0; c < 3; ++c) {
      const size_t k = 3 * i + c;
      EXPECT_EQ(strand.emission[k], strand.beauty[k]) << i;  // nothing to scatter the light
      // The camera's samples of the glow do not depend on what lies behind it.
      EXPECT_NEAR(lit.emission[k], strand.beauty[k], 1e-6 * strand.beauty[k]) << i;
      EXPECT_LE(lit.emission[k], lit.beauty[k] * (1.0f + 1e-6f)) << i;
      EXPECT_NEAR(lit.surfaceAlbedo[k], 0.9f, 1e-6) << i;
    }
    EXPECT_NEAR(lit.surfaceNormal[3 * i + 2], 1.0f, 1e-6) << i;
    EXPECT_NEAR(lit.surfaceDepth[i], 6.0f, 1e-4) << i;
    if (std::abs(y) > R + 0.006) {  // rays that miss the active region see no emission
      EXPECT_EQ(lit.emission[3 * i], 0.0f) << i;
      EXPECT_GT(lit.beauty[3 * i], 0.0f) << i;  // but the wall the glow lights
    } else if (std::abs(y) < R - 0.006) {
      ++glowPixels;
      EXPECT_GT(lit.emission[3 * i], 0.0f) << i;
      EXPECT_GT(lit.beauty[3 * i] - lit.emission[3 * i], 0.0f) << i;  // the wall behind the glow
    }
  }
  EXPECT_GT(glowPixels, 10);

  // Through glass the glow is still seen directly: with a pane between camera and strand, and no
  // other surface, everything the camera finds is emission.
  Scene behindGlass = alone;
  Transform pane;
  pane.translate = Vec3(0, 0, 2);
  pane.rotate_deg = Vec3(90, 0, 0);
  behindGlass.meshes.push_back(
      testing::sceneMesh("pane", PlaneMesh{Vec2(10, 10), 0}, DielectricMaterial{1.5, 0.0, Rgb(1.0)}, pane));
  const auto c = buildGlowScene(behindGlass);
  const FilmBuffers glass = renderFilm(c.render, 4, rendererOptions(behindGlass.render)).resolve();
  double seen = 0.0;
  for (size_t k = 0; k < glass.beauty.size(); ++k) {
    EXPECT_EQ(glass.emission[k], glass.beauty[k]) << k;
    seen += glass.emission[k];
  }
  EXPECT_GT(seen, 0.0);
}

TEST(GlowRobustness, ExtremeDischargeSettingsNeverGiveANonFinitePixel) {
  // Corners of the solver's stability sweep, raw explicit integrators with far too few steps,
  // widths from a micron to a metre, point-wise evaluation: every buffer stays finite.
  struct Corner {
    const char* name;
    void (*apply)(DischargeSettings&);
  };
  const Corner corners[] = {
      {"alpha 1e7", [](DischargeSettings& d) { d.ionization = IonizationSource::Direct; d.alpha0 = 1e7; d.kappa = 0; }},
      {"eta 1e7", [](DischargeSettings& d) { d.ionization = IonizationSource::Direct; d.eta = 1e7; }},
      {"beta P 1e9", [](DischargeSettings& d) { d.beta = 1e-6; d.ionDensity = 1e20; }},
      {"D 1e6", [](DischargeSettings& d) { d.diffusion = 1e6; }},
      {"w0 1e-6", [](DischargeSettings& d) { d.rootWidth = 1e-6; }},
      {"w0 1", [](DischargeSettings& d) { d.rootWidth = 1.0; }},
      {"raw euler 1 step", [](DischargeSettings& d) {
         d.ionization = IonizationSource::Direct; d.alpha0 = 1e5; d.eta = 3e5;
         d.solver.integrator = Integrator::ForwardEuler; d.solver.steps = 1; d.solver.policy = StabilityPolicy::Raw; }},
      {"raw rk4 2 steps pointwise", [](DischargeSettings& d) {
         d.ionization = IonizationSource::Direct; d.alpha0 = 1e4; d.solver.integrator = Integrator::RK4;
         d.solver.steps = 2; d.solver.policy = StabilityPolicy::Raw; d.solver.mode = EvaluationMode::PointWise; }},
      {"c_x 1e30", [](DischargeSettings& d) { d.intensityScale = 1e30; }},
  };
  for (const Corner& corner : corners) {
    Scene scene = testing::materialsScene(8, 6);
    scene.render.max_depth = 3;
    DischargeSettings d = constantStrandSettings(0.02);
    corner.apply(d);
    scene.discharge = d;
    scene.strands.push_back(ExplicitStrand{straightCurve(Vec3(-1, 0.8, 0.5), Vec3(1, 0.8, 0.5))});
    scene.strands.push_back(ExplicitStrand{straightCurve(Vec3(-0.8, 1.0, 0), Vec3(-0.8, 0.3, 0))});
    const auto g = buildGlowScene(scene);
    const Film film = renderFilm(g.render, 4, rendererOptions(scene.render));
    const FilmBuffers b = film.resolve();
    for (const auto* buffer : {&b.beauty, &b.albedo, &b.normal, &b.variance})
      for (float v : *buffer) ASSERT_TRUE(std::isfinite(v)) << corner.name << " " << (buffer - &b.beauty);
    EXPECT_EQ(film.rejectedSamples(), 0u) << corner.name;
  }
}

}  // namespace
}  // namespace glow
