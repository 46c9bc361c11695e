// A randomized extreme sweep with an oracle (issue: "the default policy's 1% promise or a flag,
// not only finiteness"): strands with every coefficient drawn log-uniformly over many decades of
// its preset range (and zero), solved under the default policy, against rk45 at tolerance 1e-10.
// Every result must be within kPolicyTolerance of the oracle (Q at every node relative to Q(L);
// w; Gamma at every node where the oracle's current is visible) or flagged; and never non-finite
// or negative. Seeded, so every run draws the same strands.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "core/rng.h"
#include "discharge/strand_solver.h"

namespace glow {
namespace {

// 10^u for u uniform in [lo, hi], or zero with probability `zero`.
double logUniform(Pcg32& rng, double lo, double hi, double zero = 0.0) {
  if (rng.nextDouble() < zero) return 0.0;
  return std::pow(10.0, lo + (hi - lo) * rng.nextDouble());
}

StrandCoefficients randomStrand(Pcg32& rng) {
  StrandCoefficients c;
  c.length = logUniform(rng, -6, 3);
  // Growth and loss exponents over the strand from 1e-3 to 1e3 e-folds, and a few far beyond.
  const double efolds = logUniform(rng, -3, 3.5);
  c.alpha0 = logUniform(rng, 0, 1, 0.1) * efolds / c.length;
  c.kappa = logUniform(rng, -3, 1, 0.3);
  c.eta = logUniform(rng, -1, 0.5, 0.4) * efolds / c.length;
  c.driftSpeed = logUniform(rng, 2, 7);
  c.beta = 1e-13;
  const double recombination = logUniform(rng, -1, 0.5, 0.4) * efolds / c.length;  // beta P / v0
  c.ionDensity = recombination * c.driftSpeed / c.beta;
  if (rng.nextDouble() < 0.3) {  // a profile with a dip, a kink, or a rise
    c.ionProfile.knots = {{0.0, logUniform(rng, -1, 1)}, {0.2 + 0.3 * rng.nextDouble(), logUniform(rng, -2, 1.5)},
                          {0.7, logUniform(rng, -2, 1)}, {1.0, logUniform(rng, -1, 1)}};
  }
  c.diffusion = logUniform(rng, -4, 3, 0.1);
  c.falloffLength = rng.nextDouble() < 0.3 ? kInfinity : logUniform(rng, -2, 1) * c.length;
  c.rootCurrent = logUniform(rng, -3, 20);
  c.rootWidth = logUniform(rng, -3, -1) * c.length;
  c.saturation = rng.nextDouble() < 0.5 ? 20.0 : 100.0 * rng.nextDouble();
  c.intensityScale = logUniform(rng, -9, 0);
  return c;
}

bool sane(const StrandNode& n) {
  return std::isfinite(n.gamma) && n.gamma >= 0.0 && std::isfinite(n.widthSq) && n.widthSq > 0.0 &&
         std::isfinite(n.power) && n.power >= 0.0;
}

TEST(ExtremeOracle, DefaultPolicyKeepsItsPromiseOrFlags) {
  Pcg32 rng(20251218);
  int compared = 0, flagged = 0, oracleOut = 0, strands = 0;
  double worstUnflagged = 0.0;
  for (int i = 0; i < 160; ++i) {
    const StrandCoefficients c = randomStrand(rng);
    SolverSettings oracleSettings;
    oracleSettings.integrator = Integrator::DormandPrince45;
    oracleSettings.tolerance = 1e-10;
    oracleSettings.steps = 32;
    const StrandSolution oracle = StrandSolver(c, oracleSettings).solve();
    ++strands;
    if (oracle.diagnostics.stepLimit) {  // no converged answer to compare with
      ++oracleOut;
      continue;
    }
    double peak = 0.0;
    for (const StrandNode& n : oracle.table.nodes()) peak = std::max(peak, n.gamma);
    const double qL = oracle.table.totalPower();
    // Euler only on every fourth strand: its honest step counts run to 1e5 and more.
    for (Integrator integrator : {Integrator::Exponential, Integrator::Midpoint, Integrator::RK4, Integrator::ForwardEuler}) {
      if (integrator == Integrator::ForwardEuler && i % 4 != 0) continue;
      SolverSettings settings;
      settings.integrator = integrator;
      settings.steps = 32;  // the oracle's nodes
      const StrandSolution got = StrandSolver(c, settings).solve();
      const std::string where = "strand " + std::to_string(i) + " " + std::string(toString(integrator));
      double worst = 0.0;
      for (size_t n = 0; n < got.table.nodes().size(); ++n) {
        const StrandNode& a = got.table.nodes()[n];
        const StrandNode& b = oracle.table.nodes()[n];
        ASSERT_TRUE(sane(a)) << where << " node " << n;
        if (qL > 0.0) worst = std::max(worst, std::abs(a.power - b.power) / qL);
        worst = std::max(worst, std::abs(a.widthSq - b.widthSq) / b.widthSq);
        if (b.gamma >= StrandSolver::kVisible * peak && b.gamma > 0.0)
          worst = std::max(worst, std::abs(a.gamma - b.gamma) / b.gamma);
      }
      ++compared;
      const StrandDiagnostics& d = got.diagnostics;
      if (d.inaccurate || d.stepLimit || d.clamped || d.unstable) {
        ++flagged;
        continue;
      }
      worstUnflagged = std::max(worstUnflagged, worst);
      EXPECT_LE(worst, kPolicyTolerance) << where << " (estimate " << d.errorEstimate << ")";
    }
  }
  std::printf("[ oracle ] %d strands (%d without a converged oracle), %d solves compared, %d flagged, worst "
              "unflagged error %.2e\n", strands, oracleOut, compared, flagged, worstUnflagged);
  EXPECT_LE(oracleOut, strands / 10) << "the oracle must answer for most strands";
}

}  // namespace
}  // namespace glow
