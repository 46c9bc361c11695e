#include "discharge/strand_solver.h"

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <optional>

#include "discharge/error_budget.h"
#include "discharge/growth_bound.h"
#include "discharge/integrators.h"

namespace glow {

// The march's own types, members of StrandSolver::March: named, not file-local, as a member of a
// class with linkage must be (GCC's -Wsubobject-linkage, which a unity build reports).
namespace march {

// The coefficients at one position.
struct LocalRates {
  double s = 0.0;
  double alpha = 0.0;      // alpha(s)
  double k = 0.0;          // growth rate k(s), before saturation
  double widthRate = 0.0;  // 4 D / v(s)

  static LocalRates at(const StrandCoefficients& c, double s) {
    const double alpha = c.ionization(s);
    return {s, alpha, alpha - c.lossRate(s), c.widthRate(s)};
  }
};

// The march's state: ln Gamma (-inf once a raw step drove the current to zero), w^2 and Q.
struct LogState {
  double lnGamma = 0.0;
  double widthSq = 0.0;
  double power = 0.0;
  StrandState linear() const { return {std::exp(lnGamma), widthSq, power}; }
};

}  // namespace march

using march::LocalRates;
using march::LogState;

namespace {

// The e-folds of ln Gamma that can matter beyond the growth to saturation: down to invisibility
// and back. The log budget is spread over at most K_max + this many e-folds (plus the length).
const double kRelevantEfolds = 2.0 * std::log(1.0 / StrandSolver::kVisible);

}  // namespace

// The state of one march: the policy, the carried step size, the error accounting and the
// diagnostics being filled in.
struct StrandSolver::March {
  const StrandCoefficients& c;
  const SolverSettings& settings;
  StrandDiagnostics& d;
  const StrandOde ode;
  const IntegratorTraits& traits;
  const double lnGammaSat;
  // The tolerance the steps are controlled to: the policy's, or rk45's own (it also decides when
  // a tail is negligible); a strand is flagged `inaccurate` against the policy's in both cases.
  const double tolerance;
  double logBudgetScale = 1.0;  // 1 / (e-folds the log budget is spread over + 1)
  LogState y;
  double lnPeak = -kInfinity;
  LocalRates here;
  double trialStep = 0.0;  // the controller's next step size (0: the whole interval)
  int64_t budget = kMaxSubsteps;
  int64_t tailBudget = kMaxSubsteps;
  bool tail = false;  // negligible tail, or past the budget: exponential steps, no error control
  // The error accounting: the sum of the steps' log errors of Gamma, the sum of the absolute
  // errors of Q's increments, the largest relative error of w^2 so far, and the tail's bound.
  double logError = 0.0, powerError = 0.0, widthError = 0.0, widthErrorSum = 0.0, tailError = 0.0;
  // Once the growth bound proves the current invisible for good, a relative error of it only
  // reaches the power still to come, at most remainingShare of Q: its log errors are weighted
  // by that share (invisibleLogError) and their budget widened by its inverse.
  bool invisibleForGood = false;
  double remainingShare = 1.0;
  double invisibleLogError = 0.0;
  // The e-folds ln Gamma moves through before it is invisible for good: what the log budget of an
  // explicit method is spread over (measured by an exponential solve first, in march()).
  // (Summed one step late: the step that takes the current below visibility counts only down to
  // the visibility floor once it is known to stay there.)
  double relevantVariation = 0.0;
  struct { double start = 0.0, change = 0.0; } lastStep;  // ln Gamma at its start, and its change
  std::optional<GrowthBound> growth;
  // When set, the kinks the march lands on inside a table interval are recorded: the table's knots.
  std::vector<InteriorKnot>* knots = nullptr;
  double intervalEnd = 0.0;  // of the table interval being marched
  // Under the default policy, steps land on the ion-density profile's knots, where k has kinks:
  // within a step k is then smooth (polynomial, for a linear profile in a uniform field, which the
  // exponential step integrates exactly), and the error estimate is not inflated by a kink.
  std::vector<double> kinks;

