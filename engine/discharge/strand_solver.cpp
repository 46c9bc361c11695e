#include "discharge/strand_solver.h"

#include <algorithm>
#include <cfloat>

#include "discharge/integrators.h"

namespace glow {

// The coefficients' rates at one position, evaluated once and reused by the step-size control
// and the diagnostics of the (sub-)step that starts or ends there.
struct LocalRates {
  double s = 0.0;
  double alpha = 0.0;      // alpha(s)
  double k = 0.0;          // growth rate k(s), before saturation
  double variation = 0.0;  // fieldLogRate + ionizationVariation + ionProfileVariation

  static LocalRates at(const StrandCoefficients& c, double s) {
    const double alpha = c.ionization(s);
    return {s, alpha, alpha - c.lossRate(s),
            c.fieldLogRate(s) + c.ionizationVariation(s, alpha) + c.ionProfileVariation(s)};
  }
};

// The state of one march: the ODE, the policy, the adaptive step carried from one table interval
// to the next, and the diagnostics being filled in.
struct StrandSolver::March {
  // Below this fraction of the strand's peak current so far, Gamma is invisible (docs/solver.md).
  static constexpr double kVisible = 1e-7;

  const StrandCoefficients& c;
  const SolverSettings& settings;
  StrandDiagnostics& d;
  StrandOde ode;
  const IntegratorTraits& traits;
  double extinction;
  double adaptiveStep = 0.0;
  int64_t budget = kMaxSubsteps;
  double peakGamma = 0.0;
  LocalRates here;  // rates at the current position

  March(const StrandCoefficients& coefficients, const SolverSettings& s, StrandDiagnostics& diag)
      : c(coefficients),
        settings(s),
        d(diag),
        ode(coefficients),
        traits(traitsOf(s.integrator)),
        extinction(kExtinction * coefficients.rootCurrent),
        here(LocalRates::at(coefficients, 0.0)) {
    // First trial step of the adaptive integrator: where the solution changes by about
    // tolerance^(1/5) (its local error then sits near the tolerance), at most the strand.
    const double rate = std::abs(here.k) + here.variation;
    adaptiveStep = std::min(coefficients.length, std::pow(s.tolerance, 0.2) / std::max(rate, 1e-300));
  }

  // rho: how fast the solution changes per unit length at `r`. A sub-step of the default
  // policy keeps h rho <= substepBound at both of its ends: ln v (hence w^2's integrand and
  // beta P / v), alpha / alpha0 and P / P_max change by at most that much, and for the explicit
  // methods also the growth exponent (the exponential integrator is exact in it). The Gamma
  // terms drop out once the channel is extinct, and once Gamma is invisible (below kVisible of
  // the peak so far) the growth term only has to respect stability and positivity,
  // h |k| <= half the smaller bound: a stiff decay costs accurate steps only while it is seen.
  double variationRate(const LocalRates& r, double gamma) const {
    if (!(gamma > 0.0)) return c.fieldLogRate(r.s);
    double rho = r.variation;
    if (traits.stiffnessLimited) {
      const double stable = 0.5 * std::min(traits.stabilityBound, traits.positivityBound);
      const double weight = gamma > kVisible * peakGamma ? 1.0 : traits.substepBound / stable;
      rho += weight * std::abs(ode.saturatedRate(r.k, gamma));
    }
    return rho;
  }

  // min(1, loss / alpha): how much of the power integral the exponential integrator models.
  static double lossShare(const LocalRates& r) {
    const double loss = r.alpha - r.k;
    return r.alpha > loss ? loss / r.alpha : 1.0;
  }

  // No NaN, Inf or negative density leaves the solver (MODEL.md section 3c).
  StrandState sanitize(StrandState y, const StrandState& prev) const {
    bool clamped = false;
    if (!(y.gamma >= 0.0)) {  // negative or NaN
      y.gamma = 0.0;
      clamped = true;
    }
    if (y.gamma >= ode.gammaSat) {  // includes +Inf
      y.gamma = ode.gammaSat;
      d.saturated = true;
    }
    if (y.gamma < extinction) y.gamma = 0.0;
    auto nonDecreasing = [&](double value, double previous) {
      if (!(value >= previous)) {  // decreasing or NaN
        clamped = true;
        return previous;
      }
      if (value > kStateLimit) {
        clamped = true;
        return std::max(previous, kStateLimit);
      }
      return value;
    };
    y.widthSq = nonDecreasing(y.widthSq, prev.widthSq);
    y.power = nonDecreasing(y.power, prev.power);
    if (clamped) {
      d.clamped = true;
      ++d.clampedSteps;
    }
    return y;
  }

