#include "discharge/strand_solver.h"

#include <algorithm>
#include <cfloat>

#include "discharge/integrators.h"

namespace glow {

// The state of one march: the ODE, the policy, the adaptive step carried from one table interval
// to the next, and the diagnostics being filled in.
struct StrandSolver::March {
  const StrandCoefficients& c;
  const SolverSettings& settings;
  StrandDiagnostics& d;
  StrandOde ode;
  const IntegratorTraits& traits;
  double extinction;
  double adaptiveStep;
  int64_t budget = kMaxSubsteps;

  March(const StrandCoefficients& coefficients, const SolverSettings& s, StrandDiagnostics& diag)
      : c(coefficients),
        settings(s),
        d(diag),
        ode(coefficients),
        traits(traitsOf(s.integrator)),
        extinction(kExtinction * coefficients.rootCurrent),
        adaptiveStep(coefficients.length / static_cast<double>(s.steps)) {}

  double rate(double s, double gamma) const {
    return ode.saturatedRate(c.growthRate(s), gamma);
  }

  // max |k_sat| at the ends and the middle of [s, s + h]: k is smooth, so three samples
  // bound it well (the default policy's safety factor covers the rest).
  double maxAbsRate(double s, double h, double gamma) const {
    return std::max({std::abs(rate(s, gamma)), std::abs(rate(s + 0.5 * h, gamma)),
                     std::abs(rate(s + h, gamma))});
  }
  double maxDecayRate(double s, double h, double gamma) const {
    return std::max({0.0, -rate(s, gamma), -rate(s + 0.5 * h, gamma), -rate(s + h, gamma)});
  }

  // rho(s): how fast the solution changes per unit length. A sub-step of the default policy
  // keeps h rho <= substepBound: the growth exponent, ln v (hence w^2's integrand and beta P/v),
  // alpha / alpha0 and P / P_max each change by at most that much. The Gamma-dependent terms
  // drop out once the channel is extinct, so stiff decays cost nothing after they are over.
  double variationRate(double s, double gamma) const {
    double rho = c.fieldLogRate(s);
    if (gamma > 0.0)
      rho += std::abs(rate(s, gamma)) + c.ionizationVariation(s) + c.ionProfileVariation(s);
    return rho;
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

  // Bookkeeping for every step actually taken.
  void taken(double s, double h, const StrandState& y) {
    ++d.substeps;
    --budget;
    if (y.gamma <= 0.0) return;
    d.maxTakenRate = std::max(d.maxTakenRate, h * maxAbsRate(s, h, y.gamma));
    if (h * maxDecayRate(s, h, y.gamma) > traits.stabilityBound) d.unstable = true;
  }

  StrandState single(double s, const StrandState& y, double h) {
    taken(s, h, y);
    return sanitize(integratorStep(settings.integrator, ode, s, y, h), y);
  }

  // Default policy for fixed-step explicit integrators: split [s, s + h] into sub-steps with
  // h_sub rho <= substepBound (MODEL.md section 3b).
  StrandState substepped(double s, StrandState y, double h) {
    const double end = s + h;
    const double bound = traits.substepBound;
    while (s < end) {
      double sub = end - s;
      for (int i = 0; i < 4; ++i) {
        const double rho = std::max({variationRate(s, y.gamma), variationRate(s + 0.5 * sub, y.gamma),
                                     variationRate(s + sub, y.gamma)});
        if (sub * rho <= bound) break;
        sub = 0.9 * bound / rho;
      }
      if (budget <= 0) {
        d.stepLimit = true;
        sub = end - s;
      }
      y = single(s, y, sub);
      s = sub >= end - s ? end : s + sub;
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

  StrandState adaptive(double s, StrandState y, double h) {
    const double end = s + h;
    const double minStep = 1e-14 * c.length;
    double step = adaptiveStep;
    while (s < end) {
      const bool last = step >= end - s || budget <= 0;
      const double sub = last ? end - s : step;
      if (budget <= 0) d.stepLimit = true;
      const EmbeddedStep trial = dormandPrinceStep(ode, s, y, sub);
      const double err = errorNorm(trial.error, y, trial.solution);
      if (err <= 1.0 || sub <= minStep || budget <= 0) {
        taken(s, sub, y);
        y = sanitize(trial.solution, y);
        s = last ? end : s + sub;
      } else {
        ++d.rejectedSteps;
        --budget;
      }
      step = sub * std::clamp(err > 0.0 ? 0.9 * std::pow(err, -0.2) : 5.0, 0.2, 5.0);
    }
    adaptiveStep = step;
    return y;
  }

  // One table interval [s, s + h].
  StrandState advance(double s, const StrandState& y, double h) {
    ++d.steps;
    if (y.gamma > 0.0) d.maxStepRate = std::max(d.maxStepRate, h * maxAbsRate(s, h, y.gamma));
    if (settings.integrator == Integrator::DormandPrince45) return adaptive(s, y, h);
    const bool substep = settings.policy == StabilityPolicy::Default &&
                         std::isfinite(traits.substepBound);
    return substep ? substepped(s, y, h) : single(s, y, h);
  }
};

StrandSolver::StrandSolver(const StrandCoefficients& coefficients, const SolverSettings& settings)
    : coefficients_(coefficients), settings_(settings) {
  settings_.steps = std::max<int64_t>(1, settings_.steps);
}

template <typename OnNode>
StrandState StrandSolver::march(double sEnd, StrandDiagnostics& d, OnNode&& onNode) const {
  March m(coefficients_, settings_, d);
  const int64_t n = settings_.steps;
  const double length = coefficients_.length;
  auto node = [&](int64_t i) { return length * static_cast<double>(i) / static_cast<double>(n); };
  StrandState y{coefficients_.rootCurrent, sqr(coefficients_.rootWidth), 0.0};
  y = m.sanitize(y, StrandState{0.0, 0.0, 0.0});
  onNode(0, y);
  for (int64_t i = 0; i < n; ++i) {
    const double s0 = node(i), s1 = node(i + 1);
    if (sEnd < s1) return sEnd > s0 ? m.advance(s0, y, sEnd - s0) : y;
    y = m.advance(s0, y, s1 - s0);
    onNode(i + 1, y);
  }
  return y;
}

StrandSolution StrandSolver::solve() const {
  StrandSolution out;
  const StrandOde ode(coefficients_);
  std::vector<StrandNode> nodes(static_cast<size_t>(settings_.steps) + 1);
  const double length = coefficients_.length;
  const double n = static_cast<double>(settings_.steps);
  march(length, out.diagnostics, [&](int64_t i, const StrandState& y) {
    const double s = length * static_cast<double>(i) / n;
    StrandNode& node = nodes[static_cast<size_t>(i)];
    node.gamma = y.gamma;
    node.widthSq = y.widthSq;
    node.power = y.power;
    node.alpha = coefficients_.ionization(s);
    node.rate = ode.saturatedRate(node.alpha - coefficients_.lossRate(s), y.gamma);
    node.widthRate = coefficients_.widthRate(s);
    node.powerDensity = coefficients_.intensityScale * node.alpha * y.gamma;
  });
  out.table = StrandTable(length, ode.gammaSat, std::move(nodes));
  return out;
}

StrandState StrandSolver::integrateTo(double s, StrandDiagnostics* diagnostics) const {
  StrandDiagnostics local;
  const double target = std::clamp(s, 0.0, coefficients_.length);
  const StrandState y = march(target, diagnostics ? *diagnostics : local, [](int64_t, const StrandState&) {});
  return y;
}

}  // namespace glow