  March(const StrandCoefficients& coefficients, const SolverSettings& s, StrandDiagnostics& diag, double scale)
      : c(coefficients),
        settings(s),
        d(diag),
        ode(coefficients),
        traits(traitsOf(s.integrator)),
        lnGammaSat(std::log(coefficients.rootCurrent) + coefficients.saturation),
        tolerance(s.integrator == Integrator::DormandPrince45 ? std::min(s.tolerance, marchTolerance(s))
                                                              : marchTolerance(s)),
        logBudgetScale(scale),
        here(LocalRates::at(coefficients, 0.0)) {
    y.lnGamma = coefficients.rootCurrent > 0.0 ? std::log(coefficients.rootCurrent) : -kInfinity;
    y.widthSq = sqr(coefficients.rootWidth);
    lnPeak = y.lnGamma;
    if (controlled() && c.beta > 0.0 && c.ionDensity > 0.0)
      for (const IonDensityKnot& k : c.ionProfile.knots)
        if (k.u > 0.0 && k.u < 1.0) kinks.push_back(k.u * c.length);
    // First trial step of the adaptive integrator: where the solution changes by about
    // tolerance^(1/5) (its local error then sits near the tolerance), at most the strand.
    if (s.integrator == Integrator::DormandPrince45) {
      const double rate = std::abs(here.k) + c.fieldLogRate(0.0) + c.ionizationVariation(0.0, here.alpha);
      trialStep = std::min(coefficients.length, std::pow(s.tolerance, 0.2) / std::max(rate, 1e-300));
    }
  }

  // The coefficients at s, counted: the work a solve does is its evaluations of them.
  LocalRates at(double s) const {
    ++d.evaluations;
    return LocalRates::at(c, s);
  }
  double growthRateAt(double s) const {
    ++d.evaluations;
    return c.growthRate(s);
  }

  bool controlled() const { return settings.policy == StabilityPolicy::Default; }
  // Whether a step whose error is over its budget is split. Not with an accuracy target: there the
  // table's resolution is the control (accurate_solve.h), the landings and the estimate the same.
  bool errorSubSteps() const { return controlled() && !(settings.accuracy > 0.0); }
  // rk45 is error-controlled under either policy, so it may also end in a negligible tail.
  bool mayEndInTail() const { return controlled() || settings.integrator == Integrator::DormandPrince45; }
  bool saturated() const { return y.lnGamma >= lnGammaSat; }
  bool isExplicit() const {
    return settings.integrator == Integrator::ForwardEuler || settings.integrator == Integrator::Midpoint ||
           settings.integrator == Integrator::RK4;
  }
  double saturatedRate(double k) const { return saturated() && k > 0.0 ? 0.0 : k; }

  // The coefficients of [here.s, here.s + h] at the step nodes. A step of at least the rest of the
  // interval lands exactly on `end` (so the march hits every table node exactly).
  StepCoefficients sample(double h, const LocalRates& end, LocalRates& last) const {
    const bool lands = h >= end.s - here.s;
    if (lands) h = end.s - here.s;
    StepCoefficients sc;
    sc.s = here.s;
    sc.h = h;
    sc.intensityScale = c.intensityScale;
    auto put = [&](int j, const LocalRates& r) {
      sc.k[j] = r.k;
      sc.alpha[j] = r.alpha;
      sc.widthRate[j] = r.widthRate;
    };
    put(0, here);
    for (int j = 1; j < kStepNodes - 1; ++j) put(j, at(here.s + kStepNodeTheta[j] * h));
    last = lands ? end : at(here.s + h);
    put(kStepNodes - 1, last);
    return sc;
  }

