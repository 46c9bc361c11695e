#pragma once
// Linear-sRGB (Rec. 709 primaries) radiometric colour: the renderer's spectrum. Three channels
// are what the preset's colours, the gases' emission colours and the EXR speak; the measured metal
// spectra are reduced to RGB once, in metals.cpp.
#include <algorithm>

#include "core/math.h"

namespace glow {

using Rgb = Vec3;

// Relative luminance Y of linear Rec. 709 (ITU-R BT.709, the Y row of the RGB->XYZ matrix).
inline double luminance(const Rgb& c) { return 0.2126 * c.x + 0.7152 * c.y + 0.0722 * c.z; }

inline double maxComponent(const Rgb& c) { return std::max({c.x, c.y, c.z}); }

inline bool isBlack(const Rgb& c) { return c.x == 0.0 && c.y == 0.0 && c.z == 0.0; }

}  // namespace glow
