#pragma once
// How a strand's transport equations are integrated (MODEL.md section 3): which integrator, how
// many steps, whether lookups use a cached table or integrate from the root each time, and
// whether explicit integrators are kept inside their stability bound.
#include <cstdint>
#include <optional>
#include <string_view>

#include "core/field_visitors.h"

namespace glow {

enum class Integrator {
  ForwardEuler,     // order 1, the supplement's Algorithm 1
  Midpoint,         // explicit midpoint, order 2
  RK4,              // classic Runge-Kutta, order 4 (supplement section 4)
  DormandPrince45,  // adaptive embedded 5(4) pair, error per step below `tolerance`
  Exponential,      // Gamma_{n+1} = Gamma_n exp(integral of k), Gauss-Legendre for the integral
};

enum class EvaluationMode {
  Cached,     // solve once into a table at the nodes, interpolate between them (the default)
  PointWise,  // the paper's: every lookup integrates from s = 0 to the query
};

enum class StabilityPolicy {
  Default,  // error-controlled sub-steps inside each table interval (MODEL.md 3b, docs/solver.md)
  Raw,      // exactly the steps that were asked for; results are clamped and flagged (3c)
};

// What the default policy promises: Q and the visible current within 1% of a converged solve,
// or the strand is flagged `inaccurate` (docs/solver.md, "Error control").
inline constexpr double kPolicyTolerance = 1e-2;

struct SolverSettings;
// The error a strand's march is controlled and flagged to: the policy's 1%; with an accuracy
// target, half the target, which then only decides where the rest of a strand is a negligible
// tail (the table's resolution controls the march, accurate_solve.h).
double marchTolerance(const SolverSettings& settings);

struct SolverSettings {
  Integrator integrator = Integrator::Exponential;
  // Table intervals (node_grid.h: uniform in ln(1 + s/l), or in s for the uniform column). The
  // default policy sub-steps where the coefficients need it, so this sets the resolution of the
  // table more than the accuracy.
  int64_t steps = 16;
  double tolerance = 1e-6;   // relative error per step of DormandPrince45
  // A target for the relative error of each strand's emitted power (and its visible current and
  // width, in the table's dense output too); 0: none, the integrator, steps and policy as given.
  // With a target the solver chooses the integrator and the table's resolution, and `steps`,
  // `tolerance`, `policy` are unused (discharge/accurate_solve.h).
  double accuracy = 0.0;
  EvaluationMode mode = EvaluationMode::Cached;
  StabilityPolicy policy = StabilityPolicy::Default;

  template <class V> void visitFields(V&& v) {
    v("integrator", integrator,
      Choices<Integrator>{{{"euler", Integrator::ForwardEuler}, {"midpoint", Integrator::Midpoint},
                           {"rk4", Integrator::RK4}, {"rk45", Integrator::DormandPrince45},
                           {"exponential", Integrator::Exponential}}},
      "scheme along s: euler (order 1, the paper's), midpoint (2), rk4 (4), rk45 (adaptive 5(4)), exponential");
    v("steps", steps, Range{1, 1e6}, "table intervals along the strand (rk45: output nodes)");
    v("tolerance", tolerance, Range{1e-12, 1e-1}, "relative error per step (rk45)");
    v("accuracy", accuracy, Range{0.0, 1e-1},
      "relative error target of each strand's emitted power, current and width (e.g. 1e-3): the solver chooses "
      "the integrator and the table resolution that meet it and reports its choice; 0: integrator, steps and policy as given");
    v("mode", mode, Choices<EvaluationMode>{{{"cached", EvaluationMode::Cached}, {"pointwise", EvaluationMode::PointWise}}},
      "cached: solve once, interpolate; pointwise: integrate from the root per lookup (the paper's)");
    v("policy", policy, Choices<StabilityPolicy>{{{"default", StabilityPolicy::Default}, {"raw", StabilityPolicy::Raw}}},
      "default: sub-step explicit integrators inside their stability bound; raw: exactly the steps asked, clamped and flagged");
  }
  bool operator==(const SolverSettings&) const = default;
};

// Why the solver key `key` changes nothing under `s`, or nullptr (discharge_settings.h's
// unusedBecause, for the keys of the solver section).
const char* unusedBecause(const SolverSettings& s, std::string_view key);

// The names used by presets and the command line ("euler", "midpoint", "rk4", "rk45",
// "exponential"; "cached", "pointwise"; "default", "raw").
std::string_view toString(Integrator integrator);
std::string_view toString(EvaluationMode mode);
std::string_view toString(StabilityPolicy policy);
std::optional<Integrator> parseIntegrator(std::string_view name);
std::optional<EvaluationMode> parseEvaluationMode(std::string_view name);
std::optional<StabilityPolicy> parseStabilityPolicy(std::string_view name);

}  // namespace glow
