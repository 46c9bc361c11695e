#pragma once
// From emission lines to a displayable colour (MODEL.md section 2, "Gases"): CIE 1931 2-degree
// colour matching functions, XYZ <-> linear sRGB (D65), and the gamut mapping a line spectrum
// needs (most pure line colours lie outside sRGB).
#include <span>

#include "core/math.h"

namespace glow {

struct EmissionLine {
  double wavelength = 0.0;  // [nm], in air
  double intensity = 0.0;   // relative, as NIST ASD lists it for the gas
};

// CIE 1931 2-degree observer (x-bar, y-bar, z-bar) at `wavelength` [nm], from the multi-lobe
// piecewise-Gaussian fit of Wyman, Sloan and Shirley, "Simple Analytic Approximations to the CIE
// XYZ Color Matching Functions", JCGT 2(2), 2013, equation 2.
Vec3 cieColourMatching(double wavelength);

// Tristimulus XYZ of a sum of lines: sum_i intensity_i * cmf(wavelength_i).
Vec3 lineSpectrumXyz(std::span<const EmissionLine> lines);

// IEC 61966-2-1 matrices (D65 white), linear sRGB.
Vec3 xyzToLinearSrgb(const Vec3& xyz);
Vec3 linearSrgbToXyz(const Vec3& rgb);

// CIE xy chromaticity of an XYZ tristimulus.
Vec2 chromaticity(const Vec3& xyz);

// Moves an out-of-gamut linear sRGB colour toward the grey of the same luminance until no
// component is negative. Mixing with grey moves the chromaticity along the straight line to the
// D65 white point, so hue (dominant wavelength) and luminance are kept; only saturation is lost.
Vec3 desaturateIntoGamut(const Vec3& rgb);

// The colour of a gas: lines -> XYZ -> linear sRGB -> into gamut -> max component 1.
// Normalising the maximum (not the luminance) keeps every gas colour displayable as is; the
// brightness of the glow is the physics' c_x alpha Gamma, not the colour's.
Vec3 lineSpectrumColour(std::span<const EmissionLine> lines);

}  // namespace glow
