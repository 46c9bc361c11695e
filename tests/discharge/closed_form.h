#pragma once
// The closed-form solution the solver tests measure against (MODEL.md section 2 with kappa = 0
// and a constant ion density): k(s) = alpha0 - eta - (beta P / v0) (1 + s/l)^2 and
// 4 D / v(s) = (4 D / v0) (1 + s/l)^2 are polynomials in (1 + s/l), so
//   ln(Gamma / Gamma0) = (alpha0 - eta) s - (beta P / v0) (l/3) ((1 + s/l)^3 - 1),
//   w^2 = w0^2 + (4 D / v0) (l/3) ((1 + s/l)^3 - 1)
// (l = infinity: (l/3)((1 + s/l)^3 - 1) -> s), valid while the exponent stays below K_max.
// Q(s) = c_x alpha0 integral of Gamma has no elementary form; it is integrated here with
// composite 8-point Gauss-Legendre on many panels, independently of the engine's quadratures.
#include <cmath>

#include "discharge/coefficients.h"

namespace glow::test {

// (l/3)((1 + s/l)^3 - 1), the integral of (1 + s/l)^2, stable for l = infinity.
inline double cubeIntegral(double s, double l) {
  if (!std::isfinite(l)) return s;
  const double u = s / l;
  return s * (1.0 + u + u * u / 3.0);
}

inline double exactExponent(const StrandCoefficients& c, double s) {
  return (c.alpha0 - c.eta) * s - c.beta * c.ionDensity / c.driftSpeed * cubeIntegral(s, c.falloffLength);
}
inline double exactGamma(const StrandCoefficients& c, double s) {
  return c.rootCurrent * std::exp(std::min(exactExponent(c, s), c.saturation));
}
inline double exactWidthSq(const StrandCoefficients& c, double s) {
  return sqr(c.rootWidth) + 4.0 * c.diffusion / c.driftSpeed * cubeIntegral(s, c.falloffLength);
}
// Valid for k >= 0 or no saturation (then the exponent is min(K, K_max) pointwise).
inline double exactPower(const StrandCoefficients& c, double s, int panels = 4096) {
  static const double x[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290,
                              -0.1834346424956498, 0.1834346424956498,  0.5255324099163290,
                              0.7966664774136267,  0.9602898564975363};
  static const double w[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873,
                              0.3626837833783620, 0.3626837833783620, 0.3137066458778873,
                              0.2223810344533745, 0.1012285362903763};
  double sum = 0.0;
  const double h = s / panels;
  for (int p = 0; p < panels; ++p)
    for (int q = 0; q < 8; ++q) sum += w[q] * 0.5 * h * exactGamma(c, (p + 0.5 + 0.5 * x[q]) * h);
  return c.intensityScale * c.alpha0 * sum;
}

// A strand with every coefficient set directly (no gas), kappa = 0, constant P.
inline StrandCoefficients closedFormStrand() {
  StrandCoefficients c;
  c.length = 1.0;
  c.alpha0 = 3.0;
  c.kappa = 0.0;
  c.eta = 0.5;
  c.beta = 1e-10;
  c.ionDensity = 1e15;   // beta P = 1e5
  c.driftSpeed = 1e5;    // beta P / v0 = 1 per metre
  c.diffusion = 2.5e-2;  // 4 D / v0 = 1e-6 m
  c.falloffLength = 0.5;
  c.rootCurrent = 2.0;
  c.rootWidth = 1e-3;
  c.cutoff = 1e-3;
  c.saturation = 20.0;
  c.intensityScale = 0.5;
  return c;
}

}  // namespace glow::test
