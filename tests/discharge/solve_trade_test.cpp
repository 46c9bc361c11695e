// The speed-versus-accuracy trade the editor plots (discharge/solve_trade.h; issue 17): the cost
// estimated from the step bound before a solve runs against the evaluations the solve then counts;
// the measured errors against the converged reference (each explicit method's error falls with its
// order under the raw policy); the Pareto front by its definition; a candidate over the budget is
// estimated, not run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "discharge/gas.h"
#include "discharge/integrators.h"
#include "discharge/solve_trade.h"
#include "io/preset.h"

namespace glow {
namespace {

// The default scene's discharge (resources/default.json's section), on strands of its typical lengths.
DischargeSettings defaultDischarge() {
  static const DischargeSettings d = readPresetFile(std::string(GLOW_RESOURCE_DIR) + "/default.json").discharge;
  return d;
}

// Strands of the tip field and a uniform column with attachment and recombination.
std::vector<StrandCoefficients> strandsToEstimate() {
  const Gas& neon = GasLibrary::builtin().find("neon");
  std::vector<StrandCoefficients> out;
  for (double length : {0.1, 0.3, 0.6}) out.push_back(resolveCoefficients(defaultDischarge(), neon, length));
  DischargeSettings column = defaultDischarge();
  column.field = FieldProfile::Uniform;
  column.kappa = 0.0;
  column.alpha0 = 40.0;
  column.eta = 10.0;
  column.beta = 1e-13;
  column.ionDensity = 1e17;
  out.push_back(resolveCoefficients(column, neon, 0.5));
  // Stiff: k = -2000 / m over the first tenth, then growth to saturation.
  StrandCoefficients stiff;
  stiff.alpha0 = 200.0;
  stiff.beta = 1e-13;
  stiff.ionDensity = 1e19;
  stiff.ionProfile.knots = {{0.0, 22.0}, {0.1, 22.0}, {0.11, 0.0}};
  stiff.driftSpeed = 1e3;
  stiff.diffusion = 1e-3;
  out.push_back(stiff);
  // The regrowth: a dip of about 40 e-folds below visibility, then growth to saturation
  // (the march must keep the dip stable, since the current comes back from it).
  StrandCoefficients regrowth = stiff;
  regrowth.ionProfile.knots = {{0.0, 100.0}, {0.1, 100.0}, {0.11, 0.0}};
  regrowth.driftSpeed = 1.6e5;  // beta P / v = 625 / m: k = -425 / m for the first tenth
  out.push_back(regrowth);
  return out;
}

TEST(SolveTrade, TheStepBoundEstimatesTheEvaluationsASolveCounts) {
  // Within a factor of three either way, for every integrator, policy and a few table sizes:
  // enough to say "this will take seconds" before it runs, which is what the estimate is for.
  for (const StrandCoefficients& c : strandsToEstimate())
    for (StabilityPolicy policy : {StabilityPolicy::Default, StabilityPolicy::Raw})
      for (Integrator integrator : TradeOptions{}.integrators)
        for (int64_t steps : {16, 256}) {
          SolverSettings s;
          s.integrator = integrator;
          s.policy = policy;
          s.steps = steps;
          const int64_t counted = StrandSolver(c, s).solve().diagnostics.evaluations;
          const int64_t estimated = estimateEvaluations(c, s);
          const double ratio = static_cast<double>(estimated) / static_cast<double>(counted);
          std::printf("L %.2f %-11s %-7s %5lld steps: estimated %9lld counted %9lld (x%.2f)\n", c.length,
                      std::string(toString(integrator)).c_str(), policy == StabilityPolicy::Raw ? "raw" : "default",
                      static_cast<long long>(steps), static_cast<long long>(estimated), static_cast<long long>(counted), ratio);
          EXPECT_GT(ratio, 1.0 / 3.0) << toString(integrator) << " " << steps << " L " << c.length;
          EXPECT_LT(ratio, 3.0) << toString(integrator) << " " << steps << " L " << c.length;
        }
}

// A field of straight strands of lengths 0.1 m to `longest` with the default scene's discharge
// (those longer than about 0.35 m saturate).
GlowField defaultLikeField(size_t strands, double longest = 0.6) {
  std::vector<GlowStrandInput> inputs;
  for (size_t i = 0; i < strands; ++i) {
    const double length = 0.1 + (longest - 0.1) * static_cast<double>(i) / static_cast<double>(std::max<size_t>(1, strands - 1));
    CubicBezier curve;
    for (int j = 0; j < 4; ++j) curve.p[j] = Vec3(0.01 * static_cast<double>(i), length * j / 3.0, 0.0);
    inputs.push_back({curve, defaultDischarge()});
  }
  return GlowField(inputs);
}

std::vector<DischargeSettings> settingsOf(size_t strands) { return std::vector<DischargeSettings>(strands, defaultDischarge()); }

TEST(SolveTrade, ErrorsFallWithEachExplicitMethodsOrderAndTheDefaultPolicyKeepsItsPromise) {
  const size_t n = 6;
  const GlowField field = defaultLikeField(n);
  TradeOptions options;
  options.steps = {256, 1024};
  const SolveTrade trade = measureSolveTrade(field, settingsOf(n), options);
  ASSERT_TRUE(trade.complete);
  EXPECT_EQ(trade.strands, n);
  EXPECT_EQ(trade.sampled, n);
  EXPECT_EQ(trade.points.size(), 5u * 2u * 2u + 1u) << "the candidates and the scene's own (exponential, 16 steps)";
  for (const TradePoint& p : trade.points) {
    ASSERT_TRUE(p.measured) << toString(p.solver.integrator) << ": all are cheap here";
    EXPECT_GT(p.evaluations, 0);
    EXPECT_GT(p.solveMs, 0.0);
    if (p.solver.policy == StabilityPolicy::Default) {  // Q within 1% of a converged solve (docs/solver.md)
      EXPECT_LT(p.relativeError, kPolicyTolerance) << toString(p.solver.integrator) << " " << p.solver.steps;
    }
  }
  EXPECT_EQ(std::count_if(trade.points.begin(), trade.points.end(), [](const TradePoint& p) { return p.current; }), 1);
  // Raw steps: four times the steps divide the error by about 4^order (0.8 of it at least), on strands that do not
  // saturate (a raw step straddling the saturation crossing has an error of lower order).
  const GlowField unsaturated = defaultLikeField(n, 0.3);
  TradeOptions fine;
  fine.steps = {64, 256, 1024, 4096};
  fine.policies = {StabilityPolicy::Raw};
  const SolveTrade orders = measureSolveTrade(unsaturated, settingsOf(n), fine);
  // Steps where each is asymptotic (Euler from h |k| below 0.02) and above the reference's 1e-9.
  const std::pair<Integrator, int64_t> asymptotic[] = {
      {Integrator::ForwardEuler, 1024}, {Integrator::Midpoint, 256}, {Integrator::RK4, 64}};
  for (const auto& [integrator, steps] : asymptotic) {
    SolverSettings s = defaultDischarge().solver;
    s.integrator = integrator;
    s.policy = StabilityPolicy::Raw;
    s.steps = steps;
    const TradePoint* coarse = findTradePoint(orders, s);
    s.steps = 4 * steps;
    const TradePoint* finer = findTradePoint(orders, s);
    ASSERT_TRUE(coarse && finer);
    const double order = std::log(coarse->relativeError / finer->relativeError) / std::log(4.0);
    std::printf("%-9s raw: error %.3g at %lld steps, %.3g at 4x: observed order %.2f\n",
                std::string(toString(integrator)).c_str(), coarse->relativeError, static_cast<long long>(steps), finer->relativeError, order);
    EXPECT_GT(order, 0.8 * traitsOf(integrator).order) << toString(integrator);
  }
}

TEST(SolveTrade, TheParetoFrontIsThePointsNoOtherBeats) {
  // (time, error): b, c and e are beaten (c by a on both; b by a on error at equal time; e by d).
  std::vector<TradePoint> points(6);
  const double at[6][2] = {{1, 1}, {1, 2}, {3, 4}, {2, 0.5}, {2.5, 0.5}, {10, 1e-6}};
  for (size_t i = 0; i < points.size(); ++i) {
    points[i].measured = true;
    points[i].solveMs = at[i][0];
    points[i].relativeError = at[i][1];
  }
  TradePoint unmeasured;  // an estimate only: never on the front, and beats nothing
  unmeasured.solveMs = 0.1;
  points.push_back(unmeasured);
  markParetoFront(points);
  const bool expected[7] = {true, false, false, true, false, true, false};
  for (size_t i = 0; i < points.size(); ++i) EXPECT_EQ(points[i].paretoOptimal, expected[i]) << "point " << i;
}

TEST(SolveTrade, ACandidateOverTheBudgetIsEstimatedNotRunAndCancellingStops) {
  const size_t n = 4;
  const GlowField field = defaultLikeField(n);
  TradeOptions options;
  options.steps = {64};
  options.budgetMs = 0.0;  // nothing may run
  const SolveTrade estimated = measureSolveTrade(field, settingsOf(n), options);
  ASSERT_TRUE(estimated.complete);
  for (const TradePoint& p : estimated.points) {
    EXPECT_FALSE(p.measured);
    EXPECT_EQ(p.evaluations, 0);
    EXPECT_GT(p.estimatedEvaluations, 0);
    EXPECT_EQ(p.solveMs, p.estimatedMs) << "an unmeasured point is placed at its estimate";
    EXPECT_FALSE(p.paretoOptimal);
  }
  // Euler under the default policy is the costliest estimate by far (the editor's 9.9 s).
  SolverSettings euler = defaultDischarge().solver;
  euler.integrator = Integrator::ForwardEuler;
  euler.steps = 64;
  SolverSettings exponential = euler;
  exponential.integrator = Integrator::Exponential;
  EXPECT_GT(findTradePoint(estimated, euler)->estimatedMs, 100.0 * findTradePoint(estimated, exponential)->estimatedMs);

  int polls = 0;
  const SolveTrade cancelled = measureSolveTrade(field, settingsOf(n), TradeOptions{}, [&] { return ++polls > 3; });
  EXPECT_FALSE(cancelled.complete);
}

}  // namespace
}  // namespace glow
