#pragma once
// A mesh's or a hand-drawn strand's discharge override (MODEL.md section 2: "per scene with a
// per-mesh or per-strand override"): the keys of the scene's discharge section it replaces, one
// std::optional per key of DischargeSettings, compared with ==, applied without parsing
// anything. The keys, ranges and meanings are DischargeSettings::visitFields'; the lists below
// only mirror its order (core/field_overrides.h checks that they do).
#include <optional>
#include <string>
#include <vector>

#include "core/field_overrides.h"
#include "discharge/discharge_settings.h"

namespace glow {

struct SolverOverride {
  std::optional<Integrator> integrator;
  std::optional<int64_t> steps;
  std::optional<double> tolerance;
  std::optional<double> accuracy;
  std::optional<EvaluationMode> mode;
  std::optional<StabilityPolicy> policy;

  template <class V> void visitFields(V&& v) {
    v(integrator); v(steps); v(tolerance); v(accuracy); v(mode); v(policy);
  }
  bool operator==(const SolverOverride&) const = default;
};

template <>
struct OverridesOf<SolverSettings> {
  using type = SolverOverride;
};

struct DischargeOverride {
  std::optional<std::string> gas;
  std::optional<IonizationSource> ionization;
  std::optional<double> pressure, rootField, alpha0, kappa, eta, beta, ionDensity, diffusion, driftSpeed;
  std::optional<FieldProfile> field;
  std::optional<double> falloffLength, rootCurrent, rootWidth, cutoff, saturation, intensityScale;
  SolverOverride solver;
  // Not a visitFields key (readDischarge reads it): overridden as a whole.
  std::optional<std::vector<IonDensityKnot>> ionDensityProfile;
  // Nor is the colour: an override may set one, or (JSON null) go back to the gas's.
  std::optional<std::optional<Vec3>> colour;

  // In DischargeSettings::visitFields order.
  template <class V> void visitFields(V&& v) {
    v(gas); v(ionization); v(pressure); v(rootField); v(alpha0); v(kappa); v(eta); v(beta); v(ionDensity);
    v(diffusion); v(driftSpeed); v(field); v(falloffLength); v(rootCurrent); v(rootWidth); v(cutoff);
    v(saturation); v(intensityScale); v(solver);
  }
  bool operator==(const DischargeOverride&) const = default;

  bool empty() const;
};

// The settings of a mesh or strand: the scene's, with the override's keys replaced.
DischargeSettings applyOverride(const DischargeSettings& scene, const DischargeOverride& override);

// The override that turns `scene` into `resolved`: exactly the keys in which they differ.
DischargeOverride overrideBetween(const DischargeSettings& resolved, const DischargeSettings& scene);

}  // namespace glow
