#include "discharge/solve_trade.h"

#include <tbb/info.h>

#include <algorithm>
#include <chrono>
#include <cmath>

#include "discharge/accurate_solve.h"
#include "discharge/error_budget.h"
#include "discharge/integrators.h"
#include "discharge/node_grid.h"

namespace glow {

namespace {

using Clock = std::chrono::steady_clock;

// The e-folds of |k| along the strand that the default policy controls, growth stopping at
// saturation (k_sat = min(k, 0) there), by the midpoint rule on a coarse grid of the table's own
// spacing: those where the current is visible (within StrandSolver::kVisible of its peak so far),
// and a dip below visibility the current comes back from, whose errors it carries back; a dip it
// never leaves is a tail of exponential steps without control (strand_solver.h).
double controlledEFolds(const StrandCoefficients& c) {
  constexpr int kCells = 256;
  const double floor = std::log(StrandSolver::kVisible);
  const NodeGrid grid(c.length, c.falloffLength, kCells);
  double controlled = 0.0, dip = 0.0;
  double lnGamma = 0.0, lnPeak = 0.0;  // ln(Gamma / Gamma0)
  for (int i = 0; i < kCells; ++i) {
    const double s0 = grid.position(i), s1 = grid.position(i + 1);
    double change = c.growthRate(0.5 * (s0 + s1)) * (s1 - s0);
    if (change > 0.0) change = std::min(change, std::max(0.0, c.saturation - lnGamma));
    const double lo = std::min(lnGamma, lnGamma + change), hi = std::max(lnGamma, lnGamma + change);
    const double above = std::max(0.0, hi - std::max(lo, lnPeak + floor));
    controlled += above;
    dip += std::abs(change) - above;
    lnGamma += change;
    lnPeak = std::max(lnPeak, lnGamma);
    if (lnGamma > lnPeak + floor) {  // back above the floor: the dip was marched and matters
      controlled += dip;
      dip = 0.0;
    }
  }
  return controlled;
}

double factorial(int n) { return n <= 1 ? 1.0 : n * factorial(n - 1); }

int64_t evaluationsFor(double steps, int perStep) {
  return static_cast<int64_t>(std::min(std::ceil(steps) * perStep, static_cast<double>(StrandSolver::kMaxSubsteps) * perStep));
}

double relativeError(double got, double reference) {
  return std::abs(got - reference) / reference;
}

}  // namespace

int64_t estimateEvaluations(const StrandCoefficients& c, const SolverSettings& settings) {
  constexpr int kPerStep = kStepNodes - 1;
  const double steps = static_cast<double>(std::max<int64_t>(1, settings.steps));
  const IntegratorTraits& traits = traitsOf(settings.integrator);
  if (settings.integrator == Integrator::DormandPrince45) {
    const double z = std::min(std::pow(720.0 * settings.tolerance, 1.0 / 6.0), 0.5 * traits.stabilityBound);
    return evaluationsFor(std::max(steps, controlledEFolds(c) / z), traits.evaluationsPerStep);
  }
  if (settings.policy == StabilityPolicy::Raw || settings.integrator == Integrator::Exponential)
    return evaluationsFor(steps, kPerStep);
  const double K = controlledEFolds(c);
  const int p = traits.order;
  const double accurate = std::pow(factorial(p + 1) * kLogShare * marchTolerance(settings) / (K + 1.0), 1.0 / p);
  const double stable = 0.5 * std::min(traits.stabilityBound, traits.positivityBound);
  return evaluationsFor(std::max(steps, K / std::min(accurate, stable)), kPerStep);
}

SolveTrade measureSolveTrade(const GlowField& field, std::span<const DischargeSettings> current,
                             const TradeOptions& options, const std::function<bool()>& cancelled) {
  SolveTrade trade;
  trade.threads = std::max(1, tbb::info::default_concurrency());
  std::vector<size_t> live;
  for (size_t i = 0; i < field.strandCount(); ++i)
    if (!field.strand(i).degenerate()) live.push_back(i);
  trade.strands = live.size();
  // An even sample of the strands: every strand's geometry, but a bounded cost per candidate.
  std::vector<size_t> sample;
  const size_t n = std::min(options.maxSampled, live.size());
  for (size_t j = 0; j < n; ++j) sample.push_back(live[j * live.size() / n]);
  trade.sampled = sample.size();
  if (sample.empty()) {
    trade.complete = true;
    return trade;
  }
  const double scaleToScene =
      static_cast<double>(trade.strands) / static_cast<double>(trade.sampled) / static_cast<double>(trade.threads);
  auto stop = [&] { return cancelled && cancelled(); };

  // The converged reference, as estimateSolveAccuracy has it (Dormand-Prince at 1e-10).
  std::vector<double> reference(sample.size());
  int64_t referenceEvaluations = 0;
  const auto t0 = Clock::now();
  for (size_t j = 0; j < sample.size(); ++j) {
    if (stop()) return trade;
    const StrandSolution s =
        StrandSolver(field.strand(sample[j]).solver.coefficients(), convergedSolver(current[sample[j]].solver)).solve();
    reference[j] = s.table.totalPower();
    referenceEvaluations += s.diagnostics.evaluations;
  }
  trade.referenceMs = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
  trade.nsPerEvaluation = 1e6 * trade.referenceMs / static_cast<double>(std::max<int64_t>(1, referenceEvaluations));

  // The candidates, and the scene's own settings (if it is not one of them), cheapest estimate first.
  std::vector<TradePoint> points;
  const SolverSettings& own = ownSolver(field, current);
  for (StabilityPolicy policy : options.policies)
    for (Integrator integrator : options.integrators)
      for (int64_t steps : options.steps) {
        TradePoint p;
        p.solver = own;
        p.solver.integrator = integrator;
        p.solver.steps = steps;
        p.solver.policy = policy;
        p.solver.accuracy = 0.0;
        p.solver.mode = EvaluationMode::Cached;
        points.push_back(p);
      }
  if (std::none_of(points.begin(), points.end(), [&](const TradePoint& p) { return p.solver == own; })) {
    TradePoint p;
    p.solver = own;
    points.push_back(p);
  }
  for (TradePoint& p : points) {
    for (size_t j : sample) {
      SolverSettings s = p.solver;
      if (s.accuracy > 0.0) s.integrator = Integrator::Exponential;  // what the target chooses (accurate_solve.h)
      p.estimatedEvaluations += estimateEvaluations(field.strand(j).solver.coefficients(), s);
    }
  }
  std::stable_sort(points.begin(), points.end(), [](const TradePoint& a, const TradePoint& b) {
    return a.estimatedEvaluations < b.estimatedEvaluations;
  });

  for (TradePoint& p : points) {
    const double sampleEstimateMs = 1e-6 * trade.nsPerEvaluation * static_cast<double>(p.estimatedEvaluations);
    p.estimatedMs = sampleEstimateMs * scaleToScene;
    p.solveMs = p.estimatedMs;
    if (sampleEstimateMs > options.budgetMs) continue;
    const auto start = Clock::now();
    bool interrupted = false;
    for (size_t j = 0; j < sample.size() && !(interrupted = stop()); ++j) {
      const StrandCoefficients& c = field.strand(sample[j]).solver.coefficients();
      StrandSolution s;
      if (p.solver.accuracy > 0.0) s = solveToAccuracy(c, p.solver).solution;
      else s = StrandSolver(c, p.solver).solve();
      p.evaluations += s.diagnostics.evaluations;
      if (reference[j] > 0.0) p.relativeError = std::max(p.relativeError, relativeError(s.table.totalPower(), reference[j]));
    }
    if (interrupted) return trade;
    p.solveMs = std::chrono::duration<double, std::milli>(Clock::now() - start).count() * scaleToScene;
    p.measured = true;
  }
  markParetoFront(points);
  trade.points = std::move(points);
  markCurrent(trade, own);
  trade.complete = true;
  return trade;
}

const SolverSettings& ownSolver(const GlowField& field, std::span<const DischargeSettings> current) {
  for (size_t i = 0; i < field.strandCount(); ++i)
    if (!field.strand(i).degenerate()) return current[i].solver;
  return current.front().solver;
}

SolverSettings convergedSolver(SolverSettings s) {
  s.integrator = Integrator::DormandPrince45;
  s.tolerance = 1e-10;
  s.accuracy = 0.0;
  s.mode = EvaluationMode::Cached;
  s.policy = StabilityPolicy::Default;
  return s;
}

bool markCurrent(SolveTrade& trade, const SolverSettings& own) {
  bool found = false;
  for (TradePoint& p : trade.points) found |= (p.current = p.solver == own);
  return found;
}

void markParetoFront(std::vector<TradePoint>& points) {
  for (TradePoint& p : points) {
    p.paretoOptimal = p.measured;
    if (!p.measured) continue;
    for (const TradePoint& q : points) {
      if (&q == &p || !q.measured) continue;
      const bool noWorse = q.solveMs <= p.solveMs && q.relativeError <= p.relativeError;
      const bool better = q.solveMs < p.solveMs || q.relativeError < p.relativeError;
      if (noWorse && better) {
        p.paretoOptimal = false;
        break;
      }
    }
  }
}

const TradePoint* findTradePoint(const SolveTrade& trade, const SolverSettings& solver) {
  for (const TradePoint& p : trade.points)
    if (p.solver.integrator == solver.integrator && p.solver.steps == solver.steps &&
        p.solver.policy == solver.policy && p.solver.accuracy == solver.accuracy)
      return &p;
  return nullptr;
}

}  // namespace glow
