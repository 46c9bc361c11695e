#include "discharge/coefficients.h"

#include <algorithm>

namespace glow {

namespace {

// Index i of the knot interval [u_i, u_{i+1}] that holds u, or -1 outside the knots.
int knotInterval(const std::vector<IonDensityKnot>& k, double u) {
  if (k.size() < 2 || u <= k.front().u || u >= k.back().u) return -1;
  const auto it = std::upper_bound(k.begin(), k.end(), u,
                                   [](double x, const IonDensityKnot& knot) { return x < knot.u; });
  return static_cast<int>(it - k.begin()) - 1;
}

}  // namespace

double IonDensityProfile::factor(double u) const {
  if (knots.empty()) return 1.0;
  if (u <= knots.front().u) return knots.front().factor;
  if (u >= knots.back().u) return knots.back().factor;
  const int i = knotInterval(knots, u);
  const IonDensityKnot& a = knots[i];
  const IonDensityKnot& b = knots[i + 1];
  return a.factor + (b.factor - a.factor) * (u - a.u) / (b.u - a.u);
}

double IonDensityProfile::slope(double u) const {
  const int i = knotInterval(knots, u);
  if (i < 0) return 0.0;
  return (knots[i + 1].factor - knots[i].factor) / (knots[i + 1].u - knots[i].u);
}

double IonDensityProfile::minFactor(double u0, double u1) const {
  // Piecewise linear: the minimum is at an end or at a knot inside.
  double m = std::min(factor(u0), factor(u1));
  for (const IonDensityKnot& k : knots)
    if (k.u > u0 && k.u < u1) m = std::min(m, k.factor);
  return m;
}

double StrandCoefficients::ionizationVariation(double s, double alpha) const {
  if (kappa == 0.0 || alpha0 == 0.0) return 0.0;
  // d alpha / ds = -alpha kappa d(1/g)/ds, d(1/g)/ds = 2 (1 + s/l) / l.
  return alpha / alpha0 * kappa * 2.0 * (1.0 + s / falloffLength) / falloffLength;
}

double StrandCoefficients::ionProfileVariation(double s) const {
  if (ionProfile.knots.empty() || beta == 0.0 || ionDensity == 0.0) return 0.0;
  double peak = 0.0;
  for (const IonDensityKnot& k : ionProfile.knots) peak = std::max(peak, k.factor);
  return peak > 0.0 ? std::abs(ionProfile.slope(s / length)) / (length * peak) : 0.0;
}

StrandCoefficients resolveCoefficients(const DischargeSettings& in, const Gas& gas, double length) {
  StrandCoefficients c;
  c.length = length;
  if (in.ionization == IonizationSource::Townsend) {
    const double bpOverF = gas.townsendB * in.pressure / in.rootField;
    c.alpha0 = gas.townsendA * in.pressure * std::exp(-bpOverF);
    c.kappa = bpOverF;
    c.eta = gas.attachment * in.pressure;
  } else {
    c.alpha0 = in.alpha0;
    c.kappa = in.kappa;
    c.eta = in.eta;
  }
  c.beta = in.beta;
  c.ionDensity = in.ionDensity;
  c.ionProfile.knots = in.ionDensityProfile;
  c.diffusion = in.diffusion;
  c.driftSpeed = in.driftSpeed;
  c.falloffLength = in.field == FieldProfile::Uniform ? kInfinity : in.falloffLength;
  c.rootCurrent = in.rootCurrent;
  c.rootWidth = in.rootWidth;
  c.cutoff = in.cutoff;
  c.saturation = in.saturation;
  c.intensityScale = in.intensityScale;
  return c;
}

}  // namespace glow