  // Applies a step to the state, with the clamps of MODEL.md section 3c, and does the bookkeeping.
  void accept(const StepResult& r, const StepError& e, const StepCoefficients& sc, const LocalRates& end) {
    ++d.substeps;
    bool clamped = false;
    const double lnGamma0 = y.lnGamma;
    if (lnGamma0 > -kInfinity) {
      double kmax = 0.0, decay = 0.0;
      for (int j = 0; j < kStepNodes; ++j) {
        kmax = std::max(kmax, std::abs(sc.k[j]));
        decay = std::max(decay, -saturatedRate(sc.k[j]));
      }
      d.maxTakenRate = std::max(d.maxTakenRate, sc.h * kmax);
      if (!tail && sc.h * decay > traits.stabilityBound) d.unstable = true;  // the tail is exponential
      // Gamma: a negative or NaN amplification is clamped to zero; the ceiling to Gamma_sat.
      double lnGamma = lnGamma0 + r.logGrowth;
      if (std::isnan(lnGamma) || r.logGrowth == -kInfinity) {
        lnGamma = -kInfinity;
        clamped |= !(r.amplification >= 0.0);  // Euler's R = 0 at h k = -1 extinguishes exactly
      }
      // (A growing step within 1e-9 of the ceiling is on it: a step landed on the crossing reaches
      // it only to rounding, and must not leave the next a sliver of headroom to land on again.)
      if (lnGamma >= lnGammaSat || (r.logGrowth > 0.0 && lnGamma >= lnGammaSat - 1e-9)) {
        lnGamma = lnGammaSat;
        d.saturated = true;
      }
      // Q: the power emitted by the current at the step's start, per unit current, scaled.
      double gained = std::exp(lnGamma0 + r.powerScale) * r.power;
      if (!(gained >= 0.0)) {  // negative (an oscillating raw step) or NaN
        gained = 0.0;
        clamped = true;
      }
      y.power += gained;
      y.lnGamma = lnGamma;
      if (!tail) {
        if (invisibleForGood) invisibleLogError += e.logGamma * std::min(1.0, remainingShare);
        else logError += e.logGamma;
        if (!invisibleForGood && std::isfinite(lnGamma)) {
          relevantVariation += std::abs(lastStep.change);  // the step before was still relevant
          lastStep = {lnGamma0, lnGamma - lnGamma0};
        }
        powerError += std::isfinite(e.power) ? e.power * gained : gained;
      }
    }
    if (!(r.widthGain >= 0.0)) clamped = true;
    else y.widthSq += r.widthGain;
    if (!(y.power <= kStateLimit)) {
      y.power = kStateLimit;
      clamped = true;
    }
    if (!(y.widthSq <= kStateLimit)) {
      y.widthSq = kStateLimit;
      clamped = true;
    }
    if (clamped) {
      d.clamped = true;
      ++d.clampedSteps;
    }
    lnPeak = std::max(lnPeak, y.lnGamma);
    if (!tail) {
      widthErrorSum += std::isfinite(e.widthGain) ? e.widthGain * r.widthGain : r.widthGain;
      widthError = std::max(widthError, widthErrorSum / y.widthSq);
    }
    here = end;
  }

  // How far a step's estimated errors are from the policy's budget (<= 1 is within it). An
  // increment below kNegligibleIncrement of what it adds to is exempt from its relative bound (its
  // absolute error still enters the estimate): denormal powers have no meaningful digits.
  double errorRatio(const StepResult& r, const StepError& e, const StepCoefficients& sc) {
    static constexpr double kNegligibleIncrement = 1e-12;
    const double incrementBudget = kIncrementShare * tolerance;
    double ratio = r.widthGain <= kNegligibleIncrement * y.widthSq ? 0.0 : e.widthGain / incrementBudget;
    if (y.lnGamma > -kInfinity) {
      double kmax = 0.0;
      for (double k : sc.k) kmax = std::max(kmax, std::abs(saturatedRate(k)));
      // Visible: the share spread over the relevant e-folds. Invisible for good: errors reach at
      // most remainingShare of Q, which falls with the current, so a budget growing as its inverse
      // square root keeps the weighted sum below kInvisibleLogShare (sum h|k| sqrt(share) <= 2).
      double extent = sc.h * kmax;
      // A step that takes the current below visibility, where the growth bound then proves it
      // stays, moves only its e-folds above the floor through what can matter (at least one: a
      // step starting just above the floor must still get somewhere).
      const double floor = lnPeak + std::log(kVisible), lnEnd = y.lnGamma + r.logGrowth;
      if (!invisibleForGood && mayEndInTail() && y.lnGamma > floor && lnEnd < floor && invisibleFrom(sc.s + sc.h, lnEnd))
        extent = std::min(extent, std::max(1.0, y.lnGamma - floor));
      extent += sc.h / c.length;
      const double logBudget = invisibleForGood
                                   ? kInvisibleLogShare * tolerance * extent / (3.0 * std::sqrt(std::min(1.0, remainingShare)))
                                   : kLogShare * tolerance * extent * logBudgetScale;
      const double gained = std::exp(y.lnGamma + r.powerScale) * r.power;
      const bool negligible = std::abs(gained) <= kNegligibleIncrement * y.power;
      ratio = std::max({ratio, e.logGamma / logBudget, negligible ? 0.0 : e.power / incrementBudget});
      if (!(r.power >= 0.0)) ratio = kInfinity;  // a negative emitted power is never accepted
    }
    return ratio <= kInfinity ? ratio : kInfinity;  // NaN (an overflowing trial step) rejects
  }

