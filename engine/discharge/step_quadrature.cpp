#include "discharge/step_quadrature.h"

#include <cmath>

#include "discharge/phi_functions.h"

namespace glow {

namespace {

// The rule on the given nodes: the Lagrange basis in monomials (the inverse of the transposed
// Vandermonde matrix, by Gauss-Jordan elimination in long double) and its integrals to the nodes.
StepRule makeRule(std::initializer_list<int> nodes) {
  StepRule rule;
  for (int index : nodes) rule.node[rule.size++] = index;
  const int n = rule.size;
  auto theta = [&](int i) { return static_cast<long double>(kStepNodeTheta[rule.node[i]]); };
  for (int i = 0; i < n; ++i) {
    // Solve sum_m c_m theta_j^m = delta_ij for c.
    long double a[kStepNodes][kStepNodes + 1] = {};
    for (int j = 0; j < n; ++j) {
      long double power = 1.0L;
      for (int m = 0; m < n; ++m, power *= theta(j)) a[j][m] = power;
      a[j][n] = j == i ? 1.0L : 0.0L;
    }
    for (int col = 0; col < n; ++col) {
      int pivot = col;
      for (int r = col + 1; r < n; ++r)
        if (std::fabs(a[r][col]) > std::fabs(a[pivot][col])) pivot = r;
      for (int m = 0; m <= n; ++m) std::swap(a[col][m], a[pivot][m]);
      for (int r = 0; r < n; ++r) {
        if (r == col) continue;
        const long double f = a[r][col] / a[col][col];
        for (int m = col; m <= n; ++m) a[r][m] -= f * a[col][m];
      }
    }
    for (int m = 0; m < n; ++m) rule.lagrange[i][m] = static_cast<double>(a[m][n] / a[m][m]);
  }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      long double sum = 0.0L, power = theta(j);
      for (int m = 0; m < n; ++m, power *= theta(j)) sum += rule.lagrange[i][m] * power / (m + 1);
      rule.cumulative[j][i] = static_cast<double>(sum);
    }
  for (int i = 0; i < n; ++i) rule.weight[i] = rule.cumulative[n - 1][i];
  for (int i = 0; i < n; ++i) {
    long double factorial = 1.0L;
    for (int j = 0; j < kWeightSeriesTerms; ++j, factorial *= j) {
      long double sum = 0.0L;
      for (int m = 0; m < n; ++m) sum += rule.lagrange[i][m] / static_cast<long double>(m + j + 1);
      rule.weightSeries[i][j] = static_cast<double>(sum / factorial);
    }
  }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      rule.deviation[j][i] = static_cast<double>(static_cast<long double>(rule.cumulative[j][i]) -
                                                 theta(j) * static_cast<long double>(rule.weight[i]));
  return rule;
}

// M_m(z) = integral_0^1 e^{z theta} theta^m dtheta for m < count and z <= -2, by the recurrence
// M_m = (e^z - m M_{m-1}) / z from M_0 = phi1(z), stable there (each step scales errors by m/|z|).
// Nearer zero the weights come from their power series (StepRule::weightSeries) instead.
void moments(double z, int count, double* out) {
  const double ez = std::exp(z);
  out[0] = phi1(z);
  for (int m = 1; m < count; ++m) out[m] = (ez - m * out[m - 1]) / z;
}

// Terms of the series that reach 1e-17 at |z|: |z|^N / N! below it.
int seriesTermsFor(double magnitude) {
  if (magnitude < 0.25) return 12;
  if (magnitude < 1.0) return 18;
  return kWeightSeriesTerms;
}

}  // namespace

const StepRule& StepRule::fine() {
  static const StepRule rule = makeRule({0, 1, 2, 3, 4});
  return rule;
}

const StepRule& StepRule::coarse() {
  static const StepRule rule = makeRule({0, 1, 3, 4});
  return rule;
}

void StepRule::integrateToNodes(const double* f, double* out) const {
  for (int j = 0; j < size; ++j) {
    double sum = 0.0;
    for (int i = 0; i < size; ++i) sum += cumulative[j][i] * f[i];
    out[j] = sum;
  }
}

double StepRule::integrateWithDeviations(const double* f, double* out) const {
  double integral = f[0];
  for (int i = 1; i < size; ++i) integral += weight[i] * (f[i] - f[0]);
  for (int j = 0; j < size; ++j) {
    double sum = 0.0;
    for (int i = 1; i < size; ++i) sum += deviation[j][i] * (f[i] - f[0]);
    out[j] = sum;
  }
  return integral;
}

double StepRule::interpolate(const double* f, double theta) const {
  double sum = 0.0;
  for (int i = 0; i < size; ++i) {
    double basis = 0.0, power = 1.0;
    for (int m = 0; m < size; ++m, power *= theta) basis += lagrange[i][m] * power;
    sum += basis * f[i];
  }
  return sum;
}

double StepRule::integrateTo(const double* f, double theta) const {
  double sum = 0.0;
  for (int i = 0; i < size; ++i) {
    double basis = 0.0, power = theta;
    for (int m = 0; m < size; ++m, power *= theta) basis += lagrange[i][m] * power / (m + 1);
    sum += basis * f[i];
  }
  return sum;
}

void StepRule::exponentialWeights(double z, double* w) const {
  // For z > 0, integral_0^1 e^{z theta} l_i(theta) = e^z integral_0^1 e^{-z u} l_i(1 - u) du, and
  // l_i(1 - u) = l_{n-1-i}(u) on symmetric nodes: the weights at -z, mirrored.
  const bool mirrored = z > 0.0;
  const double x = mirrored ? -z : z;
  if (x > -2.0) {
    const int terms = seriesTermsFor(-x);
    for (int i = 0; i < size; ++i) {
      const auto& series = weightSeries[mirrored ? size - 1 - i : i];
      double sum = series[terms - 1];
      for (int j = terms - 2; j >= 0; --j) sum = sum * x + series[j];
      w[i] = sum;
    }
    return;
  }
  double m[kStepNodes];
  moments(x, size, m);
  for (int i = 0; i < size; ++i) {
    const int basis = mirrored ? size - 1 - i : i;
    double sum = 0.0;
    for (int k = 0; k < size; ++k) sum += lagrange[basis][k] * m[k];
    w[i] = sum;
  }
}

}  // namespace glow
