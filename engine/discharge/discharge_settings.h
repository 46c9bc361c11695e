#pragma once
// The user's discharge parameters (MODEL.md section 2) and solver choices (section 3), as the
// preset's "discharge" section and its per-mesh / per-strand overrides hold them. Plain data in
// SI units; resolveCoefficients() (coefficients.h) turns them, with a gas, into the coefficients
// of one strand. docs/preset-discharge.md lists every key with its unit, range and default.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/math.h"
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
  // The glow's colour, linear sRGB, instead of the gas's lines (an artist's choice; its scale
  // does not matter: like the gas's it is used with its largest component 1, so the brightness
  // stays the physics'). None: the gas's colour.
  std::optional<Vec3> colour;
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

  // Keys, ranges and units of the preset's "discharge" section (docs/preset.md). The ranges are
  // physical, and they keep every product the solver forms finite: Gamma0 exp(K_max) c_x alpha L
  // stays far below the double range. `gas`, `ion_density_profile` and `colour` are read by
  // readDischarge (the gas against the gas library, the profile's knots for order, the colour
  // optional).
  template <class V> void visitFields(V&& v) {
    v("gas", gas, "gas preset in resources/gases.json: colour, and alpha/eta when ionization is townsend");
    v("ionization", ionization,
      Choices<IonizationSource>{{{"townsend", IonizationSource::Townsend}, {"direct", IonizationSource::Direct}}},
      "townsend: alpha0, kappa, eta from the gas's A, B at pressure and root_field; direct: as given");
    v("pressure", pressure, Range{1e-3, 1e7}, "Pa: gas pressure p (townsend)");
    v("root_field", rootField, Range{1e-3, 1e12}, "V/m: field F0 at the root (townsend)");
    v("alpha0", alpha0, Range{0.0, 1e15}, "1/m: ionisation coefficient at the root (direct)");
    v("kappa", kappa, Range{0.0, 1e3}, "B p / F0: how fast alpha falls with the field (direct)");
    v("eta", eta, Range{0.0, 1e15}, "1/m: attachment coefficient (direct)");
    v("beta", beta, Range{0.0, 1e-3}, "m^3/s: electron-ion recombination coefficient");
    v("ion_density", ionDensity, Range{0.0, 1e30}, "1/m^3: positive ion density P (times the profile)");
    v("diffusion", diffusion, Range{0.0, 1e6}, "m^2/s: transverse electron diffusion D");
    v("drift_speed", driftSpeed, Range{1e-3, 3e8}, "m/s: electron drift speed v0 at the root");
    v("field", field, Choices<FieldProfile>{{{"tip", FieldProfile::Tip}, {"uniform", FieldProfile::Uniform}}},
      "tip: g(s) = (l / (l + s))^2 from a sharp point; uniform: a tube's positive column (l = infinity)");
    v("falloff_length", falloffLength, Range{1e-9, 1e6}, "m: field falloff length l (tip)");
    v("root_current", rootCurrent, Range{0.0, 1e30}, "electrons/s: Gamma0 at the root (renderer units)");
    v("root_width", rootWidth, Range{1e-9, 1e3}, "m: Gaussian channel width w0 at the root");
    v("cutoff", cutoff, Range{1e-12, 0.5}, "tau: the active region is r <= w sqrt(ln(1/tau))");
    v("saturation", saturation, Range{0.0, 100.0}, "K_max: growth exponent cap, Gamma <= Gamma0 exp(K_max) (Raether-Meek ~20)");
    v("intensity_scale", intensityScale, Range{0.0, 1e10}, "c_x: emitted energy per ionising collision (renderer units)");
    v("solver", solver, "how the transport is integrated");
  }
  bool operator==(const DischargeSettings&) const = default;
};

// Why `key` of the discharge section ("solver/tolerance" for a key of its solver) changes nothing
// under these settings, or nullptr when it does: the editor draws such a control disabled with
// this as its tooltip. Only keys that a mode switch makes inert; a key never disables the key
// that would switch it back on.
const char* unusedBecause(const DischargeSettings& s, std::string_view key);

// The colour a strand's glow takes: `colour` scaled to its largest component 1, or the gas's.
Vec3 emissionColour(const DischargeSettings& settings, const Vec3& gasColour);

// Range of each component of discharge.colour; at least one must be above zero.
inline constexpr double kColourComponentMax = 1e3;

}  // namespace glow
