#pragma once
// The coefficients of one strand's transport equations (MODEL.md section 2) as functions of arc
// length s, resolved from the user's DischargeSettings and a Gas. Plain data plus the closed-form
// profiles; the ODE built from them is in strand_ode.h.
#include <vector>

#include "core/math.h"
#include "discharge/discharge_settings.h"
#include "discharge/gas.h"

namespace glow {

// P(s) / P0 = piecewise linear in u = s / L through the knots, constant beyond the ends.
struct IonDensityProfile {
  std::vector<IonDensityKnot> knots;  // u strictly increasing; empty means 1 everywhere
  double factor(double u) const;
  double slope(double u) const;  // d factor / du, zero outside the knots
  double minFactor(double u0, double u1) const;  // min of factor over [u0, u1]
};

struct StrandCoefficients {
  double length = 1.0;           // L [m]
  double alpha0 = 0.0;           // [1/m]
  double kappa = 0.0;            // [-]
  double eta = 0.0;              // [1/m]
  double beta = 0.0;             // [m^3/s]
  double ionDensity = 0.0;       // P0 [1/m^3]
  IonDensityProfile ionProfile;  // P(s) = P0 factor(s / L)
  double diffusion = 0.0;        // D [m^2/s]
  double driftSpeed = 1.0;       // v0 [m/s]
  double falloffLength = kInfinity;  // l [m]; infinity: uniform field
  double rootCurrent = 1.0;      // Gamma0 [1/s]
  double rootWidth = 1e-3;       // w0 [m]
  double cutoff = 1e-3;          // tau
  double saturation = 20.0;      // K_max
  double intensityScale = 1.0;   // c_x

  // 1 / g(s) = (1 + s/l)^2; 1 for the uniform column (s / infinity = 0).
  double inverseFieldProfile(double s) const { return sqr(1.0 + s / falloffLength); }
  double fieldProfile(double s) const { return 1.0 / inverseFieldProfile(s); }
  double driftSpeedAt(double s) const { return driftSpeed * fieldProfile(s); }
  // alpha(s) = alpha0 exp(-kappa (1/g - 1)): Townsend's A exp(-B p / F) with F = F0 g.
  double ionization(double s) const {
    return kappa == 0.0 ? alpha0 : alpha0 * std::exp(-kappa * (inverseFieldProfile(s) - 1.0));
  }
  double ionDensityAt(double s) const { return ionDensity * ionProfile.factor(s / length); }
  // Losses per unit length: attachment plus recombination during the drift, eta + beta P / v. A
  // strand without recombination (beta P0 = 0) skips the profile lookup and the drift term.
  double lossRate(double s) const {
    if (beta == 0.0 || ionDensity == 0.0) return eta;
    return eta + beta * ionDensityAt(s) * inverseFieldProfile(s) / driftSpeed;
  }
  // k(s) = alpha - eta - beta P / v: dGamma/ds = k Gamma (MODEL.md section 2).
  double growthRate(double s) const { return ionization(s) - lossRate(s); }
  // d(w^2)/ds = 4 D / v(s).
  double widthRate(double s) const {
    return diffusion == 0.0 ? 0.0 : 4.0 * diffusion * inverseFieldProfile(s) / driftSpeed;
  }

  // Rates at which the coefficients themselves change [1/m], for the default stability policy's
  // sub-step bound (strand_solver.cpp): |d ln v / ds| = 2 / (l + s), |d alpha / ds| / alpha0 and
  // |d P / ds| / P_max of the ion density's profile (zero when recombination is off).
  double fieldLogRate(double s) const { return 2.0 / (falloffLength + s); }
  double ionizationVariation(double s, double alpha) const;  // alpha = ionization(s)
  // (ln alpha(s1) - ln alpha(s0)) / (s1 - s0) = -kappa ((1/g)(s1) - (1/g)(s0)) / (s1 - s0).
  double ionizationLogSlope(double s0, double s1) const {
    if (kappa == 0.0 || !(s1 > s0)) return 0.0;
    return -kappa * (inverseFieldProfile(s1) - inverseFieldProfile(s0)) / (s1 - s0);
  }
  double ionProfileVariation(double s) const;

  // Gamma_sat = Gamma0 exp(K_max): the saturated current (MODEL.md section 2, "Saturation").
  double saturatedCurrent() const { return rootCurrent * std::exp(saturation); }
  // sqrt(ln(1/tau)): the active region is r <= w(s) times this (supplement section 3).
  double activeRadiusFactor() const { return std::sqrt(std::log(1.0 / cutoff)); }
};

// Coefficients of a strand of arc length `length` with `settings` in `gas`. Townsend: alpha0 =
// A p exp(-B p / F0), kappa = B p / F0, eta = (eta/p)_gas p; Direct: as given.
StrandCoefficients resolveCoefficients(const DischargeSettings& settings, const Gas& gas,
                                       double length);

}  // namespace glow
