#include "discharge/integrators.h"

#include <algorithm>
#include <cmath>

#include "discharge/phi_functions.h"

namespace glow {

namespace {

const std::array<IntegratorTraits, 5> kTraits{{
    /* ForwardEuler    */ {1, 1, 2.0, 1.0},
    /* Midpoint        */ {2, 2, 2.0, kInfinity},
    /* RK4             */ {4, 4, 2.785, kInfinity},
    /* DormandPrince45 */ {5, 7, 3.3, kInfinity},
    /* Exponential     */ {4, 3, kInfinity, kInfinity},  // k and alpha at g1, 1/2, g2 (the ends shared)
}};

double logOf(double amplification) { return amplification > 0.0 ? std::log(amplification) : -kInfinity; }

// The power emitted over a step per unit starting current, by exponential quadrature on `rule`:
// c_x h integral_0^1 e^{lambda theta} g(theta), g = alpha e^{K(theta) - lambda theta}. The reference
// slope lambda is the chord z = K(1) (then the deviation vanishes at both ends, and constant k is
// exact), unless K bulges so far above the chord that e^{deviation} would overflow (a huge step
// through a stiff decay whose rate changes): then the tangent at the end whose deviation stays
// lowest, so that g stays bounded and e^{lambda theta} carries the decay. Returns the value with
// its scale e^{max(lambda, 0)}.
void stepPower(const StepRule& rule, const StepCoefficients& c, double z, const double* k, const double* deviation,
               StepResult& r) {
  static constexpr double kBulge = 50.0;
  const int last = rule.size - 1;
  double lambda = z;
  auto highest = [&](double slope) {  // max_j of K(theta_j) - slope theta_j
    double m = 0.0;
    for (int i = 0; i < rule.size; ++i) m = std::max(m, deviation[i] + (z - slope) * kStepNodeTheta[rule.node[i]]);
    return m;
  };
  if (highest(z) > kBulge) {
    for (double tangent : {c.h * k[rule.node[0]], c.h * k[rule.node[last]]})
      if (highest(tangent) < highest(lambda)) lambda = tangent;
  }
  double weights[kStepNodes];
  rule.exponentialWeights(lambda, weights);
  double sum = 0.0;
  for (int i = 0; i < rule.size; ++i) {
    const double theta = kStepNodeTheta[rule.node[i]];
    const double exponent = deviation[i] + (z - lambda) * theta;  // 0 at both ends of a chord
    sum += weights[i] * c.alpha[rule.node[i]] * (exponent == 0.0 ? 1.0 : std::exp(exponent));
  }
  r.powerScale = std::max(lambda, 0.0);
  r.power = c.intensityScale * c.h * sum;
}

// The exponent's deviations K(theta_j) - z theta_j at the rule's nodes, K = integral_0^theta k, and
// the step's growth z = K(1), power and w^2 gain.
StepResult ruleStep(const StepRule& rule, const StepCoefficients& c, const double* k, double* deviation) {
  double rates[kStepNodes], widthRates[kStepNodes], unused[kStepNodes];
  for (int i = 0; i < rule.size; ++i) {
    rates[i] = k[rule.node[i]];
    widthRates[i] = c.widthRate[rule.node[i]];
  }
  StepResult r;
  r.logGrowth = c.h * rule.integrateWithDeviations(rates, deviation);
  for (int i = 0; i < rule.size; ++i) deviation[i] *= c.h;
  r.amplification = std::exp(r.logGrowth);
  r.widthGain = c.h * rule.integrateWithDeviations(widthRates, unused);
  stepPower(rule, c, r.logGrowth, k, deviation, r);
  return r;
}

// The coefficients of the half [offset, offset + 1/2] of the unit step, read off `rule`'s
// interpolants of k (into `kHalf`), alpha and the width rate.
StepCoefficients halfStep(const StepRule& rule, const StepCoefficients& c, const double* k, double offset,
                          double* kHalf) {
  double kRule[kStepNodes], alphaRule[kStepNodes], widthRule[kStepNodes];
  for (int i = 0; i < rule.size; ++i) {
    kRule[i] = k[rule.node[i]];
    alphaRule[i] = c.alpha[rule.node[i]];
    widthRule[i] = c.widthRate[rule.node[i]];
  }
  StepCoefficients half = c;
  half.s = c.s + offset * c.h;
  half.h = 0.5 * c.h;
  for (int j = 0; j < kStepNodes; ++j) {
    const double theta = offset + 0.5 * kStepNodeTheta[j];
    kHalf[j] = half.k[j] = rule.interpolate(kRule, theta);
    half.alpha[j] = rule.interpolate(alphaRule, theta);
    half.widthRate[j] = rule.interpolate(widthRule, theta);
  }
  return half;
}

// The power over the step per unit starting current, in units of e^{scale}: the fine rule on
// each half of the step, with `rule`'s interpolants.
double powerByHalves(const StepRule& rule, const StepCoefficients& c, const double* k, double scale) {
  double kLeft[kStepNodes], kRight[kStepNodes], deviation[kStepNodes];
  const StepResult left = ruleStep(StepRule::fine(), halfStep(rule, c, k, 0.0, kLeft), kLeft, deviation);
  const StepResult right = ruleStep(StepRule::fine(), halfStep(rule, c, k, 0.5, kRight), kRight, deviation);
  return left.power * std::exp(left.powerScale - scale) +
         right.power * std::exp(left.logGrowth + right.powerScale - scale);
}

}  // namespace

const IntegratorTraits& traitsOf(Integrator integrator) {
  return kTraits[static_cast<size_t>(integrator)];
}

StepResult explicitStep(Integrator integrator, const StepCoefficients& c, bool saturated) {
  auto k = [&](int node) { return saturated ? std::min(c.k[node], 0.0) : c.k[node]; };
  const double h = c.h, cx = c.intensityScale;
  StepResult r;
  switch (integrator) {
    case Integrator::ForwardEuler:
      r.amplification = 1.0 + h * k(0);
      r.power = cx * h * c.alpha[0];
      r.widthGain = h * c.widthRate[0];
      break;
    case Integrator::Midpoint: {
      const double half = 1.0 + 0.5 * h * k(0);  // the current at the midpoint stage
      r.amplification = 1.0 + h * k(2) * half;
      r.power = cx * h * c.alpha[2] * half;
      r.widthGain = h * c.widthRate[2];
      break;
    }
    case Integrator::RK4: {
      // Stage currents of the classic tableau, with k at s, s + h/2, s + h/2, s + h.
      const double g1 = 1.0, d1 = k(0) * g1;
      const double g2 = 1.0 + 0.5 * h * d1, d2 = k(2) * g2;
      const double g3 = 1.0 + 0.5 * h * d2, d3 = k(2) * g3;
      const double g4 = 1.0 + h * d3, d4 = k(4) * g4;
      r.amplification = 1.0 + (h / 6.0) * (d1 + 2.0 * d2 + 2.0 * d3 + d4);
      r.power = cx * (h / 6.0) * (c.alpha[0] * g1 + 2.0 * c.alpha[2] * (g2 + g3) + c.alpha[4] * g4);
      r.widthGain = (h / 6.0) * (c.widthRate[0] + 4.0 * c.widthRate[2] + c.widthRate[4]);
      break;
    }
    case Integrator::DormandPrince45:
    case Integrator::Exponential:
      break;  // not explicit fixed-step methods on these nodes
  }
  r.logGrowth = logOf(r.amplification);
  return r;
}

double relativePowerDifference(const StepResult& a, const StepResult& reference) {
  if (!(reference.power > 0.0)) return a.power == reference.power ? 0.0 : kInfinity;
  const double ratio = std::exp(a.powerScale - reference.powerScale) * a.power / reference.power;
  return std::isfinite(ratio) ? std::abs(ratio - 1.0) : kInfinity;
}

double relativeWidthDifference(const StepResult& a, const StepResult& reference) {
  if (!(reference.widthGain > 0.0)) return a.widthGain == reference.widthGain ? 0.0 : kInfinity;
  const double difference = std::abs(a.widthGain - reference.widthGain) / reference.widthGain;
  return difference <= kInfinity ? difference : kInfinity;
}

StepResult exponentialReference(const StepCoefficients& c, bool saturated) {
  double k[kStepNodes], deviation[kStepNodes];
  for (int i = 0; i < kStepNodes; ++i) k[i] = saturated ? std::min(c.k[i], 0.0) : c.k[i];
  return ruleStep(StepRule::fine(), c, k, deviation);
}

ExponentialStep exponentialStep(const StepCoefficients& c, bool saturated, double headroom) {
  double k[kStepNodes];
  for (int i = 0; i < kStepNodes; ++i) k[i] = saturated ? std::min(c.k[i], 0.0) : c.k[i];
  double fineDeviation[kStepNodes], coarseDeviation[kStepNodes];
  ExponentialStep out;
  out.result = ruleStep(StepRule::fine(), c, k, fineDeviation);
  const StepResult coarse = ruleStep(StepRule::coarse(), c, k, coarseDeviation);
  out.error.logGamma = std::abs(out.result.logGrowth - coarse.logGrowth);
  out.error.power = relativePowerDifference(coarse, out.result);
  out.error.widthGain = relativeWidthDifference(coarse, out.result);
  if (saturated || !(headroom < kInfinity)) return out;
  // The first node at or above the ceiling, then bisection on the fine rule's exponent
  // polynomial between it and the node before (K is continuous; 60 halvings reach rounding).
  for (int j = 1; j < kStepNodes; ++j) {
    if (out.result.logGrowth * kStepNodeTheta[j] + fineDeviation[j] < headroom) continue;
    double lo = kStepNodeTheta[j - 1], hi = kStepNodeTheta[j];
    for (int it = 0; it < 60 && hi - lo > 1e-16; ++it) {
      const double mid = 0.5 * (lo + hi);
      (c.h * StepRule::fine().integrateTo(k, mid) < headroom ? lo : hi) = mid;
    }
    out.saturationTheta = hi;
    break;
  }
  return out;
}

double exponentialPowerError(const StepCoefficients& c, bool saturated, const StepResult& fine, double ceiling) {
  if (!(fine.power > 0.0)) return ceiling;  // nothing to compare a relative error with
  double k[kStepNodes];
  for (int i = 0; i < kStepNodes; ++i) k[i] = saturated ? std::min(c.k[i], 0.0) : c.k[i];
  // The coarse rule's cubics at the midpoint, the node they skip, against the samples there: the
  // interpolants' part of the estimate is of this order, so where it reaches the ceiling the
  // halves seldom do better (alpha far from a cubic: a tip field), and are not integrated; nor
  // the coarse halves where the quadrature's part alone reaches it (the solve's time, not its
  // evaluations).
  const StepRule& coarse = StepRule::coarse();
  double kCoarse[kStepNodes], alphaCoarse[kStepNodes];
  for (int i = 0; i < coarse.size; ++i) {
    kCoarse[i] = k[coarse.node[i]];
    alphaCoarse[i] = c.alpha[coarse.node[i]];
  }
  const double mismatch = c.h * std::abs(coarse.interpolate(kCoarse, 0.5) - k[2]) +
                          std::abs(coarse.interpolate(alphaCoarse, 0.5) - c.alpha[2]) / std::abs(c.alpha[2]);
  if (!(mismatch < ceiling)) return ceiling;
  const double halves = powerByHalves(StepRule::fine(), c, k, fine.powerScale);
  const double quadrature = 2.0 * std::abs(fine.power - halves) / fine.power;
  if (!(quadrature < ceiling)) return ceiling;
  const double coarseHalves = powerByHalves(coarse, c, k, fine.powerScale);
  const double error = quadrature + std::abs(coarseHalves - halves) / fine.power;
  return error < ceiling ? error : ceiling;  // NaN: unknown, the ceiling
}

EmbeddedStep dormandPrinceStep(const StrandOde& ode, double s, const StrandState& y, double h, bool sat) {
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

}  // namespace glow
