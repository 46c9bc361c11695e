#pragma once
// One step of each integrator of MODEL.md section 3 for the strand ODE (strand_ode.h). Plain
// functions selected by the Integrator enum; the step-size policy around them (error control,
// the stability cap, clamping) is the StrandSolver's.
//
// The equations are linear in Gamma (dGamma/ds = k_sat Gamma, dQ/ds = c_x alpha Gamma), so every
// method here is linear in the current at the step's start: a step computes what it does to a
// unit current (the amplification, and the power emitted per unit current), and the solver
// applies that to ln Gamma. The result is the method's, bit for bit up to rounding, and the
// current can neither underflow nor overflow between steps: a strand whose current dips by
// e^-200 and regrows comes back (docs/solver.md, "State").
#include <array>
#include <string_view>

#include "discharge/solver_settings.h"
#include "discharge/step_quadrature.h"
#include "discharge/strand_ode.h"

namespace glow {

struct IntegratorTraits {
  int order = 1;               // global order of accuracy
  int evaluationsPerStep = 1;  // right-hand side (or k) evaluations per step
  // Largest h |k| on the negative real axis with |R(h k)| <= 1 (R the stability function):
  // Euler 2, midpoint 2, RK4 2.785, Dormand-Prince 3.3; infinite for the exponential integrator.
  double stabilityBound = kInfinity;
  // Largest h |k| keeping the amplification R(z) positive (Euler: 1; the others: R > 0).
  double positivityBound = kInfinity;
};

const IntegratorTraits& traitsOf(Integrator integrator);

// The coefficients of one step [s, s + h] at the step nodes of step_quadrature.h.
struct StepCoefficients {
  double s = 0.0;
  double h = 0.0;
  double intensityScale = 0.0;                  // c_x
  std::array<double, kStepNodes> k{};           // k = alpha - eta - beta P / v, before saturation
  std::array<double, kStepNodes> alpha{};       // alpha
  std::array<double, kStepNodes> widthRate{};   // 4 D / v
};

// What one step does to a unit current at its start:
//   Gamma_{n+1} = Gamma_n amplification,  Q_{n+1} = Q_n + Gamma_n e^{powerScale} power,
//   w^2_{n+1} = w^2_n + widthGain.
struct StepResult {
  double amplification = 1.0;  // R; an explicit method's may be negative (then Gamma is clamped)
  double logGrowth = 0.0;      // ln R, -inf when R <= 0 or NaN
  double powerScale = 0.0;     // keeps Gamma_n e^z representable where e^z alone would overflow
  double power = 0.0;
  double widthGain = 0.0;
};

// Local errors of a step: of ln Gamma (absolute, which is the relative error of Gamma), and the
// relative errors of the power emitted over the step and of w^2's gain over it.
struct StepError {
  double logGamma = 0.0;
  double power = 0.0;
  double widthGain = 0.0;
};

// Forward Euler (node 0), explicit midpoint (0, 1/2) or classic RK4 (0, 1/2, 1) on the strand
// ODE, with the saturation status frozen over the step (strand_ode.h): when `saturated`, growth is
// off, k_sat = min(k, 0).
StepResult explicitStep(Integrator integrator, const StepCoefficients& c, bool saturated);

// Exponential integrator: Gamma_{n+1} = Gamma_n exp(K), K the integral of k over the step by the
// fine rule of step_quadrature.h, and the power c_x integral alpha Gamma by exponential
// quadrature of alpha(theta) e^{K(theta) - K theta} against e^{K theta}, exact when k and alpha
// are polynomials of degree 4 (in particular for piecewise-constant k and alpha). The coarse rule
// gives the error estimate. Unconditionally stable and positive.
struct ExponentialStep {
  StepResult result;
  StepError error;  // |fine - coarse|: conservative for the fine result
  // Where ln Gamma first reaches ln Gamma_sat (ln Gamma_n + `headroom`), as a fraction of h; 1 or
  // more when it does not within the step. The solver then shortens the step to land there.
  double saturationTheta = 2.0;
};
ExponentialStep exponentialStep(const StepCoefficients& c, bool saturated, double headroom);
// A sharper estimate of the relative error of `fine`'s power (the exponential step's result on
// `c`) than |fine - coarse|, which is the coarse rule's error (10^2 to 10^4 times the fine rule's
// on a strand with a linear k). Two parts, no coefficient evaluated: the error of the fine rule's
// quadrature of alpha e^K, as twice the difference to the same interpolants integrated by the
// fine rule on each half of the step (an error falling at least as fast as h gains at least half
// of itself on halving; this one falls as h^6); and the interpolants' error, as the difference of
// the halves' integrals of the coarse rule's cubics of k and alpha against the fine rule's
// quartics (zero when k and alpha are cubics). Returns the smaller of it and `ceiling` (the
// embedded pair's |fine - coarse|, which the accurate solve passes: each is the sharper on some
// strands), skipping the halves where a cheaper look shows they cannot beat the ceiling.
double exponentialPowerError(const StepCoefficients& c, bool saturated, const StepResult& fine, double ceiling);
// The fine rule's result alone (no estimate, no saturation landing): the reference that an
// explicit method's step is measured against.
StepResult exponentialReference(const StepCoefficients& c, bool saturated);

// The relative differences of two steps' power increments (given as (scale, value) pairs) and of
// their w^2 gains; infinite where the reference's is zero and the other's is not, or negative.
double relativePowerDifference(const StepResult& a, const StepResult& reference);
double relativeWidthDifference(const StepResult& a, const StepResult& reference);

// Dormand and Prince, "A family of embedded Runge-Kutta formulae", J. Comp. Appl. Math. 6 (1980):
// the fifth-order solution and the difference to the embedded fourth-order one, with the
// saturation status given (frozen over the step).
struct EmbeddedStep {
  StrandState solution;
  StrandState error;
};
EmbeddedStep dormandPrinceStep(const StrandOde& ode, double s, const StrandState& y, double h, bool saturated);

}  // namespace glow
