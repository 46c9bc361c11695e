#pragma once
// The right-hand side of the strand equations (MODEL.md section 2) with saturation:
//   dGamma/ds = k_sat Gamma,  d(w^2)/ds = 4 D / v(s),  dQ/ds = c_x alpha(s) Gamma,
// where k_sat = k, except that growth switches off at the saturated current:
//   k_sat = 0 when Gamma >= Gamma_sat = Gamma0 exp(K_max) and k > 0.
// So Gamma never exceeds Gamma0 exp(K_max), while losses still act after saturation: the capped
// growth exponent is K_sat(s) = K(s) - max(0, max_{s' <= s} K(s') - K_max), K = integral of k,
// which is min(K(s), K_max) whenever k >= 0 (docs/solver.md, "Saturation").
// Numerically the saturation status is decided at the start of each step and frozen over its
// stages: a step either grows (and is clamped to Gamma_sat if it overshoots) or holds at the
// ceiling. Deciding it per stage would let a Runge-Kutta stage that overshoots switch growth
// off and stall the step just below the ceiling.
#include "discharge/coefficients.h"
#include "discharge/strand_state.h"

namespace glow {

struct StrandOde {
  const StrandCoefficients* coefficients = nullptr;
  double gammaSat = kInfinity;  // Gamma0 exp(K_max)

  explicit StrandOde(const StrandCoefficients& c)
      : coefficients(&c), gammaSat(c.saturatedCurrent()) {}

  bool saturated(double gamma) const { return gamma >= gammaSat; }
  // k_sat as above.
  static double saturatedRate(double k, bool saturated) { return (saturated && k > 0.0) ? 0.0 : k; }
  double saturatedRate(double k, double gamma) const { return saturatedRate(k, saturated(gamma)); }

  // The right-hand side at (s, y) for a step that started saturated or not.
  StrandState derivative(double s, const StrandState& y, bool saturated) const {
    const StrandCoefficients& c = *coefficients;
    const double alpha = c.ionization(s);
    const double k = saturatedRate(alpha - c.lossRate(s), saturated);
    return {k * y.gamma, c.widthRate(s), c.intensityScale * alpha * y.gamma};
  }
};

}  // namespace glow
