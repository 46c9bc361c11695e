#pragma once
// The right-hand side of the strand equations (MODEL.md section 2) with saturation:
//   dGamma/ds = k_sat Gamma,  d(w^2)/ds = 4 D / v(s),  dQ/ds = c_x alpha(s) Gamma,
// where k_sat = k, except that growth switches off at the saturated current:
//   k_sat = 0 when Gamma >= Gamma_sat = Gamma0 exp(K_max) and k > 0.
// So Gamma never exceeds Gamma0 exp(K_max), while losses still act after saturation: the capped
// growth exponent is K_sat(s) = K(s) - max(0, max_{s' <= s} K(s') - K_max), K = integral of k,
// which is min(K(s), K_max) whenever k >= 0 (docs/solver.md, "Saturation").
#include "discharge/coefficients.h"
#include "discharge/strand_state.h"

namespace glow {

struct StrandOde {
  const StrandCoefficients* coefficients = nullptr;
  double gammaSat = kInfinity;  // Gamma0 exp(K_max)

  explicit StrandOde(const StrandCoefficients& c)
      : coefficients(&c), gammaSat(c.saturatedCurrent()) {}

  // k_sat(s, Gamma) as above.
  double saturatedRate(double k, double gamma) const {
    return (gamma >= gammaSat && k > 0.0) ? 0.0 : k;
  }

  StrandState derivative(double s, const StrandState& y) const {
    const StrandCoefficients& c = *coefficients;
    const double alpha = c.ionization(s);
    const double k = saturatedRate(alpha - c.lossRate(s), y.gamma);
    return {k * y.gamma, c.widthRate(s), c.intensityScale * alpha * y.gamma};
  }
};

}  // namespace glow
