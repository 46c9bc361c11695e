#pragma once
// Fresnel reflectance and the law of refraction (pbrt-v4 sections 9.3.2-9.3.6). Local-frame
// directions; eta is the relative index of refraction (transmitted side over incident side for
// a direction on the side the normal points to).
#include <algorithm>
#include <cmath>
#include <complex>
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

// Fresnel reflectance of a conductor with complex index eta + i k (pbrt-v4 section 9.3.6, the
// dielectric formula evaluated in complex arithmetic).
inline double frComplex(double cosThetaI, double eta, double k) {
  using C = std::complex<double>;
  const C etaC(eta, k);
  cosThetaI = std::clamp(cosThetaI, 0.0, 1.0);
  const double sin2ThetaI = 1.0 - cosThetaI * cosThetaI;
  const C sin2ThetaT = sin2ThetaI / (etaC * etaC);
  const C cosThetaT = std::sqrt(1.0 - sin2ThetaT);
  const C rParallel = (etaC * cosThetaI - cosThetaT) / (etaC * cosThetaI + cosThetaT);
  const C rPerpendicular = (cosThetaI - etaC * cosThetaT) / (cosThetaI + etaC * cosThetaT);
  return 0.5 * (std::norm(rParallel) + std::norm(rPerpendicular));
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