  // A fixed-step method's step on `sc` with its error estimate (against the exponential
  // integrator's fine rule for the explicit methods, the embedded coarse rule for itself; with an
  // accuracy target, the sharper estimate of its power's error that certifies it).
  ExponentialStep methodStep(const StepCoefficients& sc) const {
    if (!isExplicit()) {
      ExponentialStep out = exponentialStep(sc, saturated(), lnGammaSat - y.lnGamma);
      if (settings.accuracy > 0.0)
        out.error.power = exponentialPowerError(sc, saturated(), out.result, out.error.power);
      return out;
    }
    const StepResult reference = exponentialReference(sc, saturated());
    ExponentialStep out;
    out.result = explicitStep(settings.integrator, sc, saturated());
    const double logDifference = out.result.logGrowth - reference.logGrowth;
    out.error.logGamma = std::isfinite(logDifference) ? std::abs(logDifference) : kInfinity;
    out.error.power = relativePowerDifference(out.result, reference);
    out.error.widthGain = relativeWidthDifference(out.result, reference);
    return out;
  }

  // The first s in the step where k changes from positive to negative: regula falsi with the
  // Illinois modification (a few evaluations of k, where bisection takes fifty) between the
  // sampled nodes that bracket it; beyond the step when there is none.
  double rateZero(const StepCoefficients& sc) const {
    if (!(sc.k[0] > 0.0)) return kInfinity;
    for (int j = 1; j < kStepNodes; ++j) {
      if (sc.k[j] > 0.0) continue;
      double lo = sc.s + kStepNodeTheta[j - 1] * sc.h, hi = sc.s + kStepNodeTheta[j] * sc.h;
      double kLo = sc.k[j - 1], kHi = sc.k[j];  // kLo > 0 >= kHi
      int side = 0;  // which end the last two iterates kept
      for (int it = 0; it < 60 && hi - lo > 1e-15 * hi; ++it) {
        const double mid = std::clamp(lo + (hi - lo) * kLo / (kLo - kHi), lo, hi);
        const double k = growthRateAt(mid);
        if (k > 0.0) {
          lo = mid, kLo = k;
          if (side == -1) kHi *= 0.5;
          side = -1;
        } else {
          hi = mid, kHi = k;
          if (side == 1) kLo *= 0.5;
          side = 1;
        }
        if (k == 0.0) return mid;
      }
      return hi;
    }
    return kInfinity;
  }

  // Smallest step that still moves s: below it a step is taken whatever its error.
  double minimumStep() const { return std::max(1e-14 * std::abs(here.s), 1e-300); }

  // One accepted step towards `end` (the table node): controlled (default policy), or exactly the
  // interval (raw). The exponential integrator also lands on the saturation crossing.
  void fixedMethodStep(const LocalRates& end) {
    const double rest = end.s - here.s;
    const double stableRate = 0.5 * std::min(traits.stabilityBound, traits.positivityBound);
    const int order = isExplicit() ? traits.order : 4;  // the estimate's order (4: the coarse rule)
    double h = controlled() && trialStep > 0.0 ? std::min(rest, trialStep) : rest;
    for (int landing = 0;;) {
      LocalRates last;
      const StepCoefficients sc = sample(h, end, last);
      const ExponentialStep step = methodStep(sc);
      --budget;
      const bool atFloor = h <= minimumStep() || budget <= 0;
      if (!isExplicit() && step.saturationTheta < 1.0 && landing < 3 && !atFloor) {
        h *= std::max(step.saturationTheta, 1e-6);  // land on Gamma_sat, then go on saturated
        ++landing;
        continue;
      }
      // Saturated with k turning negative inside the step: land on k = 0, where k_sat = min(k, 0)
      // has its kink, so that no step straddles it (a kink would keep every estimate high).
      if (controlled() && saturated() && landing < 3 && !atFloor) {
        const double zero = rateZero(sc);
        if (zero < sc.s + sc.h) {
          h = std::max(zero - sc.s, minimumStep());
          ++landing;
          continue;
        }
      }
      if (!controlled()) {
        accept(step.result, step.error, sc, last);
        return;
      }
      if (isExplicit() && !atFloor && y.lnGamma > -kInfinity) {
        double kmax = 0.0;
        for (double k : sc.k) kmax = std::max(kmax, std::abs(saturatedRate(k)));
        if (h * kmax > stableRate) {  // keep explicit steps inside their stability bound
          ++d.rejectedSteps;
          h = std::max(0.9 * stableRate / kmax, minimumStep());
          continue;
        }
      }
      // Without error sub-steps (an accuracy target) a step is rejected only for a negative or
      // NaN power (an infinite ratio); else it is within budget.
      const double ratio = errorRatio(step.result, step.error, sc);
      const double err = errorSubSteps() || !(ratio < kInfinity) ? ratio : 0.0;
      if (err <= 1.0 || atFloor) {
        accept(step.result, step.error, sc, last);
        trialStep = h * std::clamp(err > 0.0 ? 0.9 * std::pow(err, -1.0 / (order + 1)) : 5.0, 0.2, 5.0);
        return;
      }
      ++d.rejectedSteps;
      h = std::max(h * std::clamp(0.9 * std::pow(err, -1.0 / (order + 1)), 0.1, 0.9), minimumStep());
    }
  }

