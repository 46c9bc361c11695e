// Speed and accuracy of the strand solver (MODEL.md section 3), reported in docs/solver.md.
//  - BM_SolveStrand: one strand, every integrator and policy at 16..4096 steps, with the
//    relative error of Gamma(L) against the closed form as the counter "error".
//  - BM_SolveNeonStrand: the same for the default neon strand (Townsend alpha with kappa = 1, so
//    no closed form): error of Gamma(L) and of the emitted power Q(L) against the exponential
//    integrator at 2^16 steps.
//  - BM_SolveNeonStrandToAccuracy: the same strand with an accuracy target (solver.accuracy
//    10^-arg) instead of a fixed choice: the solver's own choice, its cost and its error against
//    the same reference (docs/performance.md plots it beside the fixed choices).
//  - BM_ResolveScene: re-solving every strand of a 10,000-strand scene in cached mode with the
//    default settings, as a physics slider tick does (TBB over strands).
#include <benchmark/benchmark.h>

#include <tbb/global_control.h>

#include <vector>

#include "../tests/discharge/closed_form.h"
#include "core/rng.h"
#include "discharge/accurate_solve.h"
#include "discharge/coefficients.h"
#include "discharge/glow_field.h"
#include "discharge/strand_solver.h"

namespace glow {
namespace {

constexpr Integrator kIntegrators[] = {Integrator::ForwardEuler, Integrator::Midpoint, Integrator::RK4,
                                       Integrator::DormandPrince45, Integrator::Exponential};

// args: integrator index, steps, policy (0 raw, 1 default)
void BM_SolveStrand(benchmark::State& state) {
  const StrandCoefficients c = test::closedFormStrand();
  SolverSettings settings;
  settings.integrator = kIntegrators[state.range(0)];
  settings.steps = state.range(1);
  settings.policy = state.range(2) == 0 ? StabilityPolicy::Raw : StabilityPolicy::Default;
  const StrandSolver solver(c, settings);
  StrandSolution solution;
  for (auto _ : state) {
    solution = solver.solve();
    benchmark::DoNotOptimize(solution.table.nodes().data());
  }
  const double exact = test::exactGamma(c, c.length);
  state.counters["error"] = std::abs(solution.table.nodes().back().gamma - exact) / exact;
  state.counters["substeps"] = static_cast<double>(solution.diagnostics.substeps);
  state.SetLabel(std::string(toString(settings.integrator)) + "/" + std::string(toString(settings.policy)));
}

void solveArguments(benchmark::internal::Benchmark* b) {
  for (int64_t policy : {0, 1})
    for (int64_t integrator = 0; integrator < 5; ++integrator)
      for (int64_t steps = 16; steps <= 4096; steps *= 4) b->Args({integrator, steps, policy});
}
BENCHMARK(BM_SolveStrand)->Apply(solveArguments)->Unit(benchmark::kMicrosecond);

// A 20 cm strand with the default settings: neon at 10 Torr, 1 kV/cm at the root, l = 2 cm.
StrandCoefficients neonStrand() {
  const DischargeSettings defaults;
  return resolveCoefficients(defaults, GasLibrary::builtin().find(defaults.gas), 0.2);
}

// The converged end state: the exponential integrator at 2^16 raw steps.
StrandNode neonReference(const StrandCoefficients& c) {
  SolverSettings reference;
  reference.steps = 1 << 16;
  reference.policy = StabilityPolicy::Raw;
  return StrandSolver(c, reference).solve().table.nodes().back();
}

void BM_SolveNeonStrand(benchmark::State& state) {
  const StrandCoefficients c = neonStrand();
  static const StrandNode exact = neonReference(c);
  SolverSettings settings;
  settings.integrator = kIntegrators[state.range(0)];
  settings.steps = state.range(1);
  settings.policy = state.range(2) == 0 ? StabilityPolicy::Raw : StabilityPolicy::Default;
  const StrandSolver solver(c, settings);
  StrandSolution solution;
  for (auto _ : state) {
    solution = solver.solve();
    benchmark::DoNotOptimize(solution.table.nodes().data());
  }
  const StrandNode& end = solution.table.nodes().back();
  state.counters["error"] = std::abs(end.gamma - exact.gamma) / exact.gamma;
  state.counters["power_error"] = std::abs(end.power - exact.power) / exact.power;
  state.counters["substeps"] = static_cast<double>(solution.diagnostics.substeps);
  state.SetLabel(std::string(toString(settings.integrator)) + "/" + std::string(toString(settings.policy)));
}
BENCHMARK(BM_SolveNeonStrand)->Apply(solveArguments)->Unit(benchmark::kMicrosecond);

// arg: the target's exponent (solver.accuracy = 10^-arg)
void BM_SolveNeonStrandToAccuracy(benchmark::State& state) {
  const StrandCoefficients c = neonStrand();
  static const StrandNode exact = neonReference(c);
  SolverSettings settings;
  settings.accuracy = std::pow(10.0, -static_cast<double>(state.range(0)));
  AccurateSolve chosen = solveToAccuracy(c, settings);
  for (auto _ : state) {
    chosen = solveToAccuracy(c, settings);
    benchmark::DoNotOptimize(chosen.solution.table.nodes().data());
  }
  const StrandNode& end = chosen.solution.table.nodes().back();
  state.counters["error"] = std::abs(end.gamma - exact.gamma) / exact.gamma;
  state.counters["power_error"] = std::abs(end.power - exact.power) / exact.power;
  state.counters["substeps"] = static_cast<double>(chosen.solution.diagnostics.substeps);
  state.counters["steps"] = static_cast<double>(chosen.solution.table.intervals());
  state.SetLabel(describeChoice(chosen.solution.diagnostics.choice));
}
BENCHMARK(BM_SolveNeonStrandToAccuracy)->DenseRange(2, 5)->Unit(benchmark::kMicrosecond);

// 10,000 strands of 2..20 cm on a 1 m scene, neon with the default settings (Townsend
// coefficients, tip field, exponential integrator, 32 steps, cached, default policy).
std::vector<GlowStrandInput> scene(int count) {
  std::vector<GlowStrandInput> strands;
  Pcg32 rng(2025);
  for (int i = 0; i < count; ++i) {
    const Vec3 root(rng.nextSigned(), rng.nextSigned(), rng.nextSigned());
    const Vec3 normal = glm::normalize(Vec3(rng.nextSigned(), rng.nextSigned(), rng.nextSigned()) + Vec3(0, 0, 1e-3));
    const double length = 0.02 + 0.18 * rng.nextDouble();
    CubicBezier curve;
    for (int k = 0; k < 4; ++k) {
      const Vec3 jitter = 0.1 * length * Vec3(rng.nextSigned(), rng.nextSigned(), rng.nextSigned());
      curve.p[k] = root + (length * k / 3.0) * normal + (k > 0 ? jitter : Vec3(0.0));
    }
    strands.push_back({curve, DischargeSettings{}});
  }
  return strands;
}

// arg: threads (0: TBB's default, all cores)
void BM_ResolveScene(benchmark::State& state) {
  std::unique_ptr<tbb::global_control> limit;
  if (state.range(0) > 0)
    limit = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism, state.range(0));
  const std::vector<GlowStrandInput> strands = scene(10000);
  GlowField field(strands);
  std::vector<DischargeSettings> settings(strands.size());
  double pressure = 1333.22;
  for (auto _ : state) {
    pressure = pressure == 1333.22 ? 1400.0 : 1333.22;  // a slider tick
    for (DischargeSettings& s : settings) s.pressure = pressure;
    field.resolve(settings);
    benchmark::DoNotOptimize(field.totalPower());
  }
  state.counters["strands"] = static_cast<double>(strands.size());
  state.counters["per_strand_us"] = benchmark::Counter(
      static_cast<double>(strands.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_ResolveScene)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace glow

BENCHMARK_MAIN();
