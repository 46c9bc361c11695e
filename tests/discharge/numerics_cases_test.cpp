// The cases of ../shared/numerics-cases (an independent reference of MODEL.md section 2: closed
// forms in 50-digit arithmetic checked against DOP853; README.md there says what each showed),
// each against its reference: within the default policy's promise (kPolicyTolerance on Q(L), on
// w(L) and on the current where it is visible) or flagged. Where the README gives no number, the
// reference is a closed form computed here, or rk45 at tolerance 1e-10 (which reproduces the
// README's references to 1e-9). Read from the shared folder at test time; skipped with a message
// when it is absent.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>

#include "core/error.h"
#include "discharge/glow_field.h"
#include "io/atomic_file.h"
#include "io/preset.h"
#include "pipeline/scene_glow.h"
#include "strands/strand_set.h"

namespace glow {
namespace {

const std::string kCases = std::string(GLOW_SHARED_MESH_DIR) + "/../numerics-cases";

#define GLOW_REQUIRE_NUMERICS_CASES()                                                  \
  if (!std::filesystem::exists(kCases + "/README.md"))                                 \
  GTEST_SKIP() << "numerics cases not found: " << kCases << " (../shared is absent)"

constexpr Integrator kAll[] = {Integrator::ForwardEuler, Integrator::Midpoint, Integrator::RK4,
                               Integrator::DormandPrince45, Integrator::Exponential};

struct Solved {
  StrandTable table;
  StrandDiagnostics diagnostics;
  StrandCoefficients coefficients;
};

struct Choice {
  std::optional<Integrator> integrator;
  std::optional<int64_t> steps;
  std::optional<double> tolerance;
  StabilityPolicy policy = StabilityPolicy::Default;
};

// What `glow solve CASE` computes for the case's single strand, with the choice's overrides.
Solved solveCase(const std::string& name, const Choice& choice = {}) {
  const LoadedScene loaded = loadScene(kCases + "/" + name);
  const StrandSet set = generateSceneStrands(loaded.scene, loaded.geometry);
  std::vector<GlowStrandInput> inputs = glowStrandInputs(set, resolveDischarge(loaded.scene));
  EXPECT_EQ(inputs.size(), 1u) << name;
  SolverSettings& s = inputs.at(0).settings.solver;
  if (choice.integrator) s.integrator = *choice.integrator;
  if (choice.steps) s.steps = *choice.steps;
  if (choice.tolerance) s.tolerance = *choice.tolerance;
  s.policy = choice.policy;
  const GlowField field(inputs);
  const GlowStrand& g = field.strand(0);
  return {g.table, g.diagnostics, g.solver.coefficients()};
}

bool flagged(const StrandDiagnostics& d) { return d.inaccurate || d.stepLimit || d.clamped || d.unstable; }
double relative(double x, double ref) { return ref == 0.0 ? (x == 0.0 ? 0.0 : kInfinity) : std::abs(x - ref) / std::abs(ref); }
std::string label(const std::string& name, const Choice& c) {
  return name + " " + (c.integrator ? std::string(toString(*c.integrator)) : "preset") +
         (c.steps ? " steps " + std::to_string(*c.steps) : "");
}

// The README's table of references at the strand end: file -> {Gamma(L), w(L), Q(L)}.
std::map<std::string, std::array<double, 3>> readmeReferences() {
  std::istringstream in(readTextFile(kCases + "/README.md"));
  std::map<std::string, std::array<double, 3>> refs;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("| case_", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream row(line.substr(1));
    std::string cell;
    while (std::getline(row, cell, '|')) cells.push_back(cell);
    if (cells.size() < 4) continue;
    auto trim = [](std::string t) { return t.substr(t.find_first_not_of(' '), t.find_last_not_of(' ') - t.find_first_not_of(' ') + 1); };
    std::array<double, 3> values{};
    bool numbers = true;
    for (int i = 0; i < 3 && numbers; ++i) {
      char* end = nullptr;
      const std::string text = trim(cells[i + 1]);
      values[i] = std::strtod(text.c_str(), &end);
      numbers = end == text.c_str() + text.size();
    }
    if (numbers) refs[trim(cells[0])] = values;  // the table of references, not the one of observations
  }
  return refs;
}

// The promise: Q(L) and w(L) within the tolerance, Gamma(L) too where it is visible (at least
// kVisible of the strand's peak), or a flag.
void expectWithinPromiseOrFlagged(const Solved& got, double gamma, double width, double power, double peak,
                                  const std::string& where) {
  const StrandNode& end = got.table.nodes().back();
  const double errQ = relative(end.power, power), errW = relative(std::sqrt(end.widthSq), width);
  const bool visible = gamma >= StrandSolver::kVisible * peak;
  const double errG = visible ? relative(end.gamma, gamma) : 0.0;
  std::printf("[ case ] %-44s Q %.2e  w %.2e  Gamma %.2e%s  estimate %.2e  %lld steps  %s\n", where.c_str(), errQ,
              errW, errG, visible ? "" : " (invisible)", got.diagnostics.errorEstimate,
              static_cast<long long>(got.diagnostics.substeps), describeFlags(got.diagnostics).c_str());
  if (flagged(got.diagnostics)) return;
  EXPECT_LE(errQ, kPolicyTolerance) << where;
  EXPECT_LE(errW, kPolicyTolerance) << where;
  EXPECT_LE(errG, kPolicyTolerance) << where;
  // The estimate is what the flag rests on: it must bound the errors it is meant to bound (above
  // 1e-5, where the references' own errors, up to about 1e-7, do not decide it).
  const double err = std::max(errQ, errG);
  if (err > 1e-5) {
    EXPECT_GE(got.diagnostics.errorEstimate, 0.5 * err) << where << ": the estimate is not conservative";
  }
}

double peakOf(const StrandTable& t) {
  double peak = 0.0;
  for (const StrandNode& n : t.nodes()) peak = std::max(peak, n.gamma);
  return peak;
}

TEST(NumericsCases, ReferenceCasesWithEveryIntegrator) {
  GLOW_REQUIRE_NUMERICS_CASES();
  const auto refs = readmeReferences();
  ASSERT_EQ(refs.size(), 4u) << "the README's reference table changed";
  for (const auto& [name, ref] : refs) {
    std::vector<Choice> choices;
    for (Integrator i : kAll) choices.push_back({i, {}, {}});
    // The step counts the README names: exponential at 32 (case R) and 8 (case P); Euler at 16
    // is the presets' own.
    choices.push_back({Integrator::Exponential, 32, {}});
    choices.push_back({Integrator::Exponential, 8, {}});
    // The peak from rk45 at 1e-10: Gamma(L) of case S is 1e-16 of it, below visibility.
    const double peak = peakOf(solveCase(name, {Integrator::DormandPrince45, 256, 1e-10}).table);
    for (const Choice& c : choices) expectWithinPromiseOrFlagged(solveCase(name, c), ref[0], ref[1], ref[2], peak, label(name, c));
  }
}

// The closed form of a uniform column with kappa = 0 and a piecewise-linear ion density profile:
// k(s) = alpha0 - eta - (beta P0 / v0) f(s / L), so K(s) is piecewise quadratic, and with the
// saturation cap K_sat = K - max(0, max_{s' <= s} K - K_max) (docs/solver.md, "Saturation").
// Q = c_x alpha0 Gamma0 integral of e^{K_sat}, by composite 8-point Gauss-Legendre on 2e4 panels
// (the running maximum taken along the quadrature points, in order).
struct ColumnReference {
  double gamma, widthSq, power;
};
ColumnReference uniformColumnWithProfile(const StrandCoefficients& c) {
  auto profileIntegral = [&](double u) {  // integral_0^u f
    double sum = 0.0, prevU = 0.0, prevF = c.ionProfile.factor(0.0);
    std::vector<double> us;
    for (const IonDensityKnot& k : c.ionProfile.knots)
      if (k.u > 0.0 && k.u < u) us.push_back(k.u);
    us.push_back(u);
    for (double x : us) {
      const double f = c.ionProfile.factor(x);
      sum += 0.5 * (f + prevF) * (x - prevU);
      prevU = x;
      prevF = f;
    }
    return sum;
  };
  const double recombination = c.beta * c.ionDensity / c.driftSpeed;
  auto exponent = [&](double s) { return (c.alpha0 - c.eta) * s - recombination * c.length * profileIntegral(s / c.length); };
  static const double x[8] = {-0.9602898564975363, -0.7966664774136267, -0.5255324099163290, -0.1834346424956498,
                              0.1834346424956498,  0.5255324099163290,  0.7966664774136267,  0.9602898564975363};
  static const double w[8] = {0.1012285362903763, 0.2223810344533745, 0.3137066458778873, 0.3626837833783620,
                              0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  const int panels = 20000;
  const double h = c.length / panels;
  double sum = 0.0, runningMax = 0.0;
  for (int p = 0; p < panels; ++p)
    for (int q = 0; q < 8; ++q) {
      const double k = exponent((p + 0.5 + 0.5 * x[q]) * h);
      runningMax = std::max(runningMax, k);
      sum += w[q] * 0.5 * h * std::exp(k - std::max(0.0, runningMax - c.saturation));
    }
  const double kEnd = exponent(c.length);
  runningMax = std::max(runningMax, kEnd);
  return {c.rootCurrent * std::exp(kEnd - std::max(0.0, runningMax - c.saturation)),
          sqr(c.rootWidth) + 4.0 * c.diffusion / c.driftSpeed * c.length,
          c.intensityScale * c.alpha0 * c.rootCurrent * sum};
}

TEST(NumericsCases, CurrentsThatDipFarBelowVisibilityRegrow) {
  // flush_recovery: k = -800/m over the first 10% (Gamma falls by e^-80), then +200/m: it regrows
  // to the saturated Gamma0 e^20. invisible_recovery: a dip of e^-20 and regrowth to 7.2005e10.
  GLOW_REQUIRE_NUMERICS_CASES();
  for (const std::string name : {"flush_recovery.json", "invisible_recovery.json"}) {
    const StrandCoefficients c = solveCase(name).coefficients;
    const ColumnReference ref = uniformColumnWithProfile(c);
    if (name == "invisible_recovery.json") {
      EXPECT_NEAR(ref.gamma / 7.2005e10, 1.0, 1e-4) << "closed form vs README";
    } else {
      EXPECT_NEAR(ref.gamma, c.saturatedCurrent(), 1e-9 * ref.gamma);
    }
    for (Integrator i : kAll) {  // (the presets' 16 steps are the README's)
      const Choice choice{i, {}, {}};
      const Solved got = solveCase(name, choice);
      expectWithinPromiseOrFlagged(got, ref.gamma, std::sqrt(ref.widthSq), ref.power, peakOf(got.table),
                                   label(name, choice));
      // Never the old permanent flush: the current comes back whatever the flags.
      EXPECT_GT(got.table.nodes().back().gamma, 0.5 * ref.gamma) << label(name, choice);
    }
  }
}

TEST(NumericsCases, SweepCasesMatchAConvergedSolve) {
  GLOW_REQUIRE_NUMERICS_CASES();
  for (const auto& entry : std::filesystem::directory_iterator(kCases)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind("sweep_pid", 0) != 0) continue;
    const Solved ref = solveCase(name, {Integrator::DormandPrince45, {}, 1e-10});
    ASSERT_FALSE(ref.diagnostics.stepLimit) << name << ": the reference itself ran out of steps";
    const StrandNode& end = ref.table.nodes().back();
    // The preset defaults, as the README ran them; and RK4, an explicit method under the same promise
    // (Euler's million-step runs on these are the subject of the next tests).
    for (const Choice& choice : {Choice{}, Choice{Integrator::RK4, {}, {}}}) {
      const Solved got = solveCase(name, choice);
      expectWithinPromiseOrFlagged(got, end.gamma, std::sqrt(end.widthSq), end.power, peakOf(ref.table),
                                   label(name, choice));
    }
  }
}

TEST(NumericsCases, StiffDecayNeverCrossesTheStabilityBoundSilently) {
  // sweep_pid87 with Euler and 10 steps: k = -1e30 per metre on a 1e6 m strand. Q(L) = c_x alpha0
  // Gamma0 / |k| = 1e25 (README); the old step floor let h|k| reach 1e23 and gave 1e48.
  GLOW_REQUIRE_NUMERICS_CASES();
  const Solved got = solveCase("sweep_pid87.json", {Integrator::ForwardEuler, 10, {}});
  EXPECT_FALSE(got.diagnostics.unstable);
  if (!flagged(got.diagnostics)) {
    EXPECT_NEAR(got.table.totalPower() / 1e25, 1.0, kPolicyTolerance);
  }
  const Solved raw = solveCase("sweep_pid87.json", {Integrator::ForwardEuler, 10, {}, StabilityPolicy::Raw});
  EXPECT_TRUE(raw.diagnostics.unstable && raw.diagnostics.clamped) << "raw Euler at h|k| = 1e35 must be flagged";
}

TEST(NumericsCases, PresetDefaultsStayWithinTheStepBudget) {
  // step_limit_exponential_default used to take 2,000,016 steps and hit the budget.
  GLOW_REQUIRE_NUMERICS_CASES();
  const Solved got = solveCase("step_limit_exponential_default.json");
  EXPECT_FALSE(got.diagnostics.stepLimit);
  EXPECT_LT(got.diagnostics.substeps, 20000);
  // rk45 runs out of steps on this strand even at 1e-8; the exponential integrator on a table 256
  // times finer is the converged solve.
  const Solved ref = solveCase("step_limit_exponential_default.json", {Integrator::Exponential, 4096, {}});
  ASSERT_FALSE(flagged(ref.diagnostics));
  EXPECT_NEAR(got.table.totalPower() / ref.table.totalPower(), 1.0, kPolicyTolerance);
}

TEST(NumericsCases, CoarserTablesDoNotTakeMoreSteps) {
  // ratchet: sub-steps used to be sized from the rates at the far end of each table interval, so
  // one interval took 4346 exponential (1,028,058 Euler) steps against 162 (43,643) for 64.
  GLOW_REQUIRE_NUMERICS_CASES();
  for (Integrator i : {Integrator::Exponential, Integrator::ForwardEuler, Integrator::RK4}) {
    const Solved one = solveCase("ratchet.json", {i, 1, {}}), many = solveCase("ratchet.json", {i, 64, {}});
    std::printf("[ ratchet ] %-11s 1 interval: %lld steps, 64 intervals: %lld steps\n", std::string(toString(i)).c_str(),
                static_cast<long long>(one.diagnostics.substeps), static_cast<long long>(many.diagnostics.substeps));
    EXPECT_LE(one.diagnostics.substeps, 2 * many.diagnostics.substeps) << toString(i);
    EXPECT_NEAR(one.table.totalPower() / many.table.totalPower(), 1.0, kPolicyTolerance) << toString(i);
  }
}

TEST(NumericsCases, MessagesShowWhyAValueIsRefused) {
  GLOW_REQUIRE_NUMERICS_CASES();
  auto errorOf = [](const std::string& name) {
    try {
      loadScene(kCases + "/" + name);
    } catch (const GlowError& e) {
      return std::string(e.what());
    }
    return std::string("(no error)");
  };
  // 0.001 (1 - 1e-12) must not print as 0.001, the range's own bound.
  const std::string rounded = errorOf("msg_value_rounded_pressure.json");
  EXPECT_NE(rounded.find("$.discharge.pressure"), std::string::npos) << rounded;
  EXPECT_NE(rounded.find("0.000999999999999"), std::string::npos) << rounded;
  EXPECT_NE(rounded.find("[0.001, 10000000]"), std::string::npos) << rounded;
  // A number beyond the double range names its key and its line:column.
  const std::string overflow = errorOf("msg_overflow_no_key.json");
  EXPECT_NE(overflow.find("$.discharge.alpha0"), std::string::npos) << overflow;
  EXPECT_NE(overflow.find("msg_overflow_no_key.json:1:"), std::string::npos) << overflow;
  EXPECT_NE(overflow.find("1e400"), std::string::npos) << overflow;
}

}  // namespace
}  // namespace glow
