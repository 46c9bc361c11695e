// The integrators against the closed-form solution (tests/discharge/closed_form.h): measured
// orders of convergence, the adaptive integrator's tolerance, the exponential integrator's
// exactness for constant k, and point-wise against cached evaluation (MODEL.md section 3).
#include <gtest/gtest.h>

#include <cstdio>
#include <vector>

#include "closed_form.h"
#include "discharge/strand_solver.h"

namespace glow {
namespace {

using test::closedFormStrand;
using test::exactExponent;
using test::exactGamma;
using test::exactPower;
using test::exactWidthSq;

double relativeError(double x, double exact) { return std::abs(x - exact) / std::abs(exact); }

StrandSolution solveWith(const StrandCoefficients& c, Integrator integrator, int64_t steps,
                         StabilityPolicy policy = StabilityPolicy::Raw, double tolerance = 1e-6) {
  SolverSettings s;
  s.integrator = integrator;
  s.steps = steps;
  s.policy = policy;
  s.tolerance = tolerance;
  return StrandSolver(c, s).solve();
}

// Least-squares slope of log(error) against log(h): the measured order.
double measuredOrder(const StrandCoefficients& c, Integrator integrator, const std::vector<int64_t>& steps) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int64_t n : steps) {
    const StrandSolution sol = solveWith(c, integrator, n);
    const double error = relativeError(sol.table.nodes().back().gamma, exactGamma(c, c.length));
    const double x = std::log(1.0 / static_cast<double>(n)), y = std::log(error);
    sx += x; sy += y; sxx += x * x; sxy += x * y;
  }
  const double m = static_cast<double>(steps.size());
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

TEST(ClosedForm, ReferenceIsConsistent) {
  // The closed form itself: dGamma/ds = k Gamma by a central difference at s = 0.4.
  const StrandCoefficients c = closedFormStrand();
  const double s = 0.4, h = 1e-5;
  const double derivative = (exactGamma(c, s + h) - exactGamma(c, s - h)) / (2 * h);
  EXPECT_NEAR(derivative / exactGamma(c, s), c.growthRate(s), 1e-8);
  const double widthDerivative = (exactWidthSq(c, s + h) - exactWidthSq(c, s - h)) / (2 * h);
  EXPECT_NEAR(widthDerivative / c.widthRate(s), 1.0, 1e-8);
}

struct OrderCase {
  Integrator integrator;
  double expected;
  std::vector<int64_t> steps;
};

TEST(ClosedForm, MeasuredOrdersOfConvergence) {
  const StrandCoefficients c = closedFormStrand();
  const OrderCase cases[] = {
      {Integrator::ForwardEuler, 1.0, {32, 64, 128, 256, 512}},
      {Integrator::Midpoint, 2.0, {32, 64, 128, 256, 512}},
      {Integrator::RK4, 4.0, {8, 16, 32, 64, 128}},
  };
  for (const OrderCase& oc : cases) {
    const double order = measuredOrder(c, oc.integrator, oc.steps);
    std::printf("[ order ] %-9s measured %.3f (expected %.0f)\n", std::string(toString(oc.integrator)).c_str(),
                order, oc.expected);
    EXPECT_NEAR(order, oc.expected, 0.3) << toString(oc.integrator);
  }
}

TEST(ClosedForm, WidthIsExactForRk4AndExponential) {
  // 4D/v is quadratic in s: Simpson (RK4 on an s-only right-hand side) and 3-point
  // Gauss-Legendre integrate it exactly.
  const StrandCoefficients c = closedFormStrand();
  for (Integrator integrator : {Integrator::RK4, Integrator::Exponential}) {
    const StrandSolution sol = solveWith(c, integrator, 3);
    for (int64_t n = 0; n <= 3; ++n)
      EXPECT_NEAR(sol.table.nodes()[n].widthSq, exactWidthSq(c, sol.table.nodePosition(n)), 1e-18);
  }
}

TEST(ClosedForm, DormandPrinceMeetsItsTolerance) {
  const StrandCoefficients c = closedFormStrand();
  for (double tolerance : {1e-4, 1e-6, 1e-8, 1e-10}) {
    const StrandSolution sol = solveWith(c, Integrator::DormandPrince45, 1, StabilityPolicy::Raw, tolerance);
    const double error = relativeError(sol.table.nodes().back().gamma, exactGamma(c, c.length));
    const double powerError = relativeError(sol.table.totalPower(), exactPower(c, c.length));
    std::printf("[ rk45  ] tolerance %.0e: error %.2e (power %.2e), %lld steps, %lld rejected\n", tolerance,
                error, powerError, static_cast<long long>(sol.diagnostics.substeps),
                static_cast<long long>(sol.diagnostics.rejectedSteps));
    EXPECT_LE(error, tolerance);
    EXPECT_LE(powerError, tolerance);
  }
}

// A strand that saturates mid-way (k > 0 throughout, so the closed form holds with the cap): a
// step growing past Gamma_sat must end on the crossing, where k_sat has its kink; before it did,
// rk45's error at tolerance 1e-8 was 1e-3 (the step emitted with an uncapped current past it).
TEST(ClosedForm, DormandPrinceMeetsItsToleranceThroughSaturation) {
  StrandCoefficients c = closedFormStrand();
  c.beta = 0.0;
  c.alpha0 = 30.0;
  c.eta = 5.0;  // k = 25 / m: saturation at s = 0.8 m of 1
  ASSERT_GT(exactExponent(c, c.length), c.saturation);
  for (double tolerance : {1e-4, 1e-6, 1e-8, 1e-10})
    for (int64_t nodes : {1, 16}) {
      const StrandSolution sol = solveWith(c, Integrator::DormandPrince45, nodes, StabilityPolicy::Default, tolerance);
      const double powerError = relativeError(sol.table.totalPower(), exactPower(c, c.length));
      std::printf("[ rk45  ] saturating, tolerance %.0e, %lld nodes: power error %.2e\n", tolerance,
                  static_cast<long long>(nodes), powerError);
      EXPECT_TRUE(sol.diagnostics.saturated);
      EXPECT_LE(powerError, 10.0 * tolerance) << tolerance << " " << nodes;
    }
}

TEST(ClosedForm, ExponentialIsExactForConstantRate) {
  StrandCoefficients c = closedFormStrand();
  c.falloffLength = kInfinity;  // uniform column: k and 4D/v constant
  for (double k : {-40.0, -1.0, 0.0, 2.5, 15.0}) {
    c.eta = c.alpha0 - c.beta * c.ionDensity / c.driftSpeed - k;
    if (c.eta < 0.0) { c.alpha0 -= c.eta; c.eta = 0.0; }
    ASSERT_NEAR(c.growthRate(0.3), k, 1e-12);
    for (int64_t steps : {1, 7, 100}) {
      const StrandSolution sol = solveWith(c, Integrator::Exponential, steps);
      for (int64_t n = 0; n <= steps; ++n) {
        const double s = sol.table.nodePosition(n);
        const StrandNode& node = sol.table.nodes()[n];
        EXPECT_NEAR(node.gamma / exactGamma(c, s), 1.0, 1e-13) << "k " << k << " steps " << steps;
        // Q = c_x alpha Gamma0 (e^{ks} - 1) / k, also exact.
        const double q = c.intensityScale * c.alpha0 * c.rootCurrent * (k == 0.0 ? s : std::expm1(k * s) / k);
        EXPECT_NEAR(node.power, q, 1e-13 * std::max(1.0, q)) << "k " << k << " steps " << steps;
      }
    }
  }
}

TEST(ClosedForm, ExponentialPowerIsOfTheOrderOfItsCurrent) {
  // The emitted power Q converges at least at the current's fourth order (it was second: the old
  // quadrature held the losses constant over a step). Raw steps on the closed-form strand, where
  // Gamma itself is exact (k is a quadratic in s, which the 5-node rule integrates exactly).
  const StrandCoefficients c = closedFormStrand();
  const double exact = exactPower(c, c.length);
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const std::vector<int64_t> steps{2, 4, 8, 16};
  for (int64_t n : steps) {
    const StrandSolution sol = solveWith(c, Integrator::Exponential, n);
    EXPECT_NEAR(sol.table.nodes().back().gamma / exactGamma(c, c.length), 1.0, 1e-13);
    const double x = std::log(1.0 / static_cast<double>(n)), y = std::log(relativeError(sol.table.totalPower(), exact));
    sx += x; sy += y; sxx += x * x; sxy += x * y;
  }
  const double m = static_cast<double>(steps.size());
  const double order = (m * sxy - sx * sy) / (m * sxx - sx * sx);
  std::printf("[ order ] exponential Q measured %.3f (at least 4)\n", order);
  EXPECT_GE(order, 3.7);
}

TEST(ClosedForm, PointWiseAgreesWithCachedAtTheNodes) {
  const StrandCoefficients c = closedFormStrand();
  for (Integrator integrator : {Integrator::ForwardEuler, Integrator::Midpoint, Integrator::RK4,
                                Integrator::DormandPrince45, Integrator::Exponential}) {
    for (StabilityPolicy policy : {StabilityPolicy::Default, StabilityPolicy::Raw}) {
      SolverSettings settings;
      settings.integrator = integrator;
      settings.steps = 40;
      settings.policy = policy;
      const StrandSolver solver(c, settings);
      const StrandSolution cached = solver.solve();
      for (int64_t n = 0; n <= settings.steps; n += 3) {
        const StrandState p = solver.integrateTo(cached.table.nodePosition(n));
        const StrandNode& q = cached.table.nodes()[n];
        EXPECT_NEAR(p.gamma, q.gamma, 1e-12 * q.gamma) << toString(integrator) << " node " << n;
        EXPECT_NEAR(p.widthSq, q.widthSq, 1e-12 * q.widthSq) << toString(integrator);
        EXPECT_NEAR(p.power, q.power, 1e-12 * q.power) << toString(integrator);
      }
      // Dense output between the nodes stays close to the point-wise answer.
      const double s = 0.37 * c.length;
      const StrandState dense = cached.table.at(s);
      EXPECT_NEAR(dense.gamma / exactGamma(c, s), 1.0, 0.05) << toString(integrator);
    }
  }
}

}  // namespace
}  // namespace glow
