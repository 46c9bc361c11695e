// The table's dense output through the kinks the march lands on (strand_table.h's knots), against
// closed forms, and the estimate of its error (dense_output_error.h) against a converged
// reference.
#include <gtest/gtest.h>

#include <cmath>

#include "discharge/dense_output_error.h"
#include "discharge/strand_solver.h"
#include "discharge/test_strands.h"

namespace glow {
namespace {

// Uniform field, no loss: ln Gamma = k s up to saturation at s* = K_max / k, flat after.
TEST(DenseOutput, ThroughASaturationOnsetInsideAnIntervalIsTheClosedForm) {
  StrandCoefficients c;
  c.length = 1.0;
  c.alpha0 = 30.0;  // saturation (K_max = 20) at s* = 2/3, inside interval 10 of 16
  c.rootCurrent = 2.0;
  for (StabilityPolicy policy : {StabilityPolicy::Default, StabilityPolicy::Raw}) {
    SolverSettings s;
    s.steps = 16;
    s.policy = policy;
    const StrandTable table = StrandSolver(c, s).solve().table;
    ASSERT_EQ(table.knots().size(), 1u) << "the onset is a knot";
    EXPECT_NEAR(table.knots()[0].s, 2.0 / 3.0, 1e-12);
    double worst = 0.0;
    for (int j = 0; j <= 4000; ++j) {
      const double at = j / 4000.0;
      const double exact = c.rootCurrent * std::exp(std::min(c.alpha0 * at, c.saturation));
      worst = std::max(worst, std::abs(table.at(at).gamma - exact) / exact);
    }
    // A cubic through the corner would be off by up to e^{(4/27) k h} - 1 = 32% (h = 1/16).
    EXPECT_LT(worst, 1e-12) << toString(policy);
  }
}

// Recombination through a profile with a knot inside an interval: k is piecewise linear, so
// ln Gamma = (alpha0 - eta) s - (beta P0 / v0) integral of the profile is piecewise quadratic, and
// the Hermite pieces meeting at the knot reproduce it (across the knot one cubic could not).
TEST(DenseOutput, ThroughAProfileKnotInsideAnIntervalIsTheClosedForm) {
  StrandCoefficients c;
  c.length = 1.0;
  c.alpha0 = 12.0;
  c.eta = 2.0;
  c.beta = 1e-13;
  c.ionDensity = 2e16;  // beta P0 / v0 = 2 / m
  c.driftSpeed = 1e3;
  c.ionProfile.knots = {{0.0, 1.0}, {0.35, 3.0}, {1.0, 1.0}};  // 0.35: inside interval 5 of 16
  const double b = c.beta * c.ionDensity / c.driftSpeed;
  auto profileIntegral = [](double s) {  // integral_0^s of the profile
    if (s <= 0.35) return s + (2.0 / 0.35) * s * s / 2.0;
    const double upTo = 0.35 + 2.0 * 0.35 / 2.0, t = s - 0.35;
    return upTo + 3.0 * t - (2.0 / 0.65) * t * t / 2.0;
  };
  SolverSettings s;
  s.steps = 16;
  const StrandTable table = StrandSolver(c, s).solve().table;
  ASSERT_EQ(table.knots().size(), 1u);
  double worst = 0.0;
  for (int j = 0; j <= 4000; ++j) {
    const double at = j / 4000.0;
    const double exact = std::exp((c.alpha0 - c.eta) * at - b * profileIntegral(at));
    worst = std::max(worst, std::abs(table.at(at).gamma - exact) / exact);
  }
  EXPECT_LT(worst, 1e-10);
}

// On a smooth strand (the tip field: alpha, the drift and so k and 4 D / v all vary)
// the estimate follows the dense output's true error, measured against rk45 at 1e-10 integrated
// point-wise to points between the nodes: never below it, and at most twice it.
TEST(DenseOutputError, FollowsTheTrueErrorOnASmoothStrand) {
  const StrandCoefficients c = test::tipField();
  SolverSettings fine;
  fine.integrator = Integrator::DormandPrince45;
  fine.tolerance = 1e-10;
  const StrandSolver reference(c, fine);
  for (int64_t steps : {8, 16, 32, 64}) {
    SolverSettings s;
    s.steps = steps;
    const StrandTable table = StrandSolver(c, s).solve().table;
    double peak = 0.0;
    for (const StrandNode& n : table.nodes()) peak = std::max(peak, n.gamma);
    double truth = 0.0;
    for (int j = 0; j < 211; ++j) {
      const double at = c.length * (j + 0.5) / 211.0;
      const StrandState exact = reference.integrateTo(at), dense = table.at(at);
      truth = std::max(truth, std::abs(dense.widthSq - exact.widthSq) / exact.widthSq);
      if (exact.gamma >= StrandSolver::kVisible * peak) truth = std::max(truth, std::abs(std::log(dense.gamma / exact.gamma)));
    }
    const double estimate = denseOutputError(table);
    std::printf("[ dense  ] %3lld intervals: error %.3e, estimate %.3e\n", static_cast<long long>(steps), truth, estimate);
    EXPECT_GE(estimate, truth) << steps;
    EXPECT_LE(estimate, 2.0 * truth) << steps;
  }
}

}  // namespace
}  // namespace glow
