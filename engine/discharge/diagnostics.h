#pragma once
// What happened while one strand was solved (MODEL.md section 3a). The editor shows it and
// `glow solve` writes it; tests assert on it.
#include <algorithm>
#include <cstdint>
#include <string>

namespace glow {

// Why a strand was solved the way it was: as its settings said, or chosen for an accuracy
// target (discharge/accurate_solve.h), and then which property of its coefficients decided.
enum class SolverChoice {
  Given,       // integrator, steps and policy as set
  Constant,    // k and alpha constant along s: exponential steps are exact
  Polynomial,  // alpha constant, k piecewise polynomial: exponential steps integrate it exactly
  Stiff,       // |k| L beyond the explicit methods' stability bounds: the unconditionally stable one
  Smooth,      // varying coefficients: fourth order and stable, so the fewest steps
};
inline constexpr int kSolverChoiceCount = 5;

// (No commas: it is a CSV field of `glow solve`.)
inline const char* describeChoice(SolverChoice c) {
  switch (c) {
    case SolverChoice::Given: return "as set";
    case SolverChoice::Constant: return "exponential (k and alpha constant: exact)";
    case SolverChoice::Polynomial: return "exponential (k piecewise polynomial: Gamma exact)";
    case SolverChoice::Stiff: return "exponential (stiff: stable for any step)";
    case SolverChoice::Smooth: return "exponential (smooth: order 4 and stable: fewest steps)";
  }
  return "?";
}

struct StrandDiagnostics {
  double maxStepRate = 0.0;   // max over the requested steps of h |k|, before any sub-stepping
  double maxTakenRate = 0.0;  // max over the steps actually taken of h |k|
  int64_t steps = 0;          // requested steps (table intervals) marched
  int64_t substeps = 0;       // steps actually taken: >= steps when sub-stepped or adaptive
  int64_t rejectedSteps = 0;  // Dormand-Prince steps rejected by the error control
  int64_t clampedSteps = 0;   // steps after which a value had to be clamped
  // A bound of the relative error of the strand's emitted power Q and of its current wherever it
  // is visible, from the steps' local error estimates (docs/solver.md, "Error control").
  double errorEstimate = 0.0;
  // Where the current became provably invisible for good and the rest was integrated without
  // error control (strand_solver.h); -1 when it never did.
  double negligibleFrom = -1.0;
  SolverChoice choice = SolverChoice::Given;
  double interpolationError = 0.0;  // of the table's dense output (accuracy target only)
  int64_t evaluations = 0;          // evaluations of the coefficients (k, alpha, 4D/v at one s), every march
  bool clamped = false;     // a NaN, Inf, negative Gamma or decreasing w^2 / Q was clamped
  bool saturated = false;   // Gamma reached Gamma0 exp(K_max)
  bool unstable = false;    // a step with Gamma > 0 ran outside the integrator's stability bound
  bool stepLimit = false;   // the sub-step budget ran out; the rest used the exponential integrator
  bool inaccurate = false;  // errorEstimate exceeds the policy's tolerance

  void merge(const StrandDiagnostics& o) {
    maxStepRate = std::max(maxStepRate, o.maxStepRate);
    maxTakenRate = std::max(maxTakenRate, o.maxTakenRate);
    steps += o.steps;
    substeps += o.substeps;
    rejectedSteps += o.rejectedSteps;
    clampedSteps += o.clampedSteps;
    errorEstimate = std::max(errorEstimate, o.errorEstimate);
    interpolationError = std::max(interpolationError, o.interpolationError);
    evaluations += o.evaluations;
    if (o.negligibleFrom >= 0.0) negligibleFrom = std::max(negligibleFrom, o.negligibleFrom);
    clamped |= o.clamped;
    saturated |= o.saturated;
    unstable |= o.unstable;
    stepLimit |= o.stepLimit;
    inaccurate |= o.inaccurate;
  }
};

// "clamped,saturated" style list of the raised flags; "ok" when none is.
inline std::string describeFlags(const StrandDiagnostics& d) {
  std::string out;
  auto add = [&](bool on, const char* name) {
    if (on) out += (out.empty() ? "" : "|") + std::string(name);
  };
  add(d.clamped, "clamped");
  add(d.saturated, "saturated");
  add(d.unstable, "unstable");
  add(d.stepLimit, "step-limit");
  add(d.inaccurate, "inaccurate");
  return out.empty() ? "ok" : out;
}

}  // namespace glow
