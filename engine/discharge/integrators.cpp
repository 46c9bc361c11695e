#include "discharge/integrators.h"

#include <algorithm>
#include <array>

namespace glow {

namespace {

// substepBound = ((p+1)! * 5e-4)^(1/p) for the explicit methods, see IntegratorTraits.
const std::array<IntegratorTraits, 5> kTraits{{
    /* ForwardEuler    */ {1, 1, 2.0, 1.0, 1.0e-3, true},
    /* Midpoint        */ {2, 2, 2.0, kInfinity, 0.05477, true},
    /* RK4             */ {4, 4, 2.785, kInfinity, 0.4949, true},
    /* DormandPrince45 */ {5, 7, 3.3, kInfinity, kInfinity, true},  // adaptive: error control
    /* Exponential     */ {2, 3, kInfinity, kInfinity, 0.25, false},
}};

// 3-point Gauss-Legendre on [0, 1]: nodes 1/2 -+ sqrt(15)/10 and 1/2, weights 5/18, 8/18, 5/18.
constexpr std::array<double, 3> kGaussNodes{0.5 - 0.3872983346207417, 0.5, 0.5 + 0.3872983346207417};
constexpr std::array<double, 3> kGaussWeights{5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};

// phi1(z) = integral_0^1 e^{z t} dt = (e^z - 1) / z, the weight of a constant source.
double phi1(double z) { return std::abs(z) < 1e-12 ? 1.0 + 0.5 * z : std::expm1(z) / z; }

}  // namespace

const IntegratorTraits& traitsOf(Integrator integrator) {
  return kTraits[static_cast<size_t>(integrator)];
}

StrandState forwardEulerStep(const StrandOde& ode, double s, const StrandState& y, double h) {
  return y + h * ode.derivative(s, y, ode.saturated(y.gamma));
}

StrandState midpointStep(const StrandOde& ode, double s, const StrandState& y, double h) {
  const bool sat = ode.saturated(y.gamma);
  const StrandState k1 = ode.derivative(s, y, sat);
  return y + h * ode.derivative(s + 0.5 * h, y + (0.5 * h) * k1, sat);
}

StrandState rk4Step(const StrandOde& ode, double s, const StrandState& y, double h) {
  const bool sat = ode.saturated(y.gamma);
  const StrandState k1 = ode.derivative(s, y, sat);
  const StrandState k2 = ode.derivative(s + 0.5 * h, y + (0.5 * h) * k1, sat);
  const StrandState k3 = ode.derivative(s + 0.5 * h, y + (0.5 * h) * k2, sat);
  const StrandState k4 = ode.derivative(s + h, y + h * k3, sat);
  return y + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

EmbeddedStep dormandPrinceStep(const StrandOde& ode, double s, const StrandState& y, double h) {
  const bool sat = ode.saturated(y.gamma);
  auto f = [&](double x, const StrandState& state) { return ode.derivative(x, state, sat); };
  const StrandState k1 = f(s, y);
  const StrandState k2 = f(s + h / 5.0, y + (h / 5.0) * k1);
  const StrandState k3 = f(s + 3.0 * h / 10.0, y + h * ((3.0 / 40.0) * k1 + (9.0 / 40.0) * k2));
  const StrandState k4 = f(
      s + 4.0 * h / 5.0, y + h * ((44.0 / 45.0) * k1 + (-56.0 / 15.0) * k2 + (32.0 / 9.0) * k3));
  const StrandState k5 = f(
      s + 8.0 * h / 9.0, y + h * ((19372.0 / 6561.0) * k1 + (-25360.0 / 2187.0) * k2 +
                                  (64448.0 / 6561.0) * k3 + (-212.0 / 729.0) * k4));
  const StrandState k6 = f(
      s + h, y + h * ((9017.0 / 3168.0) * k1 + (-355.0 / 33.0) * k2 + (46732.0 / 5247.0) * k3 +
                      (49.0 / 176.0) * k4 + (-5103.0 / 18656.0) * k5));
  const StrandState solution =
      y + h * ((35.0 / 384.0) * k1 + (500.0 / 1113.0) * k3 + (125.0 / 192.0) * k4 +
               (-2187.0 / 6784.0) * k5 + (11.0 / 84.0) * k6);
  const StrandState k7 = f(s + h, solution);
  // b - b*, the fifth-order weights minus the embedded fourth-order ones.
  const StrandState error =
      h * ((35.0 / 384.0 - 5179.0 / 57600.0) * k1 + (500.0 / 1113.0 - 7571.0 / 16695.0) * k3 +
           (125.0 / 192.0 - 393.0 / 640.0) * k4 + (-2187.0 / 6784.0 + 92097.0 / 339200.0) * k5 +
           (11.0 / 84.0 - 187.0 / 2100.0) * k6 + (-1.0 / 40.0) * k7);
  return {solution, error};
}

StrandState exponentialStep(const StrandOde& ode, double s, const StrandState& y, double h) {
  const StrandCoefficients& c = *ode.coefficients;
  double growth = 0.0, widthGain = 0.0;
  std::array<double, 3> alpha{};
  for (int j = 0; j < 3; ++j) {
    const double sj = s + kGaussNodes[j] * h;
    alpha[j] = c.ionization(sj);
    growth += kGaussWeights[j] * (alpha[j] - c.lossRate(sj));
    widthGain += kGaussWeights[j] * c.widthRate(sj);
  }
  const double exponent = growth * h;  // integral of k over the step
  StrandState next{0.0, y.widthSq + widthGain * h, y.power};
  if (y.gamma <= 0.0) return next;
  // alpha(t) ~ alpha_0 e^{a t} on [0, h], through the outer Gauss samples and the middle one:
  // log-linear is exact for kappa = 0 and close to alpha0 exp(-kappa (1/g - 1)) everywhere.
  // (A zero sample, alpha0 = 0 or underflow, falls back to the Gauss mean.)
  double logSlope = 0.0, alphaStart = 0.0;
  if (alpha[0] > 0.0 && alpha[2] > 0.0) {
    logSlope = std::log(alpha[2] / alpha[0]) / ((kGaussNodes[2] - kGaussNodes[0]) * h);
    alphaStart = alpha[1] * std::exp(-0.5 * logSlope * h);
  } else {
    alphaStart = kGaussWeights[0] * alpha[0] + kGaussWeights[1] * alpha[1] + kGaussWeights[2] * alpha[2];
  }
  // integral_0^T alpha Gamma dt with Gamma = Gamma_n e^{kbar t}: alpha_0 Gamma_n T phi1((a + kbar) T).
  const double headroom = std::log(ode.gammaSat / y.gamma);  // >= 0: Gamma_n <= Gamma_sat
  double emitted = 0.0;
  if (exponent > headroom) {
    // Grows to Gamma_sat at t = headroom / kbar, then stays there (the ceiling of strand_ode.h).
    const double tSat = headroom / growth;
    next.gamma = ode.gammaSat;
    emitted = alphaStart * (y.gamma * tSat * phi1((logSlope + growth) * tSat) +
                            ode.gammaSat * std::exp(logSlope * tSat) * (h - tSat) * phi1(logSlope * (h - tSat)));
  } else {
    next.gamma = y.gamma * std::exp(exponent);
    emitted = alphaStart * y.gamma * h * phi1((logSlope + growth) * h);
  }
  next.power += c.intensityScale * std::max(0.0, emitted);
  return next;
}

StrandState integratorStep(Integrator integrator, const StrandOde& ode, double s,
                           const StrandState& y, double h) {
  switch (integrator) {
    case Integrator::ForwardEuler: return forwardEulerStep(ode, s, y, h);
    case Integrator::Midpoint: return midpointStep(ode, s, y, h);
    case Integrator::RK4: return rk4Step(ode, s, y, h);
    case Integrator::DormandPrince45: return dormandPrinceStep(ode, s, y, h).solution;
    case Integrator::Exponential: return exponentialStep(ode, s, y, h);
  }
  return y;
}

}  // namespace glow
