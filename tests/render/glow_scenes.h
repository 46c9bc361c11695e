#pragma once
// Scenes with glow for the renderer tests: a straight strand with constant coefficients, whose
// emission has a closed form, optionally over a diffuse plane.
#include "pipeline/scene_glow.h"
#include "test_scenes.h"

namespace glow::testing {

// Direct coefficients with alpha = eta (so dGamma/ds = 0), no recombination, no diffusion, a
// uniform field: Gamma = Gamma0 and w = w0 all along the strand, so the emission is
//     e(s, r) = c_x alpha0 Gamma0 exp(-r^2 / w0^2) / (pi w0^2) * colour   for r <= R.
inline DischargeSettings constantStrandSettings(double width = 0.05) {
  DischargeSettings d;
  d.gas = "neon";
  d.ionization = IonizationSource::Direct;
  d.alpha0 = 2.0;
  d.kappa = 0.0;
  d.eta = 2.0;
  d.beta = 0.0;
  d.ionDensity = 0.0;
  d.diffusion = 0.0;
  d.field = FieldProfile::Uniform;
  d.rootCurrent = 1.5;
  d.rootWidth = width;
  d.intensityScale = 0.1;
  d.cutoff = 1e-3;
  d.solver.steps = 64;
  return d;
}

// Emission on the axis, before colour: c_x alpha0 Gamma0 / (pi w0^2).
inline double axialEmission(const DischargeSettings& d) {
  return d.intensityScale * d.alpha0 * d.rootCurrent / (kPi * d.rootWidth * d.rootWidth);
}

inline CubicBezier straightCurve(const Vec3& a, const Vec3& b) {
  return CubicBezier{{a, a + (b - a) / 3.0, a + 2.0 * (b - a) / 3.0, b}};
}

struct GlowTestScene {
  Scene scene;
  SceneGeometry geometry;
  std::shared_ptr<const GlowField> field;
  std::shared_ptr<const RenderScene> render;
};

inline GlowTestScene buildGlowScene(Scene scene) {
  GlowTestScene g;
  g.scene = std::move(scene);
  g.geometry = loadSceneGeometry(g.scene);
  g.field = std::make_shared<const GlowField>(makeGlowField(g.scene, g.geometry));
  g.render = buildRenderScene(g.scene, g.geometry, g.field);
  return g;
}

}  // namespace glow::testing
