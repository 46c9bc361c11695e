// Properties of the integrators themselves (MODEL.md section 3): stability functions on the
// negative real axis against the documented bounds, and the exponential integrator's helper.
#include <gtest/gtest.h>

#include <cmath>

#include "discharge/integrators.h"
#include "discharge/phi_functions.h"

namespace glow {
namespace {

TEST(Integrators, ExponentialMinusOneMatchesExpm1) {
  for (double x = -40.0; x <= 40.0; x += 0.0137) {
    const double expected = std::expm1(x);
    EXPECT_NEAR(exponentialMinusOne(x), expected, 4e-16 * std::abs(expected)) << x;
  }
  for (double x : {1e-300, -1e-20, 1e-9, -0.29999, 0.29999, 0.3, -0.3})
    EXPECT_NEAR(exponentialMinusOne(x), std::expm1(x), 4e-16 * std::abs(std::expm1(x))) << x;
  EXPECT_EQ(exponentialMinusOne(0.0), 0.0);
}

// One step of dGamma/ds = k Gamma from Gamma = 1 (alpha = 0, pure attachment, uniform field)
// gives the stability function R(z), z = h k.
double amplification(Integrator integrator, double z) {
  StrandCoefficients c;
  c.length = 1.0;
  c.alpha0 = 0.0;
  c.eta = -z;
  c.diffusion = 0.0;
  c.falloffLength = kInfinity;
  c.rootCurrent = 1.0;
  const StrandOde ode(c);
  return integratorStep(integrator, ode, 0.0, StrandState{1.0, 1.0, 0.0}, 1.0).gamma;
}

TEST(Integrators, StabilityBoundsAreTheRealStabilityIntervals) {
  // |R(-bound)| = 1 to the digits documented, and |R| < 1 just inside.
  for (Integrator integrator : {Integrator::ForwardEuler, Integrator::Midpoint, Integrator::RK4,
                                Integrator::DormandPrince45}) {
    const double bound = traitsOf(integrator).stabilityBound;
    EXPECT_LT(std::abs(amplification(integrator, -0.99 * bound)), 1.0) << toString(integrator);
    EXPECT_GT(std::abs(amplification(integrator, -1.01 * bound)), 1.0) << toString(integrator);
  }
  // Euler stays positive up to h|k| = 1; the exponential integrator is exp(z) for any z.
  EXPECT_GE(amplification(Integrator::ForwardEuler, -1.0), 0.0);
  EXPECT_LT(amplification(Integrator::ForwardEuler, -1.01), 0.0);
  for (double z : {-1e6, -30.0, -3.0, 0.5})
    EXPECT_NEAR(amplification(Integrator::Exponential, z), std::exp(z), 1e-15 * std::exp(z));
}

TEST(Integrators, SubstepBoundsKeepTheAmplificationAccurate) {
  // |R(-theta) e^theta - 1| <= 5e-4 theta at the default policy's bound, and at most 0.1%
  // per e-fold anywhere inside it.
  for (Integrator integrator : {Integrator::ForwardEuler, Integrator::Midpoint, Integrator::RK4}) {
    const double theta = traitsOf(integrator).substepBound;
    const double error = std::abs(amplification(integrator, -theta) * std::exp(theta) - 1.0);
    EXPECT_LE(error, 5.0e-4 * theta * (1.0 + 1e-3)) << toString(integrator);
    for (double z = 0.01 * theta; z < theta; z += 0.01 * theta)
      EXPECT_LE(std::abs(amplification(integrator, -z) * std::exp(z) - 1.0), 1e-3 * z) << toString(integrator);
    EXPECT_LE(theta, traitsOf(integrator).stabilityBound);
    EXPECT_LE(theta, traitsOf(integrator).positivityBound);
  }
}

}  // namespace
}  // namespace glow
