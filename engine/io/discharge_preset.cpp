#include "io/discharge_preset.h"

#include "discharge/gas.h"

namespace glow {

namespace {

// Physical ranges (docs/preset-discharge.md). They also keep every product the solver forms
// finite: Gamma0 exp(K_max) c_x alpha L stays far below the double range.
const Range kPressure{1e-3, 1e7};          // Pa: 1e-5 Torr to 100 atm
const Range kField{1e-3, 1e12};            // V/m
const Range kRate{0.0, 1e15};              // 1/m: alpha0, eta
const Range kKappa{0.0, 1e3};
const Range kBeta{0.0, 1e-3};              // m^3/s
const Range kIonDensity{0.0, 1e30};        // 1/m^3
const Range kProfileFactor{0.0, 1e6};
const Range kDiffusion{0.0, 1e6};          // m^2/s
const Range kDriftSpeed{1e-3, 3e8};        // m/s, below the speed of light
const Range kFalloffLength{1e-9, 1e6};     // m
const Range kRootCurrent{0.0, 1e30};       // 1/s
const Range kRootWidth{1e-9, 1e3};         // m
const Range kCutoff{1e-12, 0.5};
const Range kSaturation{0.0, 100.0};
const Range kIntensityScale{0.0, 1e10};
const Range kSteps{1, 1e6};
const Range kTolerance{1e-12, 1e-1};

template <typename Enum>
Enum readEnum(ObjectReader& reader, const std::string& key, Enum fallback,
              std::optional<Enum> (*parse)(std::string_view), std::string_view (*name)(Enum),
              const std::vector<std::string>& allowed) {
  return *parse(reader.choice(key, std::string(name(fallback)), allowed));
}

std::string_view ionizationName(IonizationSource s) {
  return s == IonizationSource::Townsend ? "townsend" : "direct";
}
std::optional<IonizationSource> parseIonization(std::string_view n) {
  if (n == "townsend") return IonizationSource::Townsend;
  if (n == "direct") return IonizationSource::Direct;
  return std::nullopt;
}
std::string_view fieldName(FieldProfile f) { return f == FieldProfile::Tip ? "tip" : "uniform"; }
std::optional<FieldProfile> parseField(std::string_view n) {
  if (n == "tip") return FieldProfile::Tip;
  if (n == "uniform") return FieldProfile::Uniform;
  return std::nullopt;
}

SolverSettings readSolver(ObjectReader reader, const SolverSettings& base) {
  SolverSettings s = base;
  s.integrator = readEnum<Integrator>(reader, "integrator", base.integrator, parseIntegrator, toString,
                                      {"euler", "midpoint", "rk4", "rk45", "exponential"});
  s.steps = reader.integer("steps", base.steps, kSteps);
  s.tolerance = reader.number("tolerance", base.tolerance, kTolerance);
  s.mode = readEnum<EvaluationMode>(reader, "mode", base.mode, parseEvaluationMode, toString,
                                    {"cached", "pointwise"});
  s.policy = readEnum<StabilityPolicy>(reader, "policy", base.policy, parseStabilityPolicy, toString,
                                       {"default", "raw"});
  reader.finish();
  return s;
}

// [[u, factor], ...] with u strictly increasing in [0, 1].
std::vector<IonDensityKnot> readProfile(ObjectReader& reader, const std::vector<IonDensityKnot>& base) {
  if (!reader.has("ion_density_profile")) {
    reader.markKnown("ion_density_profile");
    return base;
  }
  const Json& array = reader.array("ion_density_profile");
  const std::string path = reader.pathOf("ion_density_profile");
  std::vector<IonDensityKnot> knots;
  for (size_t i = 0; i < array.size(); ++i) {
    const std::string where = path + "[" + std::to_string(i) + "]";
    const Json& knot = array[i];
    if (!knot.is_array() || knot.size() != 2)
      failAt(reader.source(), where, "expected [u, factor] with u = s / L in [0, 1]");
    const double u = readNumber(knot[0], where + "[0]", Range{0.0, 1.0}, reader.source());
    const double factor = readNumber(knot[1], where + "[1]", kProfileFactor, reader.source());
    if (!knots.empty() && !(u > knots.back().u))
      failAt(reader.source(), where + "[0]", "u must increase strictly along the profile");
    knots.push_back({u, factor});
  }
  return knots;
}

std::string readGasName(ObjectReader& reader, const std::string& base) {
  const std::string name = reader.string("gas", base);
  const GasLibrary& gases = GasLibrary::builtin();
  if (gases.tryFind(name)) return name;
  std::string known;
  for (const Gas& g : gases.gases()) known += (known.empty() ? "" : ", ") + ("\"" + g.name + "\"");
  reader.fail("gas", "unknown gas \"" + name + "\"; known gases are " + known);
}

}  // namespace

DischargeSettings readDischarge(ObjectReader& reader, const DischargeSettings& base) {
  DischargeSettings s = base;
  s.gas = readGasName(reader, base.gas);
  s.ionization = readEnum<IonizationSource>(reader, "ionization", base.ionization, parseIonization,
                                            ionizationName, {"townsend", "direct"});
  s.pressure = reader.number("pressure", base.pressure, kPressure);
  s.rootField = reader.number("root_field", base.rootField, kField);
  s.alpha0 = reader.number("alpha0", base.alpha0, kRate);
  s.kappa = reader.number("kappa", base.kappa, kKappa);
  s.eta = reader.number("eta", base.eta, kRate);
  s.beta = reader.number("beta", base.beta, kBeta);
  s.ionDensity = reader.number("ion_density", base.ionDensity, kIonDensity);
  s.ionDensityProfile = readProfile(reader, base.ionDensityProfile);
  s.diffusion = reader.number("diffusion", base.diffusion, kDiffusion);
  s.driftSpeed = reader.number("drift_speed", base.driftSpeed, kDriftSpeed);
  s.field = readEnum<FieldProfile>(reader, "field", base.field, parseField, fieldName, {"tip", "uniform"});
  s.falloffLength = reader.number("falloff_length", base.falloffLength, kFalloffLength);
  s.rootCurrent = reader.number("root_current", base.rootCurrent, kRootCurrent);
  s.rootWidth = reader.number("root_width", base.rootWidth, kRootWidth);
  s.cutoff = reader.number("cutoff", base.cutoff, kCutoff);
  s.saturation = reader.number("saturation", base.saturation, kSaturation);
  s.intensityScale = reader.number("intensity_scale", base.intensityScale, kIntensityScale);
  s.solver = readSolver(reader.object("solver"), base.solver);
  reader.finish();
  return s;
}

Json writeDischarge(const DischargeSettings& s) {
  Json profile = Json::array();
  for (const IonDensityKnot& k : s.ionDensityProfile) profile.push_back(Json::array({k.u, k.factor}));
  return Json{
      {"gas", s.gas},
      {"ionization", ionizationName(s.ionization)},
      {"pressure", s.pressure},
      {"root_field", s.rootField},
      {"alpha0", s.alpha0},
      {"kappa", s.kappa},
      {"eta", s.eta},
      {"beta", s.beta},
      {"ion_density", s.ionDensity},
      {"ion_density_profile", profile},
      {"diffusion", s.diffusion},
      {"drift_speed", s.driftSpeed},
      {"field", fieldName(s.field)},
      {"falloff_length", s.falloffLength},
      {"root_current", s.rootCurrent},
      {"root_width", s.rootWidth},
      {"cutoff", s.cutoff},
      {"saturation", s.saturation},
      {"intensity_scale", s.intensityScale},
      {"solver",
       {{"integrator", toString(s.solver.integrator)},
        {"steps", s.solver.steps},
        {"tolerance", s.solver.tolerance},
        {"mode", toString(s.solver.mode)},
        {"policy", toString(s.solver.policy)}}},
  };
}

}  // namespace glow
