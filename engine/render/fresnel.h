#pragma once
// Fresnel reflectance and the law of refraction (pbrt-v4 sections 9.3.2-9.3.6). Local-frame
// directions; eta is the relative index of refraction (transmitted side over incident side for
// a direction on the side the normal points to).
#include <algorithm>
#include <cmath>
#include <optional>

#include "render/rgb.h"

namespace glow {

inline Vec3 reflect(const Vec3& wo, const Vec3& n) { return -wo + 2.0 * glm::dot(wo, n) * n; }

// Unpolarised Fresnel reflectance of a dielectric interface (pbrt-v4 section 9.3.5). cosThetaI < 0
// means the incident direction is on the far side of the normal: the interface is seen from the
// other medium, so eta inverts. Total internal reflection gives 1.
inline double frDielectric(double cosThetaI, double eta) {
  cosThetaI = std::clamp(cosThetaI, -1.0, 1.0);
  if (cosThetaI < 0.0) {
    eta = 1.0 / eta;
    cosThetaI = -cosThetaI;
  }
  const double sin2ThetaI = 1.0 - cosThetaI * cosThetaI;
  const double sin2ThetaT = sin2ThetaI / (eta * eta);
  if (sin2ThetaT >= 1.0) return 1.0;
  const double cosThetaT = std::sqrt(std::max(0.0, 1.0 - sin2ThetaT));
  const double rParallel = (eta * cosThetaI - cosThetaT) / (eta * cosThetaI + cosThetaT);
  const double rPerpendicular = (cosThetaI - eta * cosThetaT) / (cosThetaI + eta * cosThetaT);
  return 0.5 * (rParallel * rParallel + rPerpendicular * rPerpendicular);
}

// Fresnel reflectance of a conductor with complex index eta + i k: the dielectric formula in
// complex arithmetic (pbrt-v4 section 9.3.6), expanded into real arithmetic as in pbrt-v3's
// FrConductor (section 8.2.1) because libgcc's Annex G complex division is slow on a hot path.
inline double frComplex(double cosThetaI, double eta, double k) {
  cosThetaI = std::clamp(cosThetaI, 0.0, 1.0);
  const double cos2 = cosThetaI * cosThetaI, sin2 = 1.0 - cos2;
  const double eta2 = eta * eta, k2 = k * k;
  const double t0 = eta2 - k2 - sin2;
  const double a2PlusB2 = std::sqrt(std::max(0.0, t0 * t0 + 4.0 * eta2 * k2));
  const double t1 = a2PlusB2 + cos2;
  const double a = std::sqrt(std::max(0.0, 0.5 * (a2PlusB2 + t0)));
  const double t2 = 2.0 * cosThetaI * a;
  const double rs = (t1 - t2) / (t1 + t2);
  const double t3 = cos2 * a2PlusB2 + sin2 * sin2;
  const double t4 = t2 * sin2;
  const double rp = rs * (t3 - t4) / (t3 + t4);
  return 0.5 * (rp + rs);
}

inline Rgb frComplex(double cosThetaI, const Rgb& eta, const Rgb& k) {
  return Rgb(frComplex(cosThetaI, eta.x, k.x), frComplex(cosThetaI, eta.y, k.y),
             frComplex(cosThetaI, eta.z, k.z));
}

struct Refraction {
  Vec3 wt;
  double etap;  // the relative index actually crossed (eta or 1/eta)
};

// Snell's law (pbrt-v4 section 9.3.2): wi refracted through a surface with normal n; empty on
// total internal reflection. Handles wi on either side of n.
inline std::optional<Refraction> refract(const Vec3& wi, Vec3 n, double eta) {
  double cosThetaI = glm::dot(n, wi);
  if (cosThetaI < 0.0) {
    eta = 1.0 / eta;
    cosThetaI = -cosThetaI;
    n = -n;
  }
  const double sin2ThetaI = std::max(0.0, 1.0 - cosThetaI * cosThetaI);
  const double sin2ThetaT = sin2ThetaI / (eta * eta);
  if (sin2ThetaT >= 1.0) return std::nullopt;
  const double cosThetaT = std::sqrt(1.0 - sin2ThetaT);
  return Refraction{-wi / eta + (cosThetaI / eta - cosThetaT) * n, eta};
}

}  // namespace glow