  // Dormand-Prince with the usual controller (Hairer, Norsett, Wanner, Solving ODEs I, II.4), on a
  // unit current: err = max_i |e_i| / (rtol scale_i), scale the larger of the values before and
  // after the step (w0^2 added for w^2); accept when err <= 1, h <- h clamp(0.9 err^(-1/5), 0.2, 5).
  void adaptiveStep(const LocalRates& end) {
    const double rtol = settings.tolerance;
    const double gamma0 = std::exp(y.lnGamma);
    double landing = kInfinity;  // a step shortened to end on the saturation crossing
    for (int landings = 0;;) {
      const double rest = end.s - here.s;
      const bool last = std::min(trialStep, landing) >= rest;
      const double h = last ? rest : std::min(trialStep, landing);
      const bool sat = saturated();
      const EmbeddedStep trial = dormandPrinceStep(ode, here.s, StrandState{1.0, y.widthSq, 0.0}, h, sat);
      d.evaluations += traitsOf(Integrator::DormandPrince45).evaluationsPerStep;  // its stages
      --budget;
      // A step that grows past Gamma_sat would emit with an unsaturated current beyond it, and
      // neither rule of the pair sees the kink of k_sat there: shorten it to end on the crossing
      // (ln Gamma about linear in s over a step), as the exponential integrator does.
      const double overshoot = std::log(std::max(trial.solution.gamma, DBL_MIN)) - (lnGammaSat - y.lnGamma);
      if (!sat && overshoot > 1e-9 && landings < 4 && h > minimumStep() && budget > 0) {
        const double growth = std::log(trial.solution.gamma);
        landing = std::max(h * (lnGammaSat - y.lnGamma) / growth, minimumStep());
        ++landings;
        continue;
      }
      const double gained = gamma0 * trial.solution.power, gainError = gamma0 * std::abs(trial.error.power);
      const double err = std::max(
          {std::abs(trial.error.gamma) / (rtol * std::max(1.0, std::abs(trial.solution.gamma))),
           std::abs(trial.error.widthSq) / (rtol * (sqr(c.rootWidth) + std::max(y.widthSq, trial.solution.widthSq))),
           gainError > 0.0 ? gainError / (rtol * (y.power + std::abs(gained))) : 0.0});
      const bool accepted = err <= 1.0 || h <= minimumStep() || budget <= 0;
      if (accepted) {
        StepResult r;
        r.amplification = trial.solution.gamma;
        r.logGrowth = r.amplification > 0.0 ? std::log(r.amplification) : -kInfinity;
        r.power = trial.solution.power;
        r.widthGain = trial.solution.widthSq - y.widthSq;
        StepError e;
        e.logGamma = std::abs(trial.error.gamma) / std::max(std::abs(trial.solution.gamma), DBL_MIN);
        e.power = trial.solution.power > 0.0 ? std::abs(trial.error.power) / trial.solution.power : 0.0;
        e.widthGain = r.widthGain > 0.0 ? std::abs(trial.error.widthSq) / r.widthGain : 0.0;
        StepCoefficients sc;  // for the step-rate diagnostics: k at both ends
        sc.h = h;
        const LocalRates next = last ? end : at(here.s + h);
        sc.k.fill(here.k);
        sc.k.back() = next.k;
        accept(r, e, sc, next);
      } else {
        ++d.rejectedSteps;
      }
      trialStep = h * std::clamp(err > 0.0 ? 0.9 * std::pow(err, -0.2) : 5.0, 0.2, 5.0);
      if (accepted) return;
    }
  }

