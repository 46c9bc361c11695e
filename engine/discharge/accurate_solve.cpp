#include "discharge/accurate_solve.h"

#include <algorithm>
#include <cmath>

#include "discharge/integrators.h"

namespace glow {

StrandTerms strandTerms(const StrandCoefficients& c) {
  StrandTerms t;
  t.fieldVaries = std::isfinite(c.falloffLength);
  t.ionizationVaries = t.fieldVaries && c.kappa > 0.0 && c.alpha0 > 0.0;
  t.attachment = c.eta > 0.0;
  double peak = c.ionProfile.knots.empty() ? 1.0 : 0.0;
  for (const IonDensityKnot& k : c.ionProfile.knots) peak = std::max(peak, k.factor);
  t.recombination = c.beta > 0.0 && c.ionDensity > 0.0 && peak > 0.0;
  t.diffusion = c.diffusion > 0.0;
  return t;
}

std::string describeTerms(const StrandTerms& t) {
  std::string out;
  auto add = [&](bool on, const char* name) {
    if (on) out += (out.empty() ? "" : " + ") + std::string(name);
  };
  add(t.ionizationVaries, "ionisation varies");
  add(t.attachment, "attachment");
  add(t.recombination, "recombination");
  add(t.fieldVaries, "field varies");
  add(t.diffusion, "diffusion");
  return out.empty() ? "none" : out;
}

namespace {

bool flat(const IonDensityProfile& p) {
  for (const IonDensityKnot& k : p.knots)
    if (k.factor != p.knots.front().factor) return false;
  return true;
}

// Which property of the coefficients decides (diagnostics.h), for a table of `steps` intervals.
SolverChoice choiceFor(const StrandCoefficients& c, const NodeGrid& grid) {
  const StrandTerms t = strandTerms(c);
  const bool lossVaries = t.recombination && (t.fieldVaries || !flat(c.ionProfile));
  if (!t.ionizationVaries && !lossVaries) return SolverChoice::Constant;
  if (!t.ionizationVaries) return SolverChoice::Polynomial;
  double stiffest = 0.0;  // the largest h|k| an explicit method would take at the table's nodes
  for (int64_t n = 0; n < grid.intervals(); ++n) {
    const double a = grid.position(n), b = grid.position(n + 1);
    stiffest = std::max(stiffest, (b - a) * std::max(std::abs(c.growthRate(a)), std::abs(c.growthRate(b))));
  }
  return stiffest > traitsOf(Integrator::RK4).stabilityBound ? SolverChoice::Stiff : SolverChoice::Smooth;
}

// The largest relative error of a table's dense output at the check points: of Q against Q(L),
// of w^2, and of Gamma where it is visible.
double interpolationError(const StrandTable& table, const std::vector<CheckPoint>& points) {
  double peak = 0.0;
  for (const StrandNode& n : table.nodes()) peak = std::max(peak, n.gamma);
  const double total = table.totalPower();
  double err = 0.0;
  for (const CheckPoint& p : points) {
    const StrandState dense = table.at(p.s);
    if (total > 0.0) err = std::max(err, std::abs(dense.power - p.state.power) / total);
    err = std::max(err, std::abs(dense.widthSq - p.state.widthSq) / p.state.widthSq);
    if (p.state.gamma >= StrandSolver::kVisible * peak && p.state.gamma > 0.0)
      err = std::max(err, std::abs(dense.gamma - p.state.gamma) / p.state.gamma);
  }
  return err;
}

}  // namespace

AccurateSolve solveToAccuracy(const StrandCoefficients& c, const SolverSettings& settings) {
  constexpr int64_t kMaxSteps = 1'000'000;
  constexpr int kAttempts = 6;
  const double half = 0.5 * settings.accuracy;  // the dense output's share; the march has the other
  SolverSettings s = settings;
  s.integrator = Integrator::Exponential;
  s.policy = StabilityPolicy::Default;
  int64_t steps = std::clamp<int64_t>(settings.steps, 1, kMaxSteps);
  int64_t evaluations = 0;
  AccurateSolve best;
  double bestError = kInfinity;
  bool passed = false;  // best meets the half
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    s.steps = steps;
    const StrandSolver solver(c, s);
    std::vector<CheckPoint> middles;
    StrandSolution solution = solver.solve(&middles);
    evaluations += solution.diagnostics.evaluations;
    const double err = interpolationError(solution.table, middles);
    // The next resolution from the h^4 law of the dense output.
    const double factor = err > 0.0 ? 1.2 * std::pow(err / half, 0.25) : 0.0;
    if (err <= half) {
      if (!passed || steps < best.solver.settings().steps) best = {solver, std::move(solution)}, bestError = err;
      passed = true;
      // Coarser when that would at least halve the table; else this is the one.
      const int64_t coarser = std::max<int64_t>(1, static_cast<int64_t>(std::floor(steps * factor)));
      if (coarser > steps / 2 || steps == 1) break;
      steps = coarser;
    } else {
      if (passed) break;  // a coarser try failed: keep the table that passed
      best = {solver, std::move(solution)};
      bestError = err;
      if (steps >= kMaxSteps) break;
      steps = std::min(kMaxSteps, std::max(2 * steps, static_cast<int64_t>(std::ceil(steps * factor))));
    }
  }
  StrandDiagnostics& d = best.solution.diagnostics;
  d.choice = choiceFor(c, best.solver.nodeGrid());
  d.interpolationError = bestError;
  d.evaluations = evaluations;
  d.errorEstimate += bestError;
  d.inaccurate = d.errorEstimate > settings.accuracy;
  return best;
}

}  // namespace glow
