// Numerical stability at the extremes (MODEL.md section 3): alpha0, eta, beta P / v0 and D each
// over 13 decades and zero, strand lengths 1e-6 to 1e3 m, steps 1 to 1e5, every integrator, both
// evaluation modes, raw and default policy. Nothing may leave the solver non-finite or negative;
// raw explicit steps beyond the stability bound must be reported; the default policy must stay
// within 1% of the exponential integrator. Plus saturation at alpha0 L = 1e4.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <vector>

#include "closed_form.h"
#include "discharge/accurate_solve.h"
#include "discharge/integrators.h"
#include "discharge/strand_solver.h"

namespace glow {
namespace {

constexpr Integrator kIntegrators[] = {Integrator::ForwardEuler, Integrator::Midpoint, Integrator::RK4,
                                       Integrator::DormandPrince45, Integrator::Exponential};

enum class Swept { Alpha, Eta, Recombination, Diffusion };
const char* nameOf(Swept p) {
  switch (p) {
    case Swept::Alpha: return "alpha0";
    case Swept::Eta: return "eta";
    case Swept::Recombination: return "beta*P/v0";
    case Swept::Diffusion: return "D";
  }
  return "?";
}

// A tip-field strand with kappa = 0.5 (alpha varies along s) and one swept coefficient.
StrandCoefficients sweptStrand(Swept p, double value, double length) {
  StrandCoefficients c;
  c.length = length;
  c.alpha0 = 5.0 / length;  // growth exponent about 5 unless swept
  c.kappa = 0.5;
  c.eta = 0.0;
  c.driftSpeed = 1e5;
  c.beta = 1e-10;
  c.ionDensity = 0.0;
  c.diffusion = 1e-2;
  c.falloffLength = 0.25 * length;  // g falls by 25 over the strand
  c.rootCurrent = 1.0;
  c.rootWidth = 1e-2 * length;
  switch (p) {
    case Swept::Alpha: c.alpha0 = value; break;
    case Swept::Eta: c.eta = value; break;
    case Swept::Recombination: c.ionDensity = value * c.driftSpeed / c.beta; break;
    case Swept::Diffusion: c.diffusion = value; break;
  }
  return c;
}

bool sane(const StrandState& y) {
  return std::isfinite(y.gamma) && std::isfinite(y.widthSq) && std::isfinite(y.power) && y.gamma >= 0.0 &&
         y.widthSq > 0.0 && y.power >= 0.0;
}
bool sane(const StrandNode& n) {
  return sane(StrandState{n.gamma, n.widthSq, n.power}) && std::isfinite(n.rate) &&
         std::isfinite(n.widthRate) && std::isfinite(n.powerDensity) && n.powerDensity >= 0.0;
}

// |x - ref| <= 1% of max(|ref|, 1% of the reference's peak): relative where the value matters,
// absolute below 1e-4 of the strand's peak (e^-9 and less of it is invisible).
bool within1Percent(double x, double ref, double peak) {
  return std::abs(x - ref) <= 0.01 * std::max(std::abs(ref), 0.01 * peak);
}

struct Tally {
  int64_t solves = 0, substeps = 0, lookups = 0, compared = 0, unstableRaw = 0;
};

void checkCase(Swept p, double value, double length, int64_t steps, Tally& tally) {
  const StrandCoefficients c = sweptStrand(p, value, length);
  // Reference: the exponential integrator on a refinement of the same nodes.
  const int64_t refine = std::max<int64_t>(1, 4096 / steps);
  SolverSettings ref;
  ref.integrator = Integrator::Exponential;
  ref.steps = steps * refine;
  const StrandSolution reference = StrandSolver(c, ref).solve();
  double peakGamma = 0.0;
  for (const StrandNode& n : reference.table.nodes()) peakGamma = std::max(peakGamma, n.gamma);
  const std::string where = std::string(nameOf(p)) + "=" + std::to_string(value) + " L=" +
                            std::to_string(length) + " steps=" + std::to_string(steps);

  for (Integrator integrator : kIntegrators) {
    for (StabilityPolicy policy : {StabilityPolicy::Raw, StabilityPolicy::Default}) {
      SolverSettings settings;
      settings.integrator = integrator;
      settings.steps = steps;
      settings.policy = policy;
      const StrandSolver solver(c, settings);
      const StrandSolution sol = solver.solve();
      tally.substeps += sol.diagnostics.substeps;
      ++tally.solves;
      const std::string label = where + " " + std::string(toString(integrator)) + " " +
                                std::string(toString(policy));
      for (const StrandNode& n : sol.table.nodes()) ASSERT_TRUE(sane(n)) << label;
      ASSERT_TRUE(sane(sol.table.at(0.37 * length))) << label;
      if (policy == StabilityPolicy::Raw && sol.diagnostics.unstable) ++tally.unstableRaw;
      // Point-wise mode: at a node about a third along (it must equal the table there) and
      // between nodes. Not for error-controlled Euler, whose honest step counts on these stiff
      // strands (1e5 and more) would triple the sweep's time; ClosedForm.PointWiseAgreesWithCached
      // checks it at the nodes.
      if (integrator != Integrator::ForwardEuler || policy != StabilityPolicy::Default) {
        const int64_t third = steps / 3;
        const StrandState atNode = solver.integrateTo(sol.table.nodePosition(third));
        ASSERT_TRUE(sane(atNode)) << label;
        EXPECT_EQ(atNode.gamma, sol.table.nodes()[third].gamma) << label;
        ASSERT_TRUE(sane(solver.integrateTo((steps > 1000 ? 0.0013 : 0.37) * length))) << label;
        tally.lookups += 2;
      }
      if (policy != StabilityPolicy::Default) continue;
      EXPECT_FALSE(sol.diagnostics.unstable) << label;
      for (int64_t n = 0; n <= steps; n += std::max<int64_t>(1, steps / 16)) {
        const StrandNode& a = sol.table.nodes()[n];
        const StrandNode& b = reference.table.nodes()[n * refine];
        EXPECT_TRUE(within1Percent(a.gamma, b.gamma, peakGamma))
            << label << " node " << n << " Gamma " << a.gamma << " vs " << b.gamma;
        EXPECT_TRUE(within1Percent(a.widthSq, b.widthSq, b.widthSq))
            << label << " node " << n << " w^2 " << a.widthSq << " vs " << b.widthSq;
        ++tally.compared;
      }
      const double q = sol.table.totalPower(), qRef = reference.table.totalPower();
      EXPECT_TRUE(within1Percent(q, qRef, qRef)) << label << " Q " << q << " vs " << qRef;
    }
  }
}

TEST(StabilitySweep, ExtremesStayFiniteNonNegativeAndAccurate) {
  const auto start = std::chrono::steady_clock::now();
  std::vector<double> values{0.0};
  for (int e = -6; e <= 7; ++e) values.push_back(std::pow(10.0, e));  // 13 decades
  // Every length with two step counts (the full product would add nothing but time: the
  // coefficients already enter only through alpha0 L, eta L, ... and h |k|).
  const std::pair<double, int64_t> lengthSteps[] = {{1e-6, 1}, {1e-3, 40}, {1.0, 3}, {1e3, 1000},
                                                    {1e3, 1}};
  Tally tally;
  for (Swept p : {Swept::Alpha, Swept::Eta, Swept::Recombination, Swept::Diffusion})
    for (double value : values)
      for (const auto& [length, steps] : lengthSteps) checkCase(p, value, length, steps, tally);
  // The largest step count on one extreme per coefficient, to keep the sweep to seconds (it
  // also runs under the sanitizers).
  checkCase(Swept::Alpha, 1e7, 1e3, 100000, tally);
  checkCase(Swept::Eta, 1e7, 1e3, 100000, tally);
  checkCase(Swept::Recombination, 0.0, 1e-6, 100000, tally);
  checkCase(Swept::Diffusion, 1e7, 1e-6, 100000, tally);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("[ sweep ] %lld solves (%lld steps taken), %lld point-wise lookups, %lld node comparisons, "
              "%lld raw runs flagged unstable, %.2f s\n",
              static_cast<long long>(tally.solves), static_cast<long long>(tally.substeps),
              static_cast<long long>(tally.lookups),
              static_cast<long long>(tally.compared), static_cast<long long>(tally.unstableRaw), seconds);
  EXPECT_GT(tally.unstableRaw, 0);
}

// The same extremes with an accuracy target (solver.accuracy): the solver's own choice stays finite
// and non-negative, and it meets the target against the refined exponential reference or says
// it did not (inaccurate, step limit or clamped).
TEST(StabilitySweep, ExtremesWithAnAccuracyTargetStayFiniteNonNegativeAndMeetItOrFlag) {
  std::vector<double> values{0.0};
  for (int e = -6; e <= 7; ++e) values.push_back(std::pow(10.0, e));
  int solves = 0, flagged = 0, unjudged = 0;
  for (Swept p : {Swept::Alpha, Swept::Eta, Swept::Recombination, Swept::Diffusion})
    for (double value : values)
      for (double length : {1e-6, 1.0, 1e3}) {
        const StrandCoefficients c = sweptStrand(p, value, length);
        // The reference: the exponential integrator on a fine table under the default policy,
        // used where its own estimate is below 1e-6 (a thousandth of the target).
        SolverSettings ref;
        ref.integrator = Integrator::Exponential;
        ref.steps = 4096;
        const StrandSolution reference = StrandSolver(c, ref).solve();
        SolverSettings settings;
        settings.accuracy = 1e-3;
        const AccurateSolve chosen = solveToAccuracy(c, settings);
        const std::string label = std::string(nameOf(p)) + "=" + std::to_string(value) + " L=" + std::to_string(length);
        for (const StrandNode& n : chosen.solution.table.nodes()) ASSERT_TRUE(sane(n)) << label;
        ++solves;
        const StrandDiagnostics& d = chosen.solution.diagnostics;
        if (d.inaccurate || d.stepLimit || d.clamped) {
          ++flagged;
          continue;
        }
        if (reference.diagnostics.inaccurate || reference.diagnostics.stepLimit || !(reference.diagnostics.errorEstimate <= 1e-6)) {
          ++unjudged;
          continue;
        }
        const double q = chosen.solution.table.totalPower(), qRef = reference.table.totalPower();
        EXPECT_LE(std::abs(q - qRef), 1e-3 * qRef + 1e-300) << label << " Q " << q << " vs " << qRef;
      }
  std::printf("[ sweep ] accuracy 1e-3: %d solves, %d flagged, %d without a reference to 1e-6\n", solves, flagged, unjudged);
  EXPECT_LE(flagged, solves / 10);
  EXPECT_LE(unjudged, solves / 10);
}

TEST(StabilitySweep, RawExplicitBeyondTheBoundIsReportedUnstable) {
  // Pure attachment on a uniform column: k = -3 per metre, one step of h = 1 m, so h|k| = 3,
  // beyond Euler's and midpoint's bound 2 and RK4's 2.785. Reference: Gamma(L) = Gamma0 e^-3.
  StrandCoefficients c = sweptStrand(Swept::Eta, 3.0, 1.0);
  c.alpha0 = 0.0;
  c.falloffLength = kInfinity;
  const double exact = c.rootCurrent * std::exp(-3.0);
  for (Integrator integrator : {Integrator::ForwardEuler, Integrator::Midpoint, Integrator::RK4}) {
    SolverSettings settings;
    settings.integrator = integrator;
    settings.steps = 1;
    settings.policy = StabilityPolicy::Raw;
    const StrandSolution raw = StrandSolver(c, settings).solve();
    EXPECT_TRUE(raw.diagnostics.unstable) << toString(integrator);
    EXPECT_DOUBLE_EQ(raw.diagnostics.maxStepRate, 3.0);
    EXPECT_GE(raw.table.nodes().back().gamma, 0.0);
    settings.policy = StabilityPolicy::Default;
    const StrandSolution fixed = StrandSolver(c, settings).solve();
    EXPECT_FALSE(fixed.diagnostics.unstable) << toString(integrator);
    EXPECT_GT(fixed.diagnostics.substeps, 1) << toString(integrator);
    // The default policy's cap: half the smaller of the stability and positivity bounds.
    const IntegratorTraits& traits = traitsOf(integrator);
    EXPECT_LE(fixed.diagnostics.maxTakenRate, 0.5 * std::min(traits.stabilityBound, traits.positivityBound) * 1.0001);
    EXPECT_NEAR(fixed.table.nodes().back().gamma / exact, 1.0, 0.01) << toString(integrator);
  }
  // Forward Euler at h|k| = 3 goes negative (1 - 3 = -2): clamped to zero and flagged.
  SolverSettings euler;
  euler.integrator = Integrator::ForwardEuler;
  euler.steps = 1;
  euler.policy = StabilityPolicy::Raw;
  const StrandSolution raw = StrandSolver(c, euler).solve();
  EXPECT_TRUE(raw.diagnostics.clamped);
  EXPECT_EQ(raw.table.nodes().back().gamma, 0.0);
}

TEST(StabilitySweep, SaturationCapsTheAvalanche) {
  // alpha0 L = 1e4: without the cap Gamma would be Gamma0 e^10000 (overflow). With it,
  // Gamma <= Gamma0 exp(K_max) everywhere and reaches it (MODEL.md section 2, "Saturation").
  StrandCoefficients c = sweptStrand(Swept::Alpha, 1e4, 1.0);
  c.kappa = 0.0;
  c.falloffLength = kInfinity;
  const double cap = c.rootCurrent * std::exp(c.saturation);
  for (Integrator integrator : kIntegrators) {
    for (StabilityPolicy policy : {StabilityPolicy::Raw, StabilityPolicy::Default}) {
      for (int64_t steps : {1, 10, 1000}) {
        SolverSettings settings;
        settings.integrator = integrator;
        settings.steps = steps;
        settings.policy = policy;
        const StrandSolver solver(c, settings);
        const StrandSolution sol = solver.solve();
        for (const StrandNode& n : sol.table.nodes()) {
          ASSERT_TRUE(sane(n));
          ASSERT_LE(n.gamma, cap);
        }
        EXPECT_LE(solver.integrateTo(0.5).gamma, cap);
        // Raw forward Euler with one step stops at Gamma0 (1 + 1e4): exactly what was asked.
        if (policy == StabilityPolicy::Raw && steps == 1 && integrator != Integrator::Exponential &&
            integrator != Integrator::DormandPrince45)
          continue;
        EXPECT_TRUE(sol.diagnostics.saturated) << toString(integrator) << " " << steps;
        EXPECT_DOUBLE_EQ(sol.table.nodes().back().gamma, cap) << toString(integrator) << " " << steps;
      }
    }
  }
  // The exponential integrator resolves where the cap is reached inside a step:
  // Q(L) = c_x alpha (Gamma_sat - Gamma0) / alpha + c_x alpha Gamma_sat (L - K_max / alpha).
  SolverSettings settings;
  settings.steps = 1;
  const double q = c.intensityScale * ((cap - c.rootCurrent) + c.alpha0 * cap * (1.0 - c.saturation / c.alpha0));
  EXPECT_NEAR(StrandSolver(c, settings).solve().table.totalPower() / q, 1.0, 1e-12);
}

TEST(StabilitySweep, LargestSaturationLimitAndRatesDoNotOverflow) {
  StrandCoefficients c = sweptStrand(Swept::Alpha, 1e15, 1e3);
  c.saturation = 100.0;
  c.rootCurrent = 1e30;
  c.intensityScale = 1e10;
  for (Integrator integrator : kIntegrators) {
    SolverSettings settings;
    settings.integrator = integrator;
    settings.steps = 2;
    settings.policy = StabilityPolicy::Raw;
    const StrandSolution sol = StrandSolver(c, settings).solve();
    for (const StrandNode& n : sol.table.nodes()) EXPECT_TRUE(sane(n)) << toString(integrator);
  }
}

}  // namespace
}  // namespace glow
