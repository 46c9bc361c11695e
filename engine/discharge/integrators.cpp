#include "discharge/integrators.h"

#include <algorithm>
#include <array>

#include "discharge/phi_functions.h"

namespace glow {

namespace {

// substepBound for the explicit methods: the theta with |R(-theta) e^theta - 1| = 5e-4 theta,
// solved numerically (the leading-term estimate ((p+1)! 5e-4)^(1/p) is 1e-3, 0.055, 0.49).
const std::array<IntegratorTraits, 5> kTraits{{
    /* ForwardEuler    */ {1, 1, 2.0, 1.0, 0.9993e-3, true},
    /* Midpoint        */ {2, 2, 2.0, kInfinity, 0.05367, true},
    /* RK4             */ {4, 4, 2.785, kInfinity, 0.4503, true},
    /* DormandPrince45 */ {5, 7, 3.3, kInfinity, kInfinity, true},  // adaptive: error control
    /* Exponential     */ {2, 2, kInfinity, kInfinity, 0.5, false},
}};

// 2-point Gauss-Legendre on [0, 1]: nodes 1/2 -+ sqrt(3)/6, weights 1/2. Exact for cubics, so
// for the quadratic parts of k (beta P / v) and of 4 D / v; alpha's integral is accurate to
// (h d ln alpha/ds)^4 / 4320, and the default policy keeps that product below 0.5.
constexpr std::array<double, 2> kGaussNodes{0.5 - 0.28867513459481287, 0.5 + 0.28867513459481287};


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
  double growth = 0.0, alphaMean = 0.0, widthGain = 0.0;  // means over the step
  for (double node : kGaussNodes) {
    const double sj = s + node * h;
    const double alpha = c.ionization(sj);
    growth += 0.5 * (alpha - c.lossRate(sj));
    alphaMean += 0.5 * alpha;
    widthGain += 0.5 * c.widthRate(sj);
  }
  const double exponent = growth * h;  // integral of k over the step
  StrandState next{0.0, y.widthSq + widthGain * h, y.power};
  if (y.gamma <= 0.0) return next;
  // The power integral of alpha Gamma over the step, in closed form. Growing (kbar >= 0, so
  // loss <= alpha): alpha Gamma = dGamma/ds + loss Gamma, which makes it the rise of Gamma
  // (exact) plus lossbar Gamma_n h phi1(K), small and smooth. Decaying: alpha ~ alpha(s) e^{a t}
  // with a the chord slope of ln alpha, so a stiff decay weights alpha where the electrons are:
  // alpha(s) Gamma_n h phi1(K + a h).
  const double lossMean = alphaMean - growth;
  double emitted = 0.0;
  if (exponent < 0.0) {
    next.gamma = y.gamma * std::exp(exponent);
    emitted = c.ionization(s) * y.gamma * h * phi1(exponent + c.ionizationLogSlope(s, s + h) * h);
  } else {
    const double em1 = exponentialMinusOne(exponent);  // rise = Gamma_n (e^K - 1) keeps its digits
    const double headroom = ode.gammaSat - y.gamma;
    if (y.gamma * em1 <= headroom) {
      next.gamma = y.gamma + y.gamma * em1;
      emitted = y.gamma * em1 + lossMean * y.gamma * h * (exponent > 1e-12 ? em1 / exponent : 1.0);
    } else {
      // Reaches Gamma_sat at t = ln(Gamma_sat / Gamma_n) / kbar, then holds there (the ceiling of
      // strand_ode.h) while alpha, log-linear, keeps emitting.
      const double kSat = std::log(ode.gammaSat / y.gamma);
      const double tSat = kSat / growth;
      const double logSlope = c.ionizationLogSlope(s, s + h);
      next.gamma = ode.gammaSat;
      emitted = headroom + lossMean * y.gamma * tSat * phi1(kSat) +
                c.ionization(s) * ode.gammaSat * std::exp(logSlope * tSat) * (h - tSat) * phi1(logSlope * (h - tSat));
    }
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
