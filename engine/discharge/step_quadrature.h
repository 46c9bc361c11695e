#pragma once
// Quadrature inside one solver step [s, s + h], on the nodes theta = 0, g1, 1/2, g2, 1 of the
// unit step (g1, g2 the 2-point Gauss-Legendre nodes). Two interpolatory rules share them:
//   fine:   all five nodes, a quartic interpolant (integrals exact to degree 5 by symmetry);
//   coarse: 0, g1, g2, 1, a cubic (its integral over the step is exactly 2-point Gauss-Legendre,
//           because the end weights of that rule vanish).
// The difference between the two estimates the error of the coarse one, so the fine rule's result
// comes with a conservative error estimate at no extra evaluation (an embedded pair).
//
// Each rule gives
//   - the integral of a sampled rate from the step's start to every node (the exponent
//     K(theta) = integral_0^theta k of the current's growth, at every node);
//   - exponentially weighted integrals integral_0^1 e^{z theta} f(theta) dtheta of a sampled
//     smooth f, exact when f is a polynomial of the rule's degree (exponential quadrature,
//     Hochbruck and Ostermann, "Exponential integrators", Acta Numerica 19 (2010), section 2.2).
//     The weights are evaluated stably for any z: for z <= 0 from the moments
//     integral_0^1 e^{z theta} theta^m, for z > 0 by the mirror theta -> 1 - theta of the
//     symmetric nodes, scaled by e^{-z} so that nothing overflows.
#include <array>

namespace glow {

inline constexpr int kStepNodes = 5;
// Terms of the exponential weights' power series in z (|z| <= 2: 2^26/26! < 1e-19).
inline constexpr int kWeightSeriesTerms = 26;
// theta of each node; index 2 is the midpoint, 0 and 4 the step's ends.
inline constexpr std::array<double, kStepNodes> kStepNodeTheta{
    0.0, 0.5 - 0.28867513459481287, 0.5, 0.5 + 0.28867513459481287, 1.0};

struct StepRule {
  int size = 0;                          // number of nodes used
  std::array<int, kStepNodes> node{};    // their indices into kStepNodeTheta, increasing
  // lagrange[i][m]: coefficient of theta^m of the i-th Lagrange basis polynomial.
  std::array<std::array<double, kStepNodes>, kStepNodes> lagrange{};
  // cumulative[j][i] = integral from 0 to theta(node j) of basis polynomial i; weight[i] the rule's
  // weights (cumulative to the last node, theta = 1).
  std::array<std::array<double, kStepNodes>, kStepNodes> cumulative{};
  std::array<double, kStepNodes> weight{};
  // deviation[j][i] = cumulative[j][i] - theta_j weight[i]: the integral to node j minus its share
  // of the whole step. Its rows sum to zero, so applied to f - f_0 it gives integral_0^theta_j f -
  // theta_j integral_0^1 f without the cancellation of two large terms when f is large and nearly
  // constant (a stiff decay: K(theta) - z theta stays exact where z is 1e35).
  std::array<std::array<double, kStepNodes>, kStepNodes> deviation{};
  // weightSeries[i][j]: coefficient of z^j in integral_0^1 e^{z theta} l_i(theta) dtheta, that is
  // sum_m lagrange[i][m] / (j! (m + j + 1)) (summed once, in long double, so that a step evaluates
  // its weights near z = 0 by Horner's rule without a division).
  std::array<std::array<double, kWeightSeriesTerms>, kStepNodes> weightSeries{};

  static const StepRule& fine();
  static const StepRule& coarse();

  // out[j] = integral_0^theta_j of the interpolant of f (f[i] at node i of this rule), per unit h.
  void integrateToNodes(const double* f, double* out) const;
  // The integral over the step, f_0 + sum_i weight_i (f_i - f_0) (exact for constant f), per unit h,
  // and out[j] = integral_0^theta_j f - theta_j times it, from `deviation`.
  double integrateWithDeviations(const double* f, double* out) const;
  // The interpolant's integral from 0 to any theta in [0, 1], per unit h.
  double integrateTo(const double* f, double theta) const;
  // The interpolant itself at any theta in [0, 1].
  double interpolate(const double* f, double theta) const;
  // w[i] = e^{-max(z, 0)} integral_0^1 e^{z theta} l_i(theta) dtheta, l_i this rule's basis.
  void exponentialWeights(double z, double* w) const;
};

}  // namespace glow
