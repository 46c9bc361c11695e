#pragma once
// Pearson's chi-square goodness-of-fit test of sample counts against expected counts, the way
// pbrt-v3's and Mitsuba's sampling tests use it: bins with expected counts below 5 are pooled,
// and the p-value comes from the chi-square distribution with (bins - 1) degrees of freedom.
#include <algorithm>
#include <cmath>
#include <functional>
#include <numeric>
#include <string>
#include <vector>

#include "core/math.h"

namespace glow::testing {

// Regularised lower incomplete gamma P(a, x): series for x < a + 1, Lentz continued fraction
// otherwise (Numerical Recipes section 6.2).
inline double regularizedGammaP(double a, double x) {
  if (x <= 0.0) return 0.0;
  const double lnPrefix = -x + a * std::log(x) - std::lgamma(a);
  if (x < a + 1.0) {
    double sum = 1.0 / a, term = sum;
    for (int n = 1; n < 100000; ++n) {
      term *= x / (a + n);
      sum += term;
      if (std::abs(term) < std::abs(sum) * 1e-15) break;
    }
    return sum * std::exp(lnPrefix);
  }
  double b = x + 1.0 - a, c = 1e300, d = 1.0 / b, h = d;
  for (int i = 1; i < 100000; ++i) {
    const double an = -i * (i - a);
    b += 2.0;
    d = an * d + b;
    if (std::abs(d) < 1e-300) d = 1e-300;
    c = b + an / c;
    if (std::abs(c) < 1e-300) c = 1e-300;
    d = 1.0 / d;
    const double delta = d * c;
    h *= delta;
    if (std::abs(delta - 1.0) < 1e-15) break;
  }
  return 1.0 - std::exp(lnPrefix) * h;
}

struct ChiSquareResult {
  double statistic = 0.0;
  int degreesOfFreedom = 0;
  double pValue = 1.0;
  std::string describe() const {
    return "chi2 = " + std::to_string(statistic) + ", dof = " + std::to_string(degreesOfFreedom) +
           ", p = " + std::to_string(pValue);
  }
};

inline ChiSquareResult chiSquareTest(const std::vector<double>& observed, const std::vector<double>& expected,
                                     double minExpected = 5.0) {
  std::vector<size_t> order(observed.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return expected[a] < expected[b]; });
  ChiSquareResult r;
  double pooledObs = 0.0, pooledExp = 0.0;
  int bins = 0;
  for (size_t i : order) {
    if (expected[i] == 0.0) {
      // A sample where the pdf says none can land is a failure by itself.
      if (observed[i] > 0.0) r.statistic = kInfinity;
      continue;
    }
    if (expected[i] < minExpected) {
      pooledObs += observed[i];
      pooledExp += expected[i];
      continue;
    }
    r.statistic += sqr(observed[i] - expected[i]) / expected[i];
    ++bins;
  }
  if (pooledExp > 0.0) {
    r.statistic += sqr(pooledObs - pooledExp) / pooledExp;
    ++bins;
  }
  r.degreesOfFreedom = std::max(1, bins - 1);
  r.pValue = std::isinf(r.statistic) ? 0.0 : 1.0 - regularizedGammaP(0.5 * r.degreesOfFreedom, 0.5 * r.statistic);
  return r;
}

// A bin grid over the sphere, equal-area in (cos theta, phi), with the expected mass of each bin
// from Simpson integration of a pdf (solid-angle measure) over a fine sub-grid.
struct SphereHistogram {
  int thetaBins = 10, phiBins = 20;
  int bin(const Vec3& w) const {
    const double z = std::clamp(w.z, -1.0, 1.0);
    const int t = std::min(static_cast<int>((1.0 - z) * 0.5 * thetaBins), thetaBins - 1);
    double phi = std::atan2(w.y, w.x);
    if (phi < 0.0) phi += 2.0 * kPi;
    const int p = std::min(static_cast<int>(phi / (2.0 * kPi) * phiBins), phiBins - 1);
    return t * phiBins + p;
  }
  int size() const { return thetaBins * phiBins; }

  // Integral of pdf over each bin, d omega = sin theta d theta d phi, by adaptive 2D Simpson
  // (Mitsuba's chi-square test integrates the same way): each bin starts as 4 x 4 cells, and a
  // cell splits in four until its 3 x 3 Simpson estimate agrees with its children's to `tol`.
  // Needed because microfacet transmission near the horizon has a sharp, nearly singular peak.
  std::vector<double> integrate(const std::function<double(const Vec3&)>& pdf, double tol = 1e-6) const {
    auto f = [&](double theta, double phi) {
      const double st = std::sin(theta);
      return st * pdf(Vec3(st * std::cos(phi), st * std::sin(phi), std::cos(theta)));
    };
    std::vector<double> mass(size(), 0.0);
    const double dphi = 2.0 * kPi / phiBins;
    for (int t = 0; t < thetaBins; ++t) {
      // A hair inside the bin, so a pdf that jumps at the edge (the horizon) is evaluated on
      // this bin's side of it.
      const double eps = 1e-9;
      const double theta0 = std::acos(1.0 - 2.0 * t / thetaBins) + eps;
      const double theta1 = std::acos(1.0 - 2.0 * (t + 1) / thetaBins) - eps;
      for (int p = 0; p < phiBins; ++p) {
        double sum = 0.0;
        const int cells = 4;
        for (int i = 0; i < cells; ++i)
          for (int j = 0; j < cells; ++j) {
            const double a0 = theta0 + (theta1 - theta0) * i / cells, a1 = theta0 + (theta1 - theta0) * (i + 1) / cells;
            const double b0 = (p + static_cast<double>(j) / cells) * dphi, b1 = (p + static_cast<double>(j + 1) / cells) * dphi;
            sum += adaptiveSimpson(f, a0, a1, b0, b1, simpson(f, a0, a1, b0, b1), tol, 12);
          }
        mass[t * phiBins + p] = sum;
      }
    }
    return mass;
  }

 private:
  template <class F>
  static double simpson(const F& f, double a0, double a1, double b0, double b1) {
    const double am = 0.5 * (a0 + a1), bm = 0.5 * (b0 + b1);
    const double corners = f(a0, b0) + f(a0, b1) + f(a1, b0) + f(a1, b1);
    const double edges = f(am, b0) + f(am, b1) + f(a0, bm) + f(a1, bm);
    return (a1 - a0) * (b1 - b0) / 36.0 * (corners + 4.0 * edges + 16.0 * f(am, bm));
  }
  template <class F>
  static double adaptiveSimpson(const F& f, double a0, double a1, double b0, double b1, double whole, double tol,
                                int depth) {
    const double am = 0.5 * (a0 + a1), bm = 0.5 * (b0 + b1);
    const double q[4] = {simpson(f, a0, am, b0, bm), simpson(f, am, a1, b0, bm), simpson(f, a0, am, bm, b1),
                         simpson(f, am, a1, bm, b1)};
    const double children = q[0] + q[1] + q[2] + q[3];
    if (depth <= 0 || std::abs(children - whole) <= 15.0 * tol) return children + (children - whole) / 15.0;
    return adaptiveSimpson(f, a0, am, b0, bm, q[0], 0.25 * tol, depth - 1) +
           adaptiveSimpson(f, am, a1, b0, bm, q[1], 0.25 * tol, depth - 1) +
           adaptiveSimpson(f, a0, am, bm, b1, q[2], 0.25 * tol, depth - 1) +
           adaptiveSimpson(f, am, a1, bm, b1, q[3], 0.25 * tol, depth - 1);
  }
};

}  // namespace glow::testing
