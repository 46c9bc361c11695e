// Properties of the integrators themselves (MODEL.md section 3): stability functions on the
// negative real axis against the documented bounds, the step quadrature's exactness, and the
// exponential integrator's helpers and error estimate.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "discharge/integrators.h"
#include "discharge/phi_functions.h"
#include "discharge/step_quadrature.h"

namespace glow {
namespace {

TEST(Integrators, ExponentialMinusOneMatchesExpm1) {
  for (double x = -40.0; x <= 40.0; x += 0.0137) {
    const double expected = std::expm1(x);
    EXPECT_NEAR(exponentialMinusOne(x), expected, 4e-16 * std::abs(expected)) << x;
  }
  for (double x : {1e-300, -1e-20, 1e-9, -0.29999, 0.29999, 0.3, -0.3})
    EXPECT_NEAR(exponentialMinusOne(x), std::expm1(x), 4e-16 * std::abs(std::expm1(x))) << x;
  EXPECT_EQ(exponentialMinusOne(0.0), 0.0);
}

// One step of h = 1 with constant k = z (alpha = 0): the stability function R(z).
StepCoefficients constantStep(double z, double alpha = 0.0) {
  StepCoefficients c;
  c.h = 1.0;
  c.intensityScale = 1.0;
  c.k.fill(z);
  c.alpha.fill(alpha);
  c.widthRate.fill(1.0);
  return c;
}

double amplification(Integrator integrator, double z) {
  if (integrator == Integrator::Exponential) return exponentialStep(constantStep(z), false, kInfinity).result.amplification;
  if (integrator == Integrator::DormandPrince45) {
    StrandCoefficients c;
    c.alpha0 = 0.0;
    c.eta = -z;
    c.falloffLength = kInfinity;
    return dormandPrinceStep(StrandOde(c), 0.0, StrandState{1.0, 1.0, 0.0}, 1.0, false).solution.gamma;
  }
  return explicitStep(integrator, constantStep(z), false).amplification;
}

TEST(Integrators, StabilityBoundsAreTheRealStabilityIntervals) {
  // |R(-bound)| = 1 to the digits documented, and |R| < 1 just inside.
  for (Integrator integrator : {Integrator::ForwardEuler, Integrator::Midpoint, Integrator::RK4,
                                Integrator::DormandPrince45}) {
    const double bound = traitsOf(integrator).stabilityBound;
    EXPECT_LT(std::abs(amplification(integrator, -0.99 * bound)), 1.0) << toString(integrator);
    EXPECT_GT(std::abs(amplification(integrator, -1.01 * bound)), 1.0) << toString(integrator);
  }
  // Euler stays positive up to h|k| = 1; the exponential integrator is exp(z) for any z.
  EXPECT_GE(amplification(Integrator::ForwardEuler, -1.0), 0.0);
  EXPECT_LT(amplification(Integrator::ForwardEuler, -1.01), 0.0);
  for (double z : {-1e6, -30.0, -3.0, 0.5})
    EXPECT_NEAR(amplification(Integrator::Exponential, z), std::exp(z), 1e-15 * std::exp(z));
}

TEST(Integrators, ExplicitStepsAreTheClassicTableaux) {
  // On dGamma/ds = z Gamma the amplifications are the Taylor polynomials of e^z of each order.
  for (double z : {-1.7, -0.3, 0.4, 1.1}) {
    EXPECT_DOUBLE_EQ(amplification(Integrator::ForwardEuler, z), 1 + z);
    EXPECT_DOUBLE_EQ(amplification(Integrator::Midpoint, z), 1 + z + z * z / 2);
    EXPECT_NEAR(amplification(Integrator::RK4, z), 1 + z + z * z / 2 + z * z * z / 6 + z * z * z * z / 24, 1e-15);
  }
}

// Newton-Cotes style exactness: the fine rule integrates polynomials of degree 5 over the step
// exactly (and to every node up to degree 4), the coarse one degree 3 (it is Gauss-Legendre).
TEST(StepQuadrature, RulesAreExactToTheirDegree) {
  for (const StepRule* rule : {&StepRule::fine(), &StepRule::coarse()}) {
    const int exactDegree = rule->size == 5 ? 5 : 3;
    for (int degree = 0; degree <= exactDegree; ++degree) {
      double f[kStepNodes], toNodes[kStepNodes], deviations[kStepNodes];
      for (int i = 0; i < rule->size; ++i) f[i] = std::pow(kStepNodeTheta[rule->node[i]], degree);
      const double integral = rule->integrateWithDeviations(f, deviations);
      EXPECT_NEAR(integral, 1.0 / (degree + 1), 1e-15) << rule->size << " nodes, degree " << degree;
      if (degree >= rule->size) continue;  // to interior nodes: exact to the interpolant's degree
      rule->integrateToNodes(f, toNodes);
      for (int j = 0; j < rule->size; ++j) {
        const double theta = kStepNodeTheta[rule->node[j]];
        EXPECT_NEAR(toNodes[j], std::pow(theta, degree + 1) / (degree + 1), 1e-15);
        EXPECT_NEAR(deviations[j], std::pow(theta, degree + 1) / (degree + 1) - theta / (degree + 1), 1e-15);
      }
    }
  }
}

// e^{-max(z, 0)} integral_0^1 e^{z theta} f(theta) by composite 8-point Gauss-Legendre on 10^4
// panels (z h <= 0.07 per panel, far below the rule's error): the reference.
double weightedIntegral(double z, const std::function<double(double)>& f) {
  static const double x[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                              0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
  static const double w[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                              0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  const int panels = 10000;
  const double shift = std::max(z, 0.0);
  double sum = 0.0;
  for (int p = 0; p < panels; ++p)
    for (int q = 0; q < 8; ++q) {
      const double t = (p + 0.5 + 0.5 * x[q]) / panels;
      sum += w[q] * std::exp(z * t - shift) * f(t);
    }
  return 0.5 * sum / panels;
}

TEST(StepQuadrature, ExponentialWeightsIntegratePolynomialsExactly) {
  // Stable for any z: near zero (series), moderate (recurrence), large of either sign (mirror).
  for (const StepRule* rule : {&StepRule::fine(), &StepRule::coarse()}) {
    for (double z : {-700.0, -60.0, -7.5, -2.0, -1.999, -0.3, 0.0, 1e-9, 0.7, 3.0, 45.0, 600.0}) {
      double w[kStepNodes];
      rule->exponentialWeights(z, w);
      // Accurate relative to the size of the weights (what rounding in sum_i w_i f_i can reach:
      // where e^{z theta} decays fast, a polynomial vanishing at 0 has a tiny integral).
      double scale = 0.0;
      for (int i = 0; i < rule->size; ++i) scale += std::abs(w[i]);
      for (int degree = 0; degree < rule->size; ++degree) {
        double value = 0.0;
        for (int i = 0; i < rule->size; ++i) value += w[i] * std::pow(kStepNodeTheta[rule->node[i]], degree);
        const double exact = weightedIntegral(z, [&](double t) { return std::pow(t, degree); });
        EXPECT_NEAR(value, exact, 1e-12 * scale) << "z " << z << " degree " << degree;
      }
    }
  }
}

TEST(ExponentialStep, ExactForConstantRatesAtAnyMagnitude) {
  // Q over the step per unit current is c_x alpha h phi1(z), also for a decay of 1e35 e-folds.
  for (double z : {-1e35, -1e6, -40.0, -1.0, 0.0, 2.5, 300.0}) {
    const ExponentialStep step = exponentialStep(constantStep(z, 3.0), false, kInfinity);
    EXPECT_EQ(step.result.logGrowth, z);
    const double expected = 3.0 * (z > 0.0 ? -std::expm1(-z) / z : phi1(z));  // scaled by e^{-max(z,0)}
    EXPECT_NEAR(step.result.power, expected, 1e-14 * expected) << z;
    EXPECT_EQ(step.result.powerScale, std::max(z, 0.0));
    EXPECT_LE(step.error.logGamma, 1e-15 * std::max(1.0, std::abs(z))) << z;
  }
}

TEST(ExponentialStep, ErrorEstimateBoundsTheTrueError) {
  // k(theta) = a cos(b theta) + c and alpha = e^{-theta}: smooth, not polynomial. The true Q by
  // fine composite quadrature; the step's own estimate (fine against coarse) must not be below
  // the fine rule's actual error, over a range of step sizes.
  for (double h : {0.05, 0.2, 0.5, 1.0, 2.0}) {
    StepCoefficients c;
    c.h = h;
    c.intensityScale = 1.0;
    auto k = [](double s) { return 3.0 * std::cos(2.0 * s) - 1.0; };
    auto alpha = [](double s) { return std::exp(-s); };
    for (int j = 0; j < kStepNodes; ++j) {
      c.k[j] = k(kStepNodeTheta[j] * h);
      c.alpha[j] = alpha(kStepNodeTheta[j] * h);
      c.widthRate[j] = 1.0;
    }
    const ExponentialStep step = exponentialStep(c, false, kInfinity);
    const double exactLog = 1.5 * std::sin(2.0 * h) - h;
    const double exactPower = h * weightedIntegral(0.0, [&](double t) {
      const double s = t * h;
      return alpha(s) * std::exp(1.5 * std::sin(2.0 * s) - s);
    });
    const double power = std::exp(step.result.powerScale) * step.result.power;
    EXPECT_GE(step.error.logGamma, std::abs(step.result.logGrowth - exactLog)) << h;
    EXPECT_GE(step.error.power, std::abs(power / exactPower - 1.0)) << h;
  }
}

TEST(ExponentialStep, FindsTheSaturationCrossing) {
  // Constant k = 2 from Gamma_n with 1.3 e-folds of headroom: the crossing at theta = 0.65.
  const ExponentialStep step = exponentialStep(constantStep(2.0), false, 1.3);
  EXPECT_NEAR(step.saturationTheta, 0.65, 1e-12);
  EXPECT_GE(exponentialStep(constantStep(2.0), false, 2.5).saturationTheta, 1.0);
  // Saturated: growth is off, decay acts.
  EXPECT_EQ(exponentialStep(constantStep(2.0), true, 0.0).result.logGrowth, 0.0);
  EXPECT_EQ(exponentialStep(constantStep(-2.0), true, 0.0).result.logGrowth, -2.0);
}

}  // namespace
}  // namespace glow
