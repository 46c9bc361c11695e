#include "render/bsdf.h"

#include <cmath>

#include "render/fresnel.h"
#include "render/metals.h"
#include "render/sampling.h"

#include "render/bsdfs/diffuse.inl"
#include "render/bsdfs/conductor.inl"
#include "render/bsdfs/dielectric.inl"

namespace glow {

namespace {

struct MaterialToBsdf {
  Bsdf operator()(const DiffuseMaterial& m) const { return DiffuseBsdf{m.albedo}; }
  Bsdf operator()(const ConductorMaterial& m) const {
    const MetalIor ior = metalIor(m);
    return ConductorBsdf{ior.eta, ior.k, TrowbridgeReitz{alphaFromRoughness(m.roughness)}};
  }
  Bsdf operator()(const DielectricMaterial& m) const {
    return DielectricBsdf{m.ior, TrowbridgeReitz{alphaFromRoughness(m.roughness)}, m.tint};
  }
};

}  // namespace

Bsdf makeBsdf(const Material& material) { return std::visit(MaterialToBsdf{}, material); }

Rgb evalBsdf(const Bsdf& bsdf, const Vec3& wo, const Vec3& wi) {
  return std::visit([&](const auto& b) { return bsdfs::eval(b, wo, wi); }, bsdf);
}

double pdfBsdf(const Bsdf& bsdf, const Vec3& wo, const Vec3& wi) {
  return std::visit([&](const auto& b) { return bsdfs::pdf(b, wo, wi); }, bsdf);
}

std::optional<BsdfSample> sampleBsdf(const Bsdf& bsdf, const Vec3& wo, double uc, const Vec2& u) {
  return std::visit([&](const auto& b) { return bsdfs::sample(b, wo, uc, u); }, bsdf);
}

bool isSpecular(const Bsdf& bsdf) {
  return std::visit([](const auto& b) { return bsdfs::specular(b); }, bsdf);
}

Rgb bsdfAlbedo(const Bsdf& bsdf) {
  return std::visit([](const auto& b) { return bsdfs::albedo(b); }, bsdf);
}

}  // namespace glow
