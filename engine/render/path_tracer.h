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
  // Shadow rays pass straight through dielectrics, scaled by each interface's Fresnel
  // transmission and the tint (the "transmissive shadows" of production renderers), so a neon
  // column inside its glass tube lights the room by next-event estimation instead of only
  // through caustic paths. Emission found by a specular chain that refracted through glass right
  // after a light-sampled vertex is then left out: those shadow rays already counted it.
  // Approximate (the refraction's offset and internal reflections are ignored, negligible for
  // thin glass); off: exact but noisy.
  bool transmissiveShadows = true;
  // Whether the first hit's feature buffers show the glow's level set (render/glow_level_set.h)
  // where a camera ray enters an active region. Its sphere tracing is about a fifth of a sample's
  // time on the default scene, so it is left out where nothing reads albedo, normal or depth (a
  // PNG without the denoiser, the viewport's undenoised beauty); the buffers then hold the first
  // surface's. It draws no random numbers: the radiance is the same bit for bit either way.
  bool glowSurfaceFeatures = true;
  bool operator==(const IntegratorSettings&) const = default;
};

// One sample of the radiance arriving along `cameraRay`, with the first hit's feature buffers.
PixelSample tracePath(const RenderScene& scene, const Ray& cameraRay, Sampler& sampler,
                      const IntegratorSettings& settings);

}  // namespace glow
