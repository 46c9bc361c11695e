#pragma once
// Solving a strand to an accuracy target (solver.accuracy): the solver picks the integrator and
// the table's resolution that meet it at least cost, and says why (docs/solver.md, "Accuracy as
// a setting").
//  - Integrator: the exponential one, for every strand. It is exact where k and alpha are
//    constant, integrates a piecewise-polynomial k exactly for Gamma, is stable for any h|k|
//    where the explicit methods need h|k| <= 2 to 2.8, and is of order four: the fewest steps,
//    and every step costs the same coefficient evaluations whatever the integrator (the step
//    nodes of step_quadrature.h). The reported choice says which of these holds.
//  - One control, the table's resolution. The march takes one exponential step per table
//    interval, landing on the ion profile's knots and the saturation crossing as the default
//    policy does (the table keeps them as knots, strand_table.h), with no sub-steps of its own:
//    its error estimate (summed over the steps: the embedded rule pair's for ln Gamma and w^2,
//    and for the power the sharper exponentialPowerError of integrators.h) and that of the dense
//    output between the nodes (dense_output_error.h, no evaluation) together must meet the
//    target. Both fall as h^4; a first table of 4 intervals is refined by that law (by the order
//    observed once there are two tables) to 80% of the target until they do. (The per-step
//    controller is not used: its local budgets, spread over the worst case of e-folds, sub-step
//    where the summed estimate would not need it.)
// Terms a strand does not have cost nothing in the coefficients' evaluation (coefficients.h);
// strandTerms() lists which it has, for the report.
#include <string>

#include "discharge/strand_solver.h"

namespace glow {

struct StrandTerms {
  bool ionizationVaries = false;  // kappa > 0 in a tip field: alpha falls along s
  bool attachment = false;        // eta > 0
  bool recombination = false;     // beta P > 0
  bool fieldVaries = false;       // tip field: the drift speed (and so beta P / v, 4 D / v) changes
  bool diffusion = false;         // D > 0: the channel widens
};
StrandTerms strandTerms(const StrandCoefficients& c);
std::string describeTerms(const StrandTerms& t);  // "ionisation varies + attachment + ..." or "none" (a CSV field)

struct AccurateSolve {
  StrandSolver solver;      // with the chosen settings: what point-wise lookups re-run
  StrandSolution solution;  // its diagnostics carry the choice, the interpolation error and the
                            // work of every march, and the estimate of both halves
};
AccurateSolve solveToAccuracy(const StrandCoefficients& c, const SolverSettings& settings);

}  // namespace glow
