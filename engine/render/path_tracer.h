#pragma once
// The unidirectional path tracer (pbrt-v4 section 13.4, PathIntegrator): at every non-specular
// vertex, next-event estimation of each light combined with BSDF sampling by multiple importance
// sampling (Veach 1997 chapter 9, power heuristic); Russian roulette after a few bounces.
#include "render/film.h"
#include "render/render_scene.h"
#include "render/sampler.h"

namespace glow {

// Which estimators of direct light are used. Mis is the renderer's; the other two exist so the
// tests can show that each alone is unbiased and the benchmark can show what MIS buys.
enum class LightStrategy {
  Mis,        // light sampling and BSDF sampling, weighted by the power heuristic
  LightOnly,  // next-event estimation only (BSDF-sampled rays count only after specular bounces)
  BsdfOnly,   // BSDF sampling only, emission collected where the sampled rays find it
};

struct IntegratorSettings {
  int maxDepth = 8;        // scattering vertices after the camera; 1 = direct light only
  int rouletteDepth = 3;   // vertices before Russian roulette may end a path
  LightStrategy lightStrategy = LightStrategy::Mis;
};

// One sample of the radiance arriving along `cameraRay`, with the first hit's feature buffers.
PixelSample tracePath(const RenderScene& scene, const Ray& cameraRay, Sampler& sampler,
                      const IntegratorSettings& settings);

}  // namespace glow
