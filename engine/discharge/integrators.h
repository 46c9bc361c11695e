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
  // The default policy's bound on h rho per sub-step (strand_solver.cpp), chosen so that the
  // relative error of R(z) against exp(z) is at most 1e-3 per e-fold: |z|^p / (p+1)! <= 1e-3,
  // i.e. ((p+1)! 1e-3)^(1/p). Well inside the stability and positivity bounds.
  double substepBound = kInfinity;
  bool adaptive = false;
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

// Exponential integrator: with the step's mean rates from 3-point Gauss-Legendre quadrature,
//   Gamma_{n+1} = Gamma_n exp(h kbar),  kbar h = integral of k over the step (GL),
//   w^2_{n+1} = w^2_n + integral of 4D/v (GL, exact for the tip field's quadratic),
//   Q_{n+1} = Q_n + c_x alphabar Gamma_n h phi1(h kbar),  phi1(z) = (e^z - 1) / z,
// with the saturation ceiling applied inside the step (Gamma stops at Gamma_sat at
// t = ln(Gamma_sat / Gamma_n) / kbar). Exact for constant k and alpha, positive and
// unconditionally stable.
StrandState exponentialStep(const StrandOde& ode, double s, const StrandState& y, double h);

}  // namespace glow
