#pragma once
// Perceptual colour map for scalar fields (the sharpness heat map of the supplement's Fig. 1).
#include "core/math.h"

namespace glow {

// Matplotlib's viridis (van der Walt and Smith 2015), sampled at 9 evenly spaced points of its
// published 256-entry table and interpolated linearly; t is clamped to [0, 1]. sRGB-encoded.
Vec3 viridis(double t);

}  // namespace glow
