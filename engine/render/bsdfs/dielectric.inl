// Dielectric BSDF (pbrt-v4 sections 9.5 and 9.7). Smooth: specular reflection with probability
// R = F(cos theta_o) and refraction with probability T = 1 - R. Rough: the generalized half
// vector wm = normalize(eta' wi + wo) of Walter et al. 2007 for both lobes,
//     reflection    f = D G F / |4 cos theta_i cos theta_o|
//     transmission  f = D G (1 - F) |wi.wm wo.wm| / |cos theta_i cos theta_o (wi.wm + wo.wm/eta')^2|
//                       / eta'^2
// with the lobe chosen by R / (R + T) and wm sampled from the visible normals of wo.
// Included by bsdf.cpp only.

namespace glow::bsdfs {

// Relative index crossed when going from wo to wi: 1 for reflection, eta entering, 1/eta leaving.
inline double relativeEta(const DielectricBsdf& b, const Vec3& wo, const Vec3& wi) {
  if (wo.z * wi.z > 0.0) return 1.0;
  return wo.z > 0.0 ? b.eta : 1.0 / b.eta;
}

// The generalized half vector, oriented to +z; empty when degenerate or when either direction
// sees the back of the microfacet (pbrt-v4 discards those configurations).
inline std::optional<Vec3> generalizedHalfVector(const Vec3& wo, const Vec3& wi, double etap) {
  if (wo.z == 0.0 || wi.z == 0.0) return std::nullopt;
  Vec3 wm = etap * wi + wo;
  if (glm::dot(wm, wm) == 0.0) return std::nullopt;
  wm = glm::normalize(wm);
  if (wm.z < 0.0) wm = -wm;
  if (glm::dot(wm, wi) * wi.z < 0.0 || glm::dot(wm, wo) * wo.z < 0.0) return std::nullopt;
  return wm;
}

// d wm / d wi for refraction (pbrt-v4 section 9.7.2).
inline double refractionJacobian(const Vec3& wo, const Vec3& wi, const Vec3& wm, double etap) {
  const double denom = sqr(glm::dot(wi, wm) + glm::dot(wo, wm) / etap);
  return std::abs(glm::dot(wi, wm)) / denom;
}

inline Rgb eval(const DielectricBsdf& b, const Vec3& wo, const Vec3& wi) {
  if (b.distribution.effectivelySmooth()) return Rgb(0.0);
  const double etap = relativeEta(b, wo, wi);
  const auto wm = generalizedHalfVector(wo, wi, etap);
  if (!wm) return Rgb(0.0);
  const TrowbridgeReitz& d = b.distribution;
  const double F = frDielectric(glm::dot(wo, *wm), b.eta);
  if (etap == 1.0) return Rgb(d.D(*wm) * d.G(wo, wi) * F / std::abs(4.0 * wi.z * wo.z));
  const double denom = sqr(glm::dot(wi, *wm) + glm::dot(wo, *wm) / etap) * wi.z * wo.z;
  const double ft = d.D(*wm) * (1.0 - F) * d.G(wo, wi) *
                    std::abs(glm::dot(wi, *wm) * glm::dot(wo, *wm) / denom) / sqr(etap);
  return ft * b.tint;
}

inline double pdf(const DielectricBsdf& b, const Vec3& wo, const Vec3& wi) {
  if (b.distribution.effectivelySmooth()) return 0.0;
  const double etap = relativeEta(b, wo, wi);
  const auto wm = generalizedHalfVector(wo, wi, etap);
  if (!wm) return 0.0;
  const double R = frDielectric(glm::dot(wo, *wm), b.eta);
  const double visible = b.distribution.visibleNormalPdf(wo, *wm);
  if (etap == 1.0) return visible / (4.0 * std::abs(glm::dot(wo, *wm))) * R;
  return visible * refractionJacobian(wo, wi, *wm, etap) * (1.0 - R);
}

inline std::optional<BsdfSample> sampleSmooth(const DielectricBsdf& b, const Vec3& wo, double uc) {
  const double R = frDielectric(wo.z, b.eta), T = 1.0 - R;
  if (uc < R / (R + T)) {
    const Vec3 wi(-wo.x, -wo.y, wo.z);
    return BsdfSample{wi, Rgb(R / std::abs(wi.z)), R / (R + T), true};
  }
  const auto refr = refract(wo, Vec3(0, 0, 1), b.eta);
  if (!refr || refr->wt.z == 0.0) return std::nullopt;
  const Rgb ft = T / std::abs(refr->wt.z) / sqr(refr->etap) * b.tint;
  return BsdfSample{refr->wt, ft, T / (R + T), true};
}

inline std::optional<BsdfSample> sample(const DielectricBsdf& b, const Vec3& wo, double uc, const Vec2& u) {
  if (wo.z == 0.0) return std::nullopt;
  if (b.distribution.effectivelySmooth()) return sampleSmooth(b, wo, uc);
  const TrowbridgeReitz& d = b.distribution;
  const Vec3 wm = d.sampleVisibleNormal(wo, u);
  const double R = frDielectric(glm::dot(wo, wm), b.eta), T = 1.0 - R;
  const double visible = d.visibleNormalPdf(wo, wm);
  BsdfSample s;
  if (uc < R / (R + T)) {
    s.wi = reflect(wo, wm);
    if (wo.z * s.wi.z <= 0.0) return std::nullopt;
    s.pdf = visible / (4.0 * std::abs(glm::dot(wo, wm))) * R / (R + T);
    s.f = Rgb(d.D(wm) * d.G(wo, s.wi) * R / std::abs(4.0 * s.wi.z * wo.z));
  } else {
    const auto refr = refract(wo, wm, b.eta);
    if (!refr) return std::nullopt;
    s.wi = refr->wt;
    if (wo.z * s.wi.z >= 0.0 || s.wi.z == 0.0) return std::nullopt;
    const double etap = refr->etap;
    const double denom = sqr(glm::dot(s.wi, wm) + glm::dot(wo, wm) / etap);
    s.pdf = visible * std::abs(glm::dot(s.wi, wm)) / denom * T / (R + T);
    s.f = T * d.D(wm) * d.G(wo, s.wi) *
          std::abs(glm::dot(s.wi, wm) * glm::dot(wo, wm) / (s.wi.z * wo.z * denom)) / sqr(etap) * b.tint;
  }
  if (!(s.pdf > 0.0)) return std::nullopt;
  return s;
}

inline bool specular(const DielectricBsdf& b) { return b.distribution.effectivelySmooth(); }
inline Rgb albedo(const DielectricBsdf& b) { return b.tint; }

}  // namespace glow::bsdfs
