#pragma once
// The speed-versus-accuracy trade of a scene's solve (issue 17), what the editor plots next to the
// solver controls: for each integrator, a few table step counts and both stability policies, the
// error of the strands' emitted power against a converged solve and the time to solve them all.
// Measured on an even sample of the strands (a full re-solve per candidate would cost seconds);
// before a candidate runs, its cost is estimated from the step bound (estimateEvaluations), so one
// that would take long is shown as an estimate and not run.
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "discharge/discharge_settings.h"
#include "discharge/glow_field.h"

namespace glow {

// Coefficient evaluations a solve of `c` with `settings` will make, estimated before it runs from
// the step bound of its integrator (0.45 to 1.1 times the count on the strands of
// SolveTrade.TheStepBoundEstimatesTheEvaluationsASolveCounts, stiff and regrowing ones included):
//  - raw policy: exactly the requested steps;
//  - default policy, explicit method of order p: the controller keeps each step's error of
//    ln Gamma, z^{p+1} / (p+1)! at z = h |k|, below its share kLogShare tol z / (K + 1) of the
//    budget (strand_solver.cpp), and h |k| below half the stability bound, so it takes
//    K / min(z, stable) steps, K the e-folds of |k| along the strand that it controls (growth up
//    to saturation, and a dip below visibility only when the current comes back from it);
//  - rk45: steps of error z^6 / 720 = tolerance;
//  - exponential: exact for a piecewise-polynomial k, so the table's steps.
// Every step evaluates the coefficients at the step nodes but the first (kStepNodes - 1).
int64_t estimateEvaluations(const StrandCoefficients& c, const SolverSettings& settings);

// One candidate solve of every strand.
struct TradePoint {
  SolverSettings solver;     // what choosing it sets (accuracy 0: the integrator as given)
  bool current = false;      // the scene's own solver settings
  bool measured = false;     // false: its estimate was above the budget, so it was not run
  double relativeError = 0;  // max over the sample of |Q - Q_ref| / Q_ref (measured only)
  double solveMs = 0;        // wall time to solve all strands on the solve's threads: measured
                             // on the sample and scaled, or (unmeasured) the estimate
  double estimatedMs = 0;    // the estimate before it ran: its evaluations at the measured cost of one
  int64_t evaluations = 0;   // counted over the sample (measured only)
  int64_t estimatedEvaluations = 0;  // over the sample, estimateEvaluations
  bool paretoOptimal = false;  // no other measured point is at least as fast and as accurate
};

struct SolveTrade {
  std::vector<TradePoint> points;
  size_t strands = 0;       // non-degenerate strands of the scene
  size_t sampled = 0;       // of which were solved per candidate
  int threads = 1;          // the solve's parallelism the times are scaled to
  double referenceMs = 0;   // the converged solve of the sample
  double nsPerEvaluation = 0;  // measured: wall time of a coefficient evaluation (all the work of a step)
  bool complete = false;    // every candidate measured or estimated (false: cancelled)
};

struct TradeOptions {
  std::vector<Integrator> integrators = {Integrator::ForwardEuler, Integrator::Midpoint, Integrator::RK4,
                                         Integrator::DormandPrince45, Integrator::Exponential};
  std::vector<int64_t> steps = {16, 64, 256, 1024};
  std::vector<StabilityPolicy> policies = {StabilityPolicy::Default, StabilityPolicy::Raw};
  size_t maxSampled = 48;
  double budgetMs = 1500.0;  // a candidate whose estimate for the sample is above it is not run
};

// The trade of `field`'s strands, each with its resolved settings `current`. `cancelled` is polled
// between strands; when it says so the trade returns what it has (complete = false).
SolveTrade measureSolveTrade(const GlowField& field, std::span<const DischargeSettings> current,
                             const TradeOptions& options = {}, const std::function<bool()>& cancelled = {});

// The converged solve errors are measured against (Dormand-Prince at 1e-10, cached, default
// policy, no target), for a strand whose own settings are `s`: the editor's estimated error and
// the trade's reference.
SolverSettings convergedSolver(SolverSettings s);

// The scene's own solver settings as the trade reads them: its first solved strand's (the
// candidates take everything but integrator, steps, policy and accuracy from it).
const SolverSettings& ownSolver(const GlowField& field, std::span<const DischargeSettings> current);

// Marks the point whose settings are `own` as the scene's choice (and no other); false when none is.
bool markCurrent(SolveTrade& trade, const SolverSettings& own);

// Marks the measured points no other measured point dominates (both faster or as fast and more
// accurate or as accurate, one of them strictly).
void markParetoFront(std::vector<TradePoint>& points);

// The point whose choice is `solver` (integrator, steps, policy; with no accuracy target), or null.
const TradePoint* findTradePoint(const SolveTrade& trade, const SolverSettings& solver);

}  // namespace glow
