#pragma once
// A normal distribution N(mu, sigma^2) truncated to [a, b], mixed with a little of the uniform
// density on [a, b]: how the glow's line integral places its sample along a ray (MODEL.md
// section 4). Along a ray passing a straight Gaussian channel of width w at closest distance d
// and angle theta, the emission is exp(-(d^2 + (t - t*)^2 sin^2 theta) / w^2), a Gaussian in t
// with sigma = w / (sqrt(2) |sin theta|) centred on the closest approach t*: sampling it makes
// emission / pdf nearly constant. The uniform part (defensive sampling, Hesterberg 1995) bounds
// emission / pdf where the guess is off (curved strands, varying width).
#include <algorithm>
#include <cmath>

#include "core/math.h"

namespace glow {

// Standard normal CDF, accurate in the left tail (through erfc).
inline double normalCdf(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// Inverse standard normal CDF: Acklam's rational approximation (relative error 1.15e-9) refined
// by one Halley step on normalCdf, which brings it to double precision.
inline double inverseNormalCdf(double p) {
  static constexpr double a[] = {-3.969683028665376e+01, 2.209460984245205e+02, -2.759285104469687e+02,
                                 1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static constexpr double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                                 6.680131188771972e+01,  -1.328068155288572e+01};
  static constexpr double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                                 -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static constexpr double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                                 3.754408661907416e+00};
  if (p <= 0.0) return -kInfinity;
  if (p >= 1.0) return kInfinity;
  constexpr double pLow = 0.02425;
  double x;
  if (p < pLow) {
    const double q = std::sqrt(-2.0 * std::log(p));
    x = (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  } else if (p <= 1.0 - pLow) {
    const double q = p - 0.5, r = q * q;
    x = (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
        (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1.0);
  } else {
    const double q = std::sqrt(-2.0 * std::log1p(-p));
    x = -(((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
        ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1.0);
  }
  const double e = normalCdf(x) - p;
  const double u = e * std::sqrt(2.0 * kPi) * std::exp(0.5 * x * x);
  return x - u / (1.0 + 0.5 * x * u);
}

class TruncatedNormal {
 public:
  // Fraction of the density that is uniform on [a, b] where the Gaussian is only a guess (a bent
  // strand, a width that changes across the crossing): it bounds e/p by e (b - a) / 0.1 there.
  static constexpr double kDefensiveFraction = 0.1;
  // Where the Gaussian is the emission's own profile (a straight segment of nearly constant
  // width): only enough uniform density that p never underflows where e does not. On a pixel
  // that sees the channel across, the mixture alone leaves a relative noise per sample of 17% at
  // 0.1 and under 5% here (GlowLineSampler.AStraightChannelSeenAcrossIsNearlyNoiseFreePerSample).
  static constexpr double kKnownProfileDefensiveFraction = 1e-3;

  TruncatedNormal() = default;
  TruncatedNormal(double a, double b, double mu, double sigma, double defensiveFraction = kDefensiveFraction)
      : a_(a), b_(b), mu_(mu), sigma_(sigma), defensive_(defensiveFraction) {
    // Work on the side where the interval lies in the left tail, where normalCdf keeps its
    // relative precision: reflect t -> -t when the interval's centre is right of mu.
    flip_ = 0.5 * (a + b) > mu;
    const double lo = flip_ ? -b : a, hi = flip_ ? -a : b, m = flip_ ? -mu : mu;
    alpha_ = (lo - m) / sigma;
    cdfLo_ = normalCdf(alpha_);
    mass_ = normalCdf((hi - m) / sigma) - cdfLo_;
    // Too far in the tail (or sigma not positive): the normal part degenerates to uniform.
    normalUsable_ = sigma > 0.0 && std::isfinite(sigma) && mass_ > 1e-280 && std::isfinite(mass_);
  }

  double lower() const { return a_; }
  double upper() const { return b_; }
  // The probability N(mu, sigma^2) gives [a, b], 0 when it is too far in the tail to be used.
  double normalMass() const { return normalUsable_ ? mass_ : 0.0; }

  double sample(double u) const {
    const double width = b_ - a_;
    if (!normalUsable_ || u < defensive_) {
      const double v = normalUsable_ ? u / defensive_ : u;
      return std::clamp(a_ + v * width, a_, b_);
    }
    const double v = (u - defensive_) / (1.0 - defensive_);
    const double z = inverseNormalCdf(std::clamp(cdfLo_ + v * mass_, 1e-300, 1.0));
    const double m = flip_ ? -mu_ : mu_;
    const double t = m + sigma_ * z;
    return std::clamp(flip_ ? -t : t, a_, b_);
  }

  double pdf(double t) const {
    if (!(t >= a_ && t <= b_)) return 0.0;
    const double width = b_ - a_;
    if (!normalUsable_) return 1.0 / width;
    const double z = (t - mu_) / sigma_;
    const double normal = std::exp(-0.5 * z * z) / (std::sqrt(2.0 * kPi) * sigma_ * mass_);
    return defensive_ / width + (1.0 - defensive_) * normal;
  }

 private:
  double a_ = 0.0, b_ = 0.0, mu_ = 0.0, sigma_ = 1.0;
  double defensive_ = kDefensiveFraction;
  bool flip_ = false;
  double alpha_ = 0.0, cdfLo_ = 0.0, mass_ = 0.0;
  bool normalUsable_ = false;
};

}  // namespace glow
