#pragma once
// The cubic Bezier of one strand (MODEL.md section 1, step 4):
//   P0 = x_v, P1 = x_v + L/3 n, P2 = x_v + 2L/3 n, P3 = x_v + L n,
// then jitter of L, of P1 and P2 (control) and of P3 (end). P0 is never moved: the strand starts
// exactly on the root vertex.
#include <cstdint>

#include "strands/bezier.h"
#include "strands/strand_settings.h"

namespace glow {

// `strandIndex` keys this strand's random numbers. The same draws are made whatever the jitter
// amplitudes, so a jitter slider scales the offsets smoothly instead of reshuffling them.
CubicBezier buildStrandCurve(const Vec3& root, const Vec3& normal, const StrandSettings& settings,
                             uint64_t strandIndex);

}  // namespace glow
