#pragma once
// Marches one strand's equations (MODEL.md sections 2-3) from the root s = 0 along its arc length
// with the chosen integrator and stability policy. Cached mode solves the whole table once;
// point-wise mode (the paper's) integrates from the root to each query. Both run the same march,
// so they agree at the nodes to round-off.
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

  // Cached mode: the state at all nodes of nodeGrid().
  StrandSolution solve() const;
  // Point-wise mode: the state at s in [0, L], integrated from the root.
  StrandState integrateTo(double s, StrandDiagnostics* diagnostics = nullptr) const;

  const StrandCoefficients& coefficients() const { return coefficients_; }
  NodeGrid nodeGrid() const {
    return NodeGrid(coefficients_.length, coefficients_.falloffLength, settings_.steps);
  }
  const SolverSettings& settings() const { return settings_; }

  // Gamma below extinction * Gamma0 is set to zero: e^-69 of the root is never visible, and
  // flushing keeps stiff decays (huge eta) from crawling through denormals or the adaptive
  // integrator's tolerance floor.
  static constexpr double kExtinction = 1e-30;
  // Largest w^2 or Q the solver hands out; larger (or infinite) values are clamped and flagged.
  static constexpr double kStateLimit = 1e280;
  // Budget of sub-steps (or adaptive steps) per strand; past it the rest is stepped raw and
  // flagged `stepLimit`.
  static constexpr int64_t kMaxSubsteps = 2'000'000;

 private:
  struct March;

  // Calls onNode(n, state, rates) at each node s_n <= sEnd, then returns the state at sEnd.
  template <typename OnNode>
  StrandState march(double sEnd, StrandDiagnostics& d, OnNode&& onNode) const;

  StrandCoefficients coefficients_;
  SolverSettings settings_;
};

}  // namespace glow
