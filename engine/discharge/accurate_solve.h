#pragma once
// Solving a strand to an accuracy target (solver.accuracy): the solver picks the integrator and
// the table's resolution that meet it at least cost, and says why (docs/solver.md, "Accuracy as
// a setting").
//  - Integrator: the exponential one, for every strand. It is exact where k and alpha are
//    constant, integrates a piecewise-polynomial k exactly for Gamma, is stable for any h|k|
//    where the explicit methods need h|k| <= 2 to 2.8, and is of order four: the fewest steps,
//    and every step costs the same coefficient evaluations whatever the integrator (the step
//    nodes of step_quadrature.h). The reported choice says which of these holds.
//  - March: error-controlled (the default policy) to half the target.
//  - Table: its dense output between the nodes gets the other half. A first march over a single
//    table interval records every step it accepts, the controller's own resolution; a table of
//    about as many intervals (uniform in the field coordinate, as always) is solved, its dense
//    output compared with the recorded states, and refined (the interpolation error falls as
//    h^4) until within the half.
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