  // Takes the step [here.s, end.s] with `step` and does the bookkeeping: max h|k| (k at both
  // ends, unsaturated: saturation never removes losses), and `unstable` when a live step ran
  // beyond the stability bound on k < 0.
  template <typename Step>
  StrandState take(const StrandState& y, const LocalRates& end, Step&& step) {
    const double h = end.s - here.s;
    ++d.substeps;
    --budget;
    if (y.gamma > 0.0) {
      d.maxTakenRate = std::max(d.maxTakenRate, h * std::max(std::abs(here.k), std::abs(end.k)));
      if (h * std::max({0.0, -here.k, -end.k}) > traits.stabilityBound) d.unstable = true;
    }
    const StrandState next = sanitize(step(here.s, y, h), y);
    peakGamma = std::max(peakGamma, next.gamma);
    here = end;
    return next;
  }

  StrandState fixedStep(double s, const StrandState& y, double h) const {
    return integratorStep(settings.integrator, ode, s, y, h);
  }

  // Default policy for the fixed-step integrators: split [here.s, node.s] into sub-steps with
  // h rho <= substepBound (MODEL.md section 3b).
  StrandState substepped(StrandState y, const LocalRates& node) {
    const double sEnd = node.s;
    const double bound = traits.substepBound;
    const double minStep = 1e-12 * (sEnd - here.s);
    while (here.s < sEnd) {
      double sub = sEnd - here.s;
      LocalRates end = node;  // first try the rest of the interval
      for (int i = 0; i < 4 && budget > 0; ++i) {
        double rho = std::max(variationRate(here, y.gamma), variationRate(end, y.gamma));
        // The exponential integrator takes k as constant within a step for the loss part of
        // the power integral: h |k(end) - k(start)| loss / alpha bounds that model's error.
        if (!traits.stiffnessLimited && y.gamma > 0.0)
          rho += 2.0 * std::abs(ode.saturatedRate(end.k, y.gamma) - ode.saturatedRate(here.k, y.gamma)) *
                 std::max(lossShare(here), lossShare(end));
        if (sub * rho <= bound) break;
        sub = std::max(0.9 * bound / rho, minStep);  // (also when rho is not finite)
        end = LocalRates::at(c, here.s + sub);
      }
      if (budget <= 0) d.stepLimit = true;
      if (sub >= sEnd - here.s) end = node;  // land exactly on the node
      y = take(y, end, [&](double s, const StrandState& x, double h) { return fixedStep(s, x, h); });
    }
    return y;
  }

  // Dormand-Prince with the usual controller (Hairer, Norsett, Wanner, Solving ODEs I, II.4):
  // err = max_i |e_i| / (atol_i + rtol max(|y_i|, |y_i'|)), accept when err <= 1,
  // h <- h clamp(0.9 err^(-1/5), 0.2, 5). atol is rtol times each component's scale: the
  // extinction current for Gamma (so the control is relative down to extinction), w0^2 for w^2.
  double errorNorm(const StrandState& e, const StrandState& a, const StrandState& b) const {
    const double rtol = settings.tolerance;
    auto ratio = [&](double err, double x0, double x1, double scale) {
      return std::abs(err) / (rtol * (scale + std::max(std::abs(x0), std::abs(x1))) + DBL_MIN);
    };
    const double norm = std::max({ratio(e.gamma, a.gamma, b.gamma, extinction),
                                  ratio(e.widthSq, a.widthSq, b.widthSq, sqr(c.rootWidth)),
                                  ratio(e.power, a.power, b.power, 0.0)});
    return std::isfinite(norm) ? norm : 1e10;
  }

