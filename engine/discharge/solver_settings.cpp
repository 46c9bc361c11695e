#include "discharge/solver_settings.h"

#include <array>
#include <utility>

namespace glow {

namespace {

template <typename Enum, size_t N>
using NameTable = std::array<std::pair<Enum, std::string_view>, N>;

constexpr NameTable<Integrator, 5> kIntegratorNames{{
    {Integrator::ForwardEuler, "euler"},
    {Integrator::Midpoint, "midpoint"},
    {Integrator::RK4, "rk4"},
    {Integrator::DormandPrince45, "rk45"},
    {Integrator::Exponential, "exponential"},
}};
constexpr NameTable<EvaluationMode, 2> kModeNames{{
    {EvaluationMode::Cached, "cached"},
    {EvaluationMode::PointWise, "pointwise"},
}};
constexpr NameTable<StabilityPolicy, 2> kPolicyNames{{
    {StabilityPolicy::Default, "default"},
    {StabilityPolicy::Raw, "raw"},
}};

template <typename Enum, size_t N>
std::string_view nameOf(const NameTable<Enum, N>& table, Enum value) {
  for (const auto& [e, name] : table)
    if (e == value) return name;
  return "?";
}

template <typename Enum, size_t N>
std::optional<Enum> valueOf(const NameTable<Enum, N>& table, std::string_view name) {
  for (const auto& [e, n] : table)
    if (n == name) return e;
  return std::nullopt;
}

}  // namespace

std::string_view toString(Integrator v) { return nameOf(kIntegratorNames, v); }
std::string_view toString(EvaluationMode v) { return nameOf(kModeNames, v); }
std::string_view toString(StabilityPolicy v) { return nameOf(kPolicyNames, v); }
std::optional<Integrator> parseIntegrator(std::string_view n) { return valueOf(kIntegratorNames, n); }
std::optional<EvaluationMode> parseEvaluationMode(std::string_view n) { return valueOf(kModeNames, n); }
std::optional<StabilityPolicy> parseStabilityPolicy(std::string_view n) { return valueOf(kPolicyNames, n); }

double marchTolerance(const SolverSettings& settings) {
  return settings.accuracy > 0.0 ? 0.5 * settings.accuracy : kPolicyTolerance;
}

const char* unusedBecause(const SolverSettings& s, std::string_view key) {
  const bool chosen = s.accuracy > 0.0;
  if (chosen && (key == "integrator" || key == "policy" || key == "tolerance" || key == "steps"))
    return "solver.accuracy is set: the solver chooses the integrator and the table's steps per strand (set accuracy "
           "to 0 to choose them yourself)";
  if (key == "tolerance" && s.integrator != Integrator::DormandPrince45)
    return "only the rk45 integrator reads a per-step tolerance";
  return nullptr;
}

}  // namespace glow
