// Accuracy as a setting (solver.accuracy, discharge/accurate_solve.h; issue 17): with a target,
// the solve the solver chooses meets it against a converged reference (rk45 at 1e-10, which
// reproduces the independent mpmath references of ../shared/numerics-cases to 1e-9), on strands
// whose k is not constant (a tip field with kappa > 0, attachment, recombination with a profile,
// diffusion) and a stiff one. What it costs is compared with the cheapest fixed choice (integrator
// x table steps x policy, as a user would set them) that also meets it, counting coefficient
// evaluations of every march it made, its retries included (within 2x).
// Both are judged where the renderer looks: Q(L), and the table's dense output at points between
// the nodes of any table, against the reference integrated point-wise to them.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "discharge/accurate_solve.h"
#include "discharge/solve_trade.h"
#include "discharge/strand_solver.h"
#include "discharge/test_strands.h"

namespace glow {
namespace {

struct NamedStrand {
  const char* name;
  StrandCoefficients c;
};

// The uniform column: k constant along s, so the exponential step is exact.
StrandCoefficients uniformColumn() {
  StrandCoefficients c;
  c.length = 1.0;
  c.alpha0 = 8.0;
  c.eta = 2.0;
  c.diffusion = 1e-4;
  c.driftSpeed = 1e3;
  c.rootWidth = 1e-3;
  return c;
}

// Recombination through a piecewise-linear ion-density profile that dips and rises.
StrandCoefficients profiledRecombination() {
  StrandCoefficients c = uniformColumn();
  c.alpha0 = 12.0;
  c.beta = 1e-13;
  c.ionDensity = 5e16;  // beta P / v0 = 5 / m at the profile's 1
  c.ionProfile.knots = {{0.0, 1.0}, {0.3, 2.5}, {0.6, 0.2}, {1.0, 1.0}};
  return c;
}

// Stiff: k = -2000 / m for the first twentieth (a decay of 100 e-folds that explicit methods can
// only take in steps of h |k| <= 2.8), then growth at 200 / m back through visibility to
// saturation at s = 0.705 (the regrowth case, with a saturation onset inside a table
// interval).
StrandCoefficients stiffDipAndRegrowth() {
  StrandCoefficients c;
  c.length = 1.0;
  c.alpha0 = 200.0;
  c.beta = 1e-13;
  c.ionDensity = 1e18;
  c.ionProfile.knots = {{0.0, 22.0}, {0.05, 22.0}, {0.06, 0.0}};  // beta P / v = 2200 / m, then 0
  c.driftSpeed = 1e3;
  c.diffusion = 1e-3;
  c.rootWidth = 1e-3;
  return c;
}

// Stiffer still: k = -21800 / m for the first twentieth, a fall of 1090 e-folds that the current
// never comes back from (ln Gamma falls by thousands across a table interval).
StrandCoefficients stiffDecay() {
  StrandCoefficients c = stiffDipAndRegrowth();
  c.ionDensity = 1e19;
  return c;
}

std::vector<NamedStrand> cases() {
  return {{"tip field", test::tipField()},
          {"uniform column", uniformColumn()},
          {"profiled recombination", profiledRecombination()},
          {"stiff dip and regrowth", stiffDipAndRegrowth()},
          {"stiff decay", stiffDecay()}};
}

// The converged reference (rk45 at 1e-10), as states at points spread over the strand: midway
// between the nodes of no table in particular (the target holds for the dense output between a
// table's nodes too, where the renderer looks it up), and closer around a saturation onset (where
// a cubic through the corner is furthest off), integrated point-wise to each.
struct CheckPoint {
  double s = 0.0;
  StrandState state;
};
struct Reference {
  StrandSolution solve;
  std::vector<CheckPoint> points;
};
Reference reference(const StrandCoefficients& c) {
  constexpr int kPoints = 97;  // prime: no table of 2^k intervals has a node on one of them
  SolverSettings s;
  s.integrator = Integrator::DormandPrince45;
  s.tolerance = 1e-10;
  s.steps = 64;
  Reference out;
  const StrandSolver solver(c, s);
  out.solve = solver.solve();
  std::vector<double> at;
  for (int j = 0; j < kPoints; ++j) at.push_back(c.length * (j + 0.5) / kPoints);
  const std::vector<StrandNode>& nodes = out.solve.table.nodes();
  const double saturated = out.solve.table.saturatedCurrent();
  for (size_t n = 0; n + 1 < nodes.size(); ++n)
    if (nodes[n].gamma < saturated && nodes[n + 1].gamma >= saturated)
      for (int j = 0; j < kPoints; ++j)
        at.push_back(out.solve.table.nodePosition(n) + (j + 0.5) / kPoints * (out.solve.table.nodePosition(n + 1) - out.solve.table.nodePosition(n)));
  for (double s : at) out.points.push_back({s, solver.integrateTo(s)});
  return out;
}

// The largest relative error of a solve's table against the reference: of Q(L) (the emitted
// power the target is about), and at the reference's points, of w and of Gamma where visible
// (what the renderer reads between the nodes; Q it reads at L).
double errorAgainst(const StrandTable& got, const Reference& ref) {
  double peak = 0.0;  // the current's peak: over the reference's nodes (the root's among them) and points
  for (const StrandNode& n : ref.solve.table.nodes()) peak = std::max(peak, n.gamma);
  for (const CheckPoint& p : ref.points) peak = std::max(peak, p.state.gamma);
  const double qL = ref.solve.table.totalPower();
  double err = qL > 0.0 ? std::abs(got.totalPower() - qL) / qL : 0.0;
  for (const CheckPoint& p : ref.points) {
    const StrandState a = got.at(p.s);
    const StrandState& b = p.state;
    err = std::max(err, std::abs(std::sqrt(a.widthSq) - std::sqrt(b.widthSq)) / std::sqrt(b.widthSq));
    if (b.gamma >= StrandSolver::kVisible * peak && b.gamma > 0.0) err = std::max(err, std::abs(a.gamma - b.gamma) / b.gamma);
  }
  return err;
}

bool sane(const StrandTable& t) {
  for (const StrandNode& n : t.nodes())
    if (!(std::isfinite(n.gamma) && n.gamma >= 0.0 && std::isfinite(n.widthSq) && n.widthSq > 0.0 &&
          std::isfinite(n.power) && n.power >= 0.0))
      return false;
  return true;
}

TEST(AccuracyTarget, TheChosenSolveMeetsTheTargetAgainstAConvergedReference) {
  for (const NamedStrand& strand : cases()) {
    const Reference ref = reference(strand.c);
    ASSERT_FALSE(ref.solve.diagnostics.stepLimit || ref.solve.diagnostics.inaccurate) << strand.name << ": the reference";
    for (double target : {1e-2, 1e-3, 1e-5}) {
      SolverSettings s;
      s.accuracy = target;
      const AccurateSolve chosen = solveToAccuracy(strand.c, s);
      const StrandDiagnostics& d = chosen.solution.diagnostics;
      ASSERT_TRUE(sane(chosen.solution.table)) << strand.name;
      const double err = errorAgainst(chosen.solution.table, ref);
      std::printf("[ target ] %-24s %.0e: error %.2e (estimate %.2e), %lld steps, %lld evaluations, %s\n", strand.name,
                  target, err, d.errorEstimate, static_cast<long long>(chosen.solver.settings().steps),
                  static_cast<long long>(d.evaluations), describeChoice(d.choice));
      EXPECT_FALSE(d.inaccurate || d.stepLimit || d.clamped) << strand.name << " at " << target;
      EXPECT_LE(err, target) << strand.name << " at " << target;
      EXPECT_NE(d.choice, SolverChoice::Given);
    }
  }
}

// Every fixed choice a user could make: integrator x table steps x policy.
struct FixedChoice {
  Integrator integrator;
  int64_t steps;
  StabilityPolicy policy;
};

// Fewest table steps first.
std::vector<FixedChoice> fixedChoices() {
  std::vector<FixedChoice> out;
  for (int64_t steps = 2; steps <= 8192; steps *= 2)
    for (Integrator i : {Integrator::ForwardEuler, Integrator::Midpoint, Integrator::RK4, Integrator::DormandPrince45,
                         Integrator::Exponential})
      for (StabilityPolicy p : {StabilityPolicy::Default, StabilityPolicy::Raw}) out.push_back({i, steps, p});
  return out;
}

// What the chosen solve costs against the cheapest fixed choice that meets the target (in
// coefficient evaluations, retries included), printed.
struct Cost {
  int64_t chosen = 0, cheapest = -1;
  std::string cheapestName;
  double cheapestEstimate = 0.0;  // the cheapest fixed choice's estimate of its own march's error
};
Cost costOf(const NamedStrand& strand, double target) {
  const Reference ref = reference(strand.c);
  Cost out;
  SolverSettings chosen;
  chosen.accuracy = target;
  out.chosen = solveToAccuracy(strand.c, chosen).solution.diagnostics.evaluations;
  for (const FixedChoice& f : fixedChoices()) {
    // A solve evaluates the coefficients at least once per table interval (at its end): a choice
    // of more intervals than the cheapest so far costs more.
    if (out.cheapest > 0 && f.steps >= out.cheapest) break;
    SolverSettings s;
    s.integrator = f.integrator;
    s.steps = f.steps;
    s.policy = f.policy;
    if (f.integrator == Integrator::DormandPrince45) s.tolerance = std::max(1e-12, 0.1 * target);
    // Not run: a choice the step bound says costs more than four times the chosen solve (it
    // counts at least 1/1.1 of its estimate, solve_trade.h), which cannot be the cheapest below
    // it. Euler under the default policy on the stiff strands would spend its whole sub-step
    // budget, most of this test's time.
    if (estimateEvaluations(strand.c, s) > 4 * out.chosen) continue;
    const StrandSolution got = StrandSolver(strand.c, s).solve();
    if (!sane(got.table) || errorAgainst(got.table, ref) > target) continue;
    if (out.cheapest < 0 || got.diagnostics.evaluations < out.cheapest) {
      out.cheapest = got.diagnostics.evaluations;
      out.cheapestEstimate = got.diagnostics.errorEstimate;
      out.cheapestName = std::string(toString(f.integrator)) + " " + std::to_string(f.steps) + " " + std::string(toString(f.policy));
    }
  }
  std::printf("[ cost   ] %-24s %.0e: chosen %lld evaluations, cheapest fixed %lld (%s, its own estimate %.1e), ratio %.2f\n",
              strand.name, target, static_cast<long long>(out.chosen), static_cast<long long>(out.cheapest),
              out.cheapestName.c_str(), out.cheapestEstimate, double(out.chosen) / double(out.cheapest));
  return out;
}

TEST(AccuracyTarget, CostsAtMostTwiceTheCheapestFixedChoiceThatMeetsIt) {
  for (const NamedStrand& strand : cases())
    for (double target : {1e-3, 1e-5}) {
      const Cost cost = costOf(strand, target);
      ASSERT_GT(cost.cheapest, 0) << strand.name << ": no fixed choice meets " << target;
      EXPECT_LE(cost.chosen, 2 * cost.cheapest) << strand.name << " at " << target << ": cheapest " << cost.cheapestName;
    }
}

}  // namespace
}  // namespace glow
