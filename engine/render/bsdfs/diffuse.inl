// Lambertian BSDF (pbrt-v4 section 9.2): f = R / pi, cosine-weighted hemisphere sampling on the
// side of wo, so the surface is two-sided. Included by bsdf.cpp only.

namespace glow::bsdfs {

inline bool sameHemisphere(const Vec3& a, const Vec3& b) { return a.z * b.z > 0.0; }

inline Rgb eval(const DiffuseBsdf& b, const Vec3& wo, const Vec3& wi) {
  return sameHemisphere(wo, wi) ? b.albedo * kInvPi : Rgb(0.0);
}

inline double pdf(const DiffuseBsdf&, const Vec3& wo, const Vec3& wi) {
  return sameHemisphere(wo, wi) ? cosineHemispherePdf(std::abs(wi.z)) : 0.0;
}

inline std::optional<BsdfSample> sample(const DiffuseBsdf& b, const Vec3& wo, double, const Vec2& u) {
  Vec3 wi = sampleCosineHemisphere(u);
  if (wo.z < 0.0) wi.z = -wi.z;
  const double p = cosineHemispherePdf(std::abs(wi.z));
  if (p == 0.0) return std::nullopt;
  return BsdfSample{wi, b.albedo * kInvPi, p, false};
}

inline bool specular(const DiffuseBsdf&) { return false; }
inline Rgb albedo(const DiffuseBsdf& b) { return b.albedo; }

}  // namespace glow::bsdfs
