#include "discharge/accurate_solve.h"

#include <algorithm>
#include <cmath>

#include "discharge/dense_output_error.h"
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

}  // namespace

AccurateSolve solveToAccuracy(const StrandCoefficients& c, const SolverSettings& settings) {
  constexpr int64_t kMaxSteps = 1'000'000;
  constexpr int kAttempts = 8;
  constexpr int64_t kFirstSteps = 4;
  constexpr double kAim = 0.8;  // of the target, for the next table: a margin on the h^p law
  const double target = settings.accuracy;
  SolverSettings s = settings;
  s.integrator = Integrator::Exponential;
  s.policy = StabilityPolicy::Default;
  int64_t steps = kFirstSteps;
  int64_t evaluations = 0;
  AccurateSolve best;
  double bestDense = kInfinity, bestTotal = kInfinity;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    s.steps = steps;
    const StrandSolver solver(c, s);
    StrandSolution solution = solver.solve();
    evaluations += solution.diagnostics.evaluations;
    const double dense = denseOutputError(solution.table);
    const double total = solution.diagnostics.errorEstimate + dense;
    const int64_t previous = best.solver.settings().steps;
    const double previousTotal = bestTotal;
    best = {solver, std::move(solution)};
    bestDense = dense;
    bestTotal = total;
    if (total <= target || steps >= kMaxSteps) break;
    // Both halves fall as h^4 (the exponential step's coarse rule, the cubic Hermite); slower
    // before they are asymptotic, or at a kink the table has no knot for: the order observed
    // since the last table, within [1, 4].
    double order = 4.0;
    if (attempt > 0 && previousTotal > total && std::isfinite(previousTotal))
      order = std::clamp(std::log(previousTotal / total) / std::log(double(steps) / double(previous)), 1.0, 4.0);
    const double factor = std::isfinite(total) ? std::pow(total / (kAim * target), 1.0 / order) : 2.0;
    steps = std::min(kMaxSteps, std::max(steps + 1, static_cast<int64_t>(std::ceil(steps * factor))));
  }
  StrandDiagnostics& d = best.solution.diagnostics;
  d.choice = choiceFor(c, best.solver.nodeGrid());
  d.interpolationError = bestDense;
  d.evaluations = evaluations;
  d.errorEstimate = bestTotal;
  d.inaccurate = !(bestTotal <= target);
  return best;
}

}  // namespace glow
