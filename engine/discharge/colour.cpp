#include "discharge/colour.h"

#include <algorithm>

namespace glow {

namespace {

// Wyman-Sloan-Shirley 2013's piecewise Gaussian: a different width below and above the mean.
double lobe(double wavelength, double mean, double sigmaBelow, double sigmaAbove) {
  const double t = (wavelength - mean) / (wavelength < mean ? sigmaBelow : sigmaAbove);
  return std::exp(-0.5 * t * t);
}

}  // namespace

Vec3 cieColourMatching(double l) {
  const double x = 1.056 * lobe(l, 599.8, 37.9, 31.0) + 0.362 * lobe(l, 442.0, 16.0, 26.7) -
                   0.065 * lobe(l, 501.1, 20.4, 26.2);
  const double y = 0.821 * lobe(l, 568.8, 46.9, 40.5) + 0.286 * lobe(l, 530.9, 16.3, 31.1);
  const double z = 1.217 * lobe(l, 437.0, 11.8, 36.0) + 0.681 * lobe(l, 459.0, 26.0, 13.8);
  return Vec3(x, y, z);
}

Vec3 lineSpectrumXyz(std::span<const EmissionLine> lines) {
  Vec3 xyz(0.0);
  for (const EmissionLine& line : lines) xyz += line.intensity * cieColourMatching(line.wavelength);
  return xyz;
}

Vec3 xyzToLinearSrgb(const Vec3& c) {
  return Vec3(3.2404542 * c.x - 1.5371385 * c.y - 0.4985314 * c.z,
              -0.9692660 * c.x + 1.8760108 * c.y + 0.0415560 * c.z,
              0.0556434 * c.x - 0.2040259 * c.y + 1.0572252 * c.z);
}

Vec3 linearSrgbToXyz(const Vec3& c) {
  return Vec3(0.4124564 * c.x + 0.3575761 * c.y + 0.1804375 * c.z,
              0.2126729 * c.x + 0.7151522 * c.y + 0.0721750 * c.z,
              0.0193339 * c.x + 0.1191920 * c.y + 0.9503041 * c.z);
}

Vec2 chromaticity(const Vec3& xyz) {
  const double sum = xyz.x + xyz.y + xyz.z;
  return sum > 0.0 ? Vec2(xyz.x / sum, xyz.y / sum) : Vec2(0.0);
}

Vec3 desaturateIntoGamut(const Vec3& rgb) {
  const double y = linearSrgbToXyz(rgb).y;  // luminance Y
  if (y <= 0.0) return Vec3(0.0);
  // rgb(t) = y + t (rgb - y); the largest t in [0, 1] with every component >= 0.
  double t = 1.0;
  for (int i = 0; i < 3; ++i)
    if (rgb[i] < 0.0) t = std::min(t, y / (y - rgb[i]));
  return Vec3(y) + t * (rgb - Vec3(y));
}

Vec3 lineSpectrumColour(std::span<const EmissionLine> lines) {
  const Vec3 rgb = desaturateIntoGamut(xyzToLinearSrgb(lineSpectrumXyz(lines)));
  const double peak = std::max({rgb.x, rgb.y, rgb.z});
  return peak > 0.0 ? rgb / peak : Vec3(0.0);
}

}  // namespace glow
