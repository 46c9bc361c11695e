#pragma once
// The phi-functions of exponential integrators (Hochbruck and Ostermann, "Exponential
// integrators", Acta Numerica 19, 2010): e^x - 1 and phi1(x) = (e^x - 1) / x, accurate near
// zero where the closed forms cancel, and cheaper than glibc's expm1 on the solver's hot path.
#include <cmath>

namespace glow {

// e^x - 1 to a few ulp. For |x| >= 0.3, e^x - 1 loses under 2 bits (log2(e^0.3 / (e^0.3 - 1)));
// below, the Taylor series to x^14 / 14! (the next term is below 1e-20 |x|), in Horner form.
inline double exponentialMinusOne(double x) {
  if (!(std::abs(x) < 0.3)) return std::exp(x) - 1.0;
  // x (1 + x/2 (1 + x/3 (1 + ... (1 + x/14)))), with the reciprocals as constants (a division
  // per term would cost more than std::exp).
  constexpr double kInverse[15] = {0.0,       1.0,       1.0 / 2,   1.0 / 3,   1.0 / 4,
                                   1.0 / 5,   1.0 / 6,   1.0 / 7,   1.0 / 8,   1.0 / 9,
                                   1.0 / 10,  1.0 / 11,  1.0 / 12,  1.0 / 13,  1.0 / 14};
  double sum = 1.0;
  for (int n = 14; n >= 2; --n) sum = 1.0 + sum * x * kInverse[n];
  return x * sum;
}

// phi1(x) = integral_0^1 e^{x t} dt = (e^x - 1) / x, the weight of a constant source.
inline double phi1(double x) { return x == 0.0 ? 1.0 : exponentialMinusOne(x) / x; }

}  // namespace glow
