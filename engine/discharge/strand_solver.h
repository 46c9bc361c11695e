#pragma once
// Marches one strand's equations (MODEL.md sections 2-3) from the root s = 0 along its arc length
// with the chosen integrator and stability policy. Cached mode solves the whole table once;
// point-wise mode (the paper's) integrates from the root to each query. Both run the same march.
//
// The march keeps ln Gamma, never Gamma itself, so the current cannot underflow: a strand that
// dips far below visibility and regrows comes back (integrators.h). Under the default policy every
// step is error-controlled (docs/solver.md, "Error control"): the local errors of ln Gamma, of the
// emitted power and of w^2 are estimated against the exponential integrator's embedded rules,
// their budget is set so that Q and the visible current stay within kPolicyTolerance, and a strand
// whose estimate ends above it is flagged `inaccurate`. Where the current has fallen so far below
// its peak that no regrowth allowed by the coefficients (growth_bound.h) can make it visible
// again, nor add more than a tenth of the tolerance to Q, the rest is a negligible tail: it is
// integrated with exponential steps and no error control. With an accuracy target
// (settings.accuracy > 0, as accurate_solve.h sets it) the steps are the table's with the default
// policy's landings but no sub-steps: the table's resolution is the control, the estimate the
// same.
#include "discharge/coefficients.h"
#include "discharge/diagnostics.h"
#include "discharge/solver_settings.h"
#include "discharge/strand_table.h"

namespace glow {

struct StrandSolution {
  StrandTable table;
  StrandDiagnostics diagnostics;
};

class StrandSolver {
 public:
  StrandSolver() = default;
  StrandSolver(const StrandCoefficients& coefficients, const SolverSettings& settings);

  // Cached mode: the state at all nodes of nodeGrid(), and at the kinks the march lands on inside
  // its intervals (the table's knots: saturation onsets, and the ion-density profile's knots under
  // the default policy).
  StrandSolution solve() const;
  // Point-wise mode: the state at s in [0, L], integrated from the root.
  StrandState integrateTo(double s, StrandDiagnostics* diagnostics = nullptr) const;

  const StrandCoefficients& coefficients() const { return coefficients_; }
  NodeGrid nodeGrid() const {
    return NodeGrid(coefficients_.length, coefficients_.falloffLength, settings_.steps);
  }
  const SolverSettings& settings() const { return settings_; }

  // A current below this fraction of the strand's peak so far is invisible.
  static constexpr double kVisible = 1e-7;
  // Largest w^2 or Q the solver hands out; larger (or infinite) values are clamped and flagged.
  static constexpr double kStateLimit = 1e280;
  // Budget of steps tried (accepted and rejected) per strand; past it the rest is integrated with
  // the exponential integrator and flagged `stepLimit`.
  static constexpr int64_t kMaxSubsteps = 2'000'000;

 private:
  struct March;

  // Calls onNode(n, state, rates) at each node s_n <= sEnd, then returns the state at sEnd.
  template <typename OnNode>
  StrandState march(double sEnd, StrandDiagnostics& d, OnNode&& onNode, std::vector<InteriorKnot>* knots) const;

  StrandCoefficients coefficients_;
  SolverSettings settings_;
};

}  // namespace glow
