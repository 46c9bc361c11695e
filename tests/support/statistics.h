#pragma once
// Statistics for goodness-of-fit tests: chi-square with expected counts merged until each bin
// expects at least 5 (the usual validity rule), and the chi-square upper quantile.
#include <cmath>
#include <vector>

namespace glow::test {

struct ChiSquareResult {
  double statistic = 0.0;
  int degrees_of_freedom = 0;
  double p_value = 1.0;
};

// Regularised upper incomplete gamma Q(a, x) by series / continued fraction (Numerical Recipes 6.2).
inline double upperIncompleteGammaQ(double a, double x) {
  if (x <= 0.0) return 1.0;
  const double lnPrefix = -x + a * std::log(x) - std::lgamma(a);
  if (x < a + 1.0) {
    double sum = 1.0 / a, term = sum;
    for (int n = 1; n < 100000; ++n) {
      term *= x / (a + n);
      sum += term;
      if (std::abs(term) < std::abs(sum) * 1e-15) break;
    }
    return 1.0 - sum * std::exp(lnPrefix);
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
  return std::exp(lnPrefix) * h;
}

// observed[i] counts, expected[i] expected counts (same total).
inline ChiSquareResult chiSquareTest(const std::vector<double>& observed, const std::vector<double>& expected) {
  ChiSquareResult r;
  double obs = 0.0, exp = 0.0;
  int bins = 0;
  auto flush = [&]() {
    r.statistic += (obs - exp) * (obs - exp) / exp;
    ++bins;
    obs = exp = 0.0;
  };
  for (size_t i = 0; i < observed.size(); ++i) {
    obs += observed[i];
    exp += expected[i];
    if (exp >= 5.0) flush();
  }
  if (exp > 0.0) {
    if (bins == 0) flush();
    else {  // fold the small remainder into a last bin
      r.statistic += (obs - exp) * (obs - exp) / exp;
      ++bins;
    }
  }
  r.degrees_of_freedom = bins - 1;
  r.p_value = r.degrees_of_freedom > 0 ? upperIncompleteGammaQ(0.5 * r.degrees_of_freedom, 0.5 * r.statistic) : 1.0;
  return r;
}

}  // namespace glow::test