  StrandState adaptive(StrandState y, double sEnd) {
    const double minStep = 1e-14 * c.length;
    double step = adaptiveStep;
    while (here.s < sEnd) {
      const bool last = step >= sEnd - here.s || budget <= 0;
      const double sub = last ? sEnd - here.s : step;
      if (budget <= 0) d.stepLimit = true;
      const EmbeddedStep trial = dormandPrinceStep(ode, here.s, y, sub);
      const double err = errorNorm(trial.error, y, trial.solution);
      if (err <= 1.0 || sub <= minStep || budget <= 0) {
        LocalRates end = LocalRates::at(c, last ? sEnd : here.s + sub);
        if (last) end.s = sEnd;
        y = take(y, end, [&](double, const StrandState&, double) { return trial.solution; });
      } else {
        ++d.rejectedSteps;
        --budget;
      }
      step = sub * std::clamp(err > 0.0 ? 0.9 * std::pow(err, -0.2) : 5.0, 0.2, 5.0);
    }
    adaptiveStep = step;
    return y;
  }

  // One table interval [here.s, sEnd].
  StrandState advance(const StrandState& y, double sEnd) {
    ++d.steps;
    const LocalRates end = LocalRates::at(c, sEnd);
    if (y.gamma > 0.0)
      d.maxStepRate = std::max(d.maxStepRate, (sEnd - here.s) * std::max(std::abs(here.k), std::abs(end.k)));
    if (settings.integrator == Integrator::DormandPrince45) return adaptive(y, sEnd);
    if (settings.policy == StabilityPolicy::Default && std::isfinite(traits.substepBound))
      return substepped(y, end);
    return take(y, end, [&](double s, const StrandState& x, double h) { return fixedStep(s, x, h); });
  }
};

StrandSolver::StrandSolver(const StrandCoefficients& coefficients, const SolverSettings& settings)
    : coefficients_(coefficients), settings_(settings) {
  settings_.steps = std::max<int64_t>(1, settings_.steps);
}

template <typename OnNode>
StrandState StrandSolver::march(double sEnd, StrandDiagnostics& d, OnNode&& onNode) const {
  March m(coefficients_, settings_, d);
  const NodeGrid grid = nodeGrid();
  const int64_t n = grid.intervals();
  auto node = [&](int64_t i) { return grid.position(i); };
  StrandState y{coefficients_.rootCurrent, sqr(coefficients_.rootWidth), 0.0};
  y = m.sanitize(y, StrandState{0.0, 0.0, 0.0});
  m.peakGamma = y.gamma;
  onNode(0, y, m.here);
  for (int64_t i = 0; i < n; ++i) {
    const double s0 = node(i), s1 = node(i + 1);
    if (sEnd < s1) return sEnd > s0 ? m.advance(y, sEnd) : y;
    y = m.advance(y, s1);
    onNode(i + 1, y, m.here);
  }
  return y;
}

StrandSolution StrandSolver::solve() const {
  StrandSolution out;
  const StrandOde ode(coefficients_);
  std::vector<StrandNode> nodes(static_cast<size_t>(settings_.steps) + 1);
  march(coefficients_.length, out.diagnostics, [&](int64_t i, const StrandState& y, const LocalRates& rates) {
    StrandNode& node = nodes[static_cast<size_t>(i)];
    node.gamma = y.gamma;
    node.widthSq = y.widthSq;
    node.power = y.power;
    node.alpha = rates.alpha;
    node.rate = ode.saturatedRate(rates.k, y.gamma);
    node.widthRate = coefficients_.widthRate(rates.s);
    node.powerDensity = coefficients_.intensityScale * rates.alpha * y.gamma;
  });
  out.table = StrandTable(nodeGrid(), ode.gammaSat, std::move(nodes));
  return out;
}

StrandState StrandSolver::integrateTo(double s, StrandDiagnostics* diagnostics) const {
  StrandDiagnostics local;
  const double target = std::clamp(s, 0.0, coefficients_.length);
  const StrandState y =
      march(target, diagnostics ? *diagnostics : local, [](int64_t, const StrandState&, const LocalRates&) {});
  return y;
}

}  // namespace glow
