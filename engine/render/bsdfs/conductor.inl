// Conductor BRDF (pbrt-v4 section 9.4): a mirror with complex Fresnel when smooth, else the
// Torrance-Sparrow microfacet model
//     f(wo, wi) = D(wm) F(wo . wm) G(wo, wi) / (4 cos theta_o cos theta_i)
// sampled with visible normals, pdf = D_wo(wm) / (4 |wo . wm|).
// Two-sided: a wo below the shading plane is mirrored to the upper side. Included by bsdf.cpp.

namespace glow::bsdfs {

// Mirrors (wo, wi) so wo is in the upper hemisphere; reflection-only BSDFs are symmetric.
inline void toUpperHemisphere(Vec3& wo, Vec3& wi) {
  if (wo.z < 0.0) {
    wo.z = -wo.z;
    wi.z = -wi.z;
  }
}

inline Rgb eval(const ConductorBsdf& b, Vec3 wo, Vec3 wi) {
  if (b.distribution.effectivelySmooth()) return Rgb(0.0);
  toUpperHemisphere(wo, wi);
  if (wi.z <= 0.0 || wo.z <= 0.0) return Rgb(0.0);
  Vec3 wm = wi + wo;
  if (glm::dot(wm, wm) == 0.0) return Rgb(0.0);
  wm = glm::normalize(wm);
  const Rgb F = frComplex(std::abs(glm::dot(wo, wm)), b.eta, b.k);
  return b.distribution.D(wm) * F * b.distribution.G(wo, wi) / (4.0 * wi.z * wo.z);
}

inline double pdf(const ConductorBsdf& b, Vec3 wo, Vec3 wi) {
  if (b.distribution.effectivelySmooth()) return 0.0;
  toUpperHemisphere(wo, wi);
  if (wi.z <= 0.0 || wo.z <= 0.0) return 0.0;
  Vec3 wm = wi + wo;
  if (glm::dot(wm, wm) == 0.0) return 0.0;
  wm = glm::normalize(wm);
  return b.distribution.visibleNormalPdf(wo, wm) / (4.0 * std::abs(glm::dot(wo, wm)));
}

inline std::optional<BsdfSample> sample(const ConductorBsdf& b, Vec3 wo, double, const Vec2& u) {
  const bool flipped = wo.z < 0.0;
  if (flipped) wo.z = -wo.z;
  BsdfSample s;
  if (b.distribution.effectivelySmooth()) {
    s.wi = Vec3(-wo.x, -wo.y, wo.z);
    s.f = frComplex(wo.z, b.eta, b.k) / std::max(wo.z, 1e-12);
    s.pdf = 1.0;
    s.specular = true;
  } else {
    if (wo.z == 0.0) return std::nullopt;
    const Vec3 wm = b.distribution.sampleVisibleNormal(wo, u);
    s.wi = reflect(wo, wm);
    if (s.wi.z <= 0.0) return std::nullopt;
    s.pdf = b.distribution.visibleNormalPdf(wo, wm) / (4.0 * std::abs(glm::dot(wo, wm)));
    const Rgb F = frComplex(std::abs(glm::dot(wo, wm)), b.eta, b.k);
    s.f = b.distribution.D(wm) * F * b.distribution.G(wo, s.wi) / (4.0 * s.wi.z * wo.z);
    if (!(s.pdf > 0.0)) return std::nullopt;
  }
  if (flipped) s.wi.z = -s.wi.z;
  return s;
}

inline bool specular(const ConductorBsdf& b) { return b.distribution.effectivelySmooth(); }
inline Rgb albedo(const ConductorBsdf& b) { return frComplex(1.0, b.eta, b.k); }

}  // namespace glow::bsdfs
