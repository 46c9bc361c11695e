#pragma once
// BSDFs: what the preset's materials (scene/material.h) become in the renderer. One plain value
// type per kind, one std::variant for the concept, and free functions that dispatch with
// std::visit (lajolla's layout; the kinds live in bsdfs/<kind>.inl). No inheritance.
//
// Conventions (pbrt-v4 section 9.1): directions are unit vectors in the local shading frame,
// z = shading normal, both pointing away from the surface; wo towards the viewer (the path's
// previous vertex), wi towards the light. f excludes the cosine |wi.z|. The normal is the outward
// one of the mesh: for a dielectric, wo.z > 0 means wo lies outside the object. Light transport
// is radiance (camera paths), so refraction scales f by 1/eta^2 (pbrt-v4 section 9.5.2).
#include <optional>
#include <variant>

#include "render/microfacet.h"
#include "render/rgb.h"
#include "scene/material.h"

namespace glow {

// Lambertian reflection f = albedo / pi (pbrt-v4 section 9.2), on either side of the surface.
struct DiffuseBsdf {
  Rgb albedo{0.8};
};

// Rough or smooth conductor: a GGX microfacet BRDF with complex Fresnel (pbrt-v4 section 9.4).
struct ConductorBsdf {
  Rgb eta{1.0};
  Rgb k{0.0};
  TrowbridgeReitz distribution;
};

// Smooth or rough dielectric with reflection and refraction (pbrt-v4 sections 9.5 and 9.7);
// eta = index inside / index outside. The tint scales every transmission.
struct DielectricBsdf {
  double eta = 1.5;
  TrowbridgeReitz distribution;
  Rgb tint{1.0};
};

using Bsdf = std::variant<DiffuseBsdf, ConductorBsdf, DielectricBsdf>;

struct BsdfSample {
  Vec3 wi{0.0};
  Rgb f{0.0};
  // Density of wi with respect to solid angle; for a specular (delta) lobe, the discrete
  // probability of the lobe, with f holding the delta's weight divided by |cos theta_i|.
  double pdf = 0.0;
  bool specular = false;
};

// Throws GlowError for a metal name not in the metal table.
Bsdf makeBsdf(const Material& material);

Rgb evalBsdf(const Bsdf& bsdf, const Vec3& wo, const Vec3& wi);
double pdfBsdf(const Bsdf& bsdf, const Vec3& wo, const Vec3& wi);
// uc picks the lobe (reflection or transmission), u the direction within it.
std::optional<BsdfSample> sampleBsdf(const Bsdf& bsdf, const Vec3& wo, double uc, const Vec2& u);

// True when every lobe is a delta: light sampling cannot help, and the albedo AOV should look
// through (pbrt-v4's IsSpecular).
bool isSpecular(const Bsdf& bsdf);

// The colour the denoiser's albedo buffer holds for this surface (what OIDN documents: the
// diffuse colour, the normal-incidence Fresnel of a metal, the transmission tint of glass).
Rgb bsdfAlbedo(const Bsdf& bsdf);

}  // namespace glow