  // The negligible tail (and the remainder past the budget): exponential steps over the rest of
  // the interval, split only where the fine and coarse rules disagree by more than an e-fold (so
  // values stay meaningful), and on the saturation crossing.
  void tailStep(const LocalRates& end) {
    double h = end.s - here.s;
    for (;;) {
      LocalRates last;
      const StepCoefficients sc = sample(h, end, last);
      const ExponentialStep step = exponentialStep(sc, saturated(), lnGammaSat - y.lnGamma);
      const bool canSplit = --tailBudget > 0 && h > minimumStep();
      // An e-fold of disagreement, or rounding where the growth itself is beyond 1e9 e-folds.
      const double slack = std::max(1.0, 1e-9 * std::abs(step.result.logGrowth));
      const bool meaningful = step.error.logGamma <= slack && step.result.power >= 0.0 &&
                              step.result.power < kInfinity;
      if (canSplit && (!meaningful || step.saturationTheta < 1.0)) {
        h *= step.saturationTheta < 1.0 ? std::max(step.saturationTheta, 1e-6) : 0.25;
        continue;
      }
      accept(step.result, step.error, sc, last);
      return;
    }
  }

  // Once the current is invisible, the growth bound says whether it stays so; then what it can still
  // emit bounds how much its errors matter, and when that is at most kTailShare of the tolerance
  // of Q, the rest is a negligible tail.
  // Whether a current of ln Gamma = lnGamma at s can never again reach visibility (the growth
  // bound, built on first use).
  bool invisibleFrom(double s, double lnGamma) {
    if (!growth) growth.emplace(c);
    return std::min(lnGamma + growth->at(s), lnGammaSat) < lnPeak + std::log(kVisible);
  }

  void updateVisibility() {
    if (tail || !mayEndInTail() || !(y.lnGamma < lnPeak + std::log(kVisible))) return;
    if (!invisibleFrom(here.s, y.lnGamma)) return;
    if (!invisibleForGood) {  // the step that went below visibility counts only down to it
      const double floor = lnPeak + std::log(kVisible);
      relevantVariation += std::clamp(lastStep.start - floor, 0.0, std::abs(lastStep.change));
      lastStep = {};
    }
    invisibleForGood = true;
    // alpha is non-increasing along s, so alpha(here) bounds it on the rest of the strand.
    const double rest = c.intensityScale * here.alpha * std::exp(y.lnGamma + growth->lnIntegralFrom(here.s));
    remainingShare = y.power > 0.0 ? rest / y.power : (rest > 0.0 ? kInfinity : 0.0);
    if (!(remainingShare <= kTailShare * tolerance)) return;
    tail = true;
    tailError = remainingShare;
    d.negligibleFrom = here.s;
  }

  // One table interval [here.s, sEnd].
  void advance(double sEnd) {
    ++d.steps;
    const LocalRates end = at(sEnd);
    if (y.lnGamma > -kInfinity)
      d.maxStepRate = std::max(d.maxStepRate, (sEnd - here.s) * std::max(std::abs(here.k), std::abs(end.k)));
    // Landings inside the interval, in order: the profile's kinks (knots of the table).
    intervalEnd = sEnd;
    // A kink on the node itself is recorded too: no piece of the dense output crosses it, but
    // dense_output_error.h must not compare across it either.
    auto kink = std::upper_bound(kinks.begin(), kinks.end(), here.s);
    for (; kink != kinks.end() && *kink < sEnd; ++kink) {
      advanceTo(at(*kink));
      if (knots && here.s == *kink) knots->push_back({here.s, node(), saturatedRate(here.k)});
    }
    advanceTo(end);
    if (knots && kink != kinks.end() && *kink == sEnd) knots->push_back({sEnd, node(), saturatedRate(here.k)});
  }

