#pragma once
// The user's discharge parameters (MODEL.md section 2) and solver choices (section 3), as the
// preset's "discharge" section and its per-mesh / per-strand overrides hold them. Plain data in
// SI units; resolveCoefficients() (coefficients.h) turns them, with a gas, into the coefficients
// of one strand. docs/preset-discharge.md lists every key with its unit, range and default.
#include <string>
#include <vector>

#include "discharge/solver_settings.h"

namespace glow {

// Where alpha0, kappa and eta come from.
enum class IonizationSource {
  Townsend,  // the gas's A, B and attachment at `pressure` and `rootField` (MODEL.md section 2)
  Direct,    // alpha0, kappa, eta as given
};

// The field along a strand: F(s) = F0 g(s).
enum class FieldProfile {
  Tip,      // g(s) = (l / (l + s))^2, falloff from a sharp tip over `falloffLength` l
  Uniform,  // g = 1 (l = infinity): the uniform positive column of a tube
};

// One knot of the positive ion density's profile along the strand: P(s) = ionDensity *
// factor(s / L), piecewise linear between knots and constant beyond the first and last.
struct IonDensityKnot {
  double u = 0.0;       // s / L in [0, 1]
  double factor = 1.0;  // dimensionless
  bool operator==(const IonDensityKnot&) const = default;
};

struct DischargeSettings {
  std::string gas = "neon";  // a name in resources/gases.json: colour, and coefficients if Townsend
  IonizationSource ionization = IonizationSource::Townsend;
  double pressure = 1333.22;  // p [Pa] (10 Torr)
  double rootField = 1.0e5;   // F0 [V/m], the field at the root
  double alpha0 = 1000.0;     // [1/m], ionisation at the root (Direct)
  double kappa = 1.0;         // B p / F0 [-], how fast alpha falls with the field (Direct)
  double eta = 0.0;           // [1/m], attachment (Direct)
  double beta = 2.0e-13;      // [m^3/s], electron-ion recombination coefficient
  double ionDensity = 1.0e15;                    // P [1/m^3]
  std::vector<IonDensityKnot> ionDensityProfile;  // empty: P is constant along the strand
  double diffusion = 0.1;        // D [m^2/s], transverse electron diffusion
  double driftSpeed = 1.0e5;     // v0 [m/s], electron drift speed at the root
  FieldProfile field = FieldProfile::Tip;
  double falloffLength = 0.02;   // l [m] (Tip only)
  double rootCurrent = 1.0;      // Gamma0 [electrons/s], in renderer units
  double rootWidth = 1.0e-3;     // w0 [m], Gaussian width of the channel at the root
  double cutoff = 1.0e-3;        // tau [-]: active region r <= w sqrt(ln(1/tau))
  double saturation = 20.0;      // K_max [-]: Gamma <= Gamma0 exp(K_max) (Raether-Meek)
  double intensityScale = 1.0e-9;  // c_x [J per ionising collision, renderer units]
  SolverSettings solver;
};

}  // namespace glow
