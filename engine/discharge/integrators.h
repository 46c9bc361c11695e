#pragma once
// One step of each integrator of MODEL.md section 3 for the strand ODE (strand_ode.h). Plain
// functions selected by the Integrator enum; the step-size policy around them (sub-stepping,
// adaptivity, clamping) is the StrandSolver's.
#include <string_view>

#include "discharge/solver_settings.h"
#include "discharge/strand_ode.h"

namespace glow {

struct IntegratorTraits {
  int order = 1;                  // global order of accuracy
  int evaluationsPerStep = 1;     // right-hand side (or k) evaluations per step
  // Largest h |k| on the negative real axis with |R(h k)| <= 1 (R the stability function):
  // Euler 2, midpoint 2, RK4 2.785, Dormand-Prince 3.3; infinite for the exponential integrator.
  double stabilityBound = kInfinity;
  // Largest h |k| keeping the amplification R(z) positive (Euler: 1; the others: R > 0).
  double positivityBound = kInfinity;
  // The default policy's bound on h rho per sub-step (strand_solver.cpp). For the explicit
  // methods it is chosen so that the relative error of R(z) against exp(z) is at most 5e-4 per
  // e-fold, |R(-theta) e^theta - 1| = 5e-4 theta: Euler 1.0e-3, midpoint 0.054, RK4 0.45,
  // well inside the stability and positivity bounds; over the 20 e-folds up to
  // saturation that keeps Gamma within 1%. The exponential integrator is stable for any h|k|;
  // its bound (0.5) only limits how much the coefficients (field, alpha, P, and k itself)
  // change within one step, so that its quadratures and the power integral stay accurate.
  double substepBound = kInfinity;
  // Whether the sub-step bound also covers |k| (explicit methods) or only the coefficients.
  bool stiffnessLimited = true;
};

const IntegratorTraits& traitsOf(Integrator integrator);

// y(s + h) by one step of a fixed-step method. For DormandPrince45 this is the fifth-order
// solution of a single step (the adaptive loop is the solver's).
StrandState integratorStep(Integrator integrator, const StrandOde& ode, double s,
                           const StrandState& y, double h);

StrandState forwardEulerStep(const StrandOde& ode, double s, const StrandState& y, double h);
StrandState midpointStep(const StrandOde& ode, double s, const StrandState& y, double h);
StrandState rk4Step(const StrandOde& ode, double s, const StrandState& y, double h);

// Dormand and Prince, "A family of embedded Runge-Kutta formulae", J. Comp. Appl. Math. 6 (1980):
// the fifth-order solution and the difference to the embedded fourth-order one.
struct EmbeddedStep {
  StrandState solution;
  StrandState error;
};
EmbeddedStep dormandPrinceStep(const StrandOde& ode, double s, const StrandState& y, double h);

// Exponential integrator, with 2-point Gauss-Legendre quadrature over the step:
//   Gamma_{n+1} = Gamma_n exp(h kbar),  kbar h = integral of k over the step (GL),
//   w^2_{n+1} = w^2_n + integral of 4D/v (GL, exact for the tip field's quadratic),
//   Q_{n+1} = Q_n + c_x integral of alpha Gamma over the step, in closed form through
//   phi1(z) = (e^z - 1) / z: as (Gamma_{n+1} - Gamma_n) + lossbar Gamma_n h phi1(h kbar) where
//   ionisation dominates (alpha Gamma = dGamma/ds + loss Gamma), else with alpha log-linear
//   over the step, alpha(s_n) Gamma_n h phi1(h (kbar + d ln alpha/ds)).
// The saturation ceiling is applied inside the step (Gamma stops at Gamma_sat at
// t = ln(Gamma_sat / Gamma_n) / kbar). Exact for constant k and alpha, positive and
// unconditionally stable.
StrandState exponentialStep(const StrandOde& ode, double s, const StrandState& y, double h);

}  // namespace glow