  void advanceTo(const LocalRates& end) {
    const double sEnd = end.s;
    while (here.s < sEnd) {
      if (!tail && budget <= 0) {
        d.stepLimit = true;
        tail = true;
      }
      const bool wasSaturated = saturated();
      if (tail) tailStep(end);
      else if (settings.integrator == Integrator::DormandPrince45) adaptiveStep(end);
      else fixedMethodStep(end);
      updateVisibility();
      // A step that ended on the saturation crossing inside the interval: a knot whose slope of
      // ln Gamma drops from k to k_sat there.
      if (knots && !wasSaturated && saturated() && here.s < intervalEnd) knots->push_back({here.s, node(), here.k});
    }
  }

  void finish() {
    relevantVariation += std::abs(lastStep.change);
    lastStep = {};
    d.errorEstimate = std::max(
        logError + invisibleLogError + (y.power > 0.0 ? powerError / y.power : 0.0) + tailError, widthError);
    d.inaccurate = d.errorEstimate > marchTolerance(settings);
  }

  // The table node of the current state, with the rates at `at` (its position).
  StrandNode node() const { return nodeAt(here); }
  StrandNode nodeAt(const LocalRates& at) const {
    StrandNode n;
    n.lnGamma = y.lnGamma;
    n.gamma = std::exp(y.lnGamma);
    n.widthSq = y.widthSq;
    n.power = y.power;
    n.alpha = at.alpha;
    n.rate = saturatedRate(at.k);
    n.widthRate = at.widthRate;
    n.powerDensity = c.intensityScale * at.alpha * n.gamma;
    return n;
  }
};

StrandSolver::StrandSolver(const StrandCoefficients& coefficients, const SolverSettings& settings)
    : coefficients_(coefficients), settings_(settings) {
  settings_.steps = std::max<int64_t>(1, settings_.steps);
}

template <typename OnNode>
StrandState StrandSolver::march(double sEnd, StrandDiagnostics& d, OnNode&& onNode,
                                std::vector<InteriorKnot>* knots) const {
  const NodeGrid grid = nodeGrid();
  // The e-folds an explicit method's log budget is spread over, as an exponential solve of the
  // whole strand measures them (a few dozen steps, against the thousands Euler takes; always the
  // whole strand, so that point-wise lookups take the very steps of the cached solve).
  double scale = 1.0 / (coefficients_.saturation + kRelevantEfolds + 1.0);
  const bool explicitMethod = settings_.integrator == Integrator::ForwardEuler ||
                              settings_.integrator == Integrator::Midpoint || settings_.integrator == Integrator::RK4;
  if (explicitMethod && settings_.policy == StabilityPolicy::Default) {
    SolverSettings exponential = settings_;
    exponential.integrator = Integrator::Exponential;
    StrandDiagnostics ignored;
    March probe(coefficients_, exponential, ignored, scale);
    for (int64_t i = 0; i < grid.intervals() && !probe.tail; ++i) probe.advance(grid.position(i + 1));
    probe.finish();
    scale = 1.0 / (probe.relevantVariation + 1.0);
  }
  d = StrandDiagnostics{};
  March m(coefficients_, settings_, d, scale);
  m.knots = knots;
  onNode(0, m.node());
  double s0 = 0.0;
  for (int64_t i = 0; i < grid.intervals(); ++i) {
    const double s1 = grid.position(i + 1);
    if (sEnd < s1) {
      if (sEnd > s0) m.advance(sEnd);
      break;
    }
    m.advance(s1);
    onNode(i + 1, m.node());
    s0 = s1;
  }
  m.finish();
  return m.y.linear();
}

StrandSolution StrandSolver::solve() const {
  StrandSolution out;
  std::vector<StrandNode> nodes(static_cast<size_t>(settings_.steps) + 1);
  std::vector<InteriorKnot> knots;
  march(
      coefficients_.length, out.diagnostics,
      [&](int64_t i, const StrandNode& node) { nodes[static_cast<size_t>(i)] = node; }, &knots);
  out.table = StrandTable(nodeGrid(), coefficients_.saturatedCurrent(), std::move(nodes), std::move(knots));
  return out;
}

StrandState StrandSolver::integrateTo(double s, StrandDiagnostics* diagnostics) const {
  StrandDiagnostics local;
  const double target = std::clamp(s, 0.0, coefficients_.length);
  return march(target, diagnostics ? *diagnostics : local, [](int64_t, const StrandNode&) {}, nullptr);
}

}  // namespace glow
