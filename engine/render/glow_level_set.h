#pragma once
// The glow's surface for the denoiser's feature buffers (MODEL.md section 4, supplement section
// 3): where a camera ray enters an active region before it reaches a surface, the normal buffer
// holds the normal of the level set r = R(s) there and the albedo buffer zero, so the denoiser
// sees the glow as an object with a crisp silhouette instead of smearing it into what lies behind.
#include <optional>

#include "render/glow_light.h"
#include "render/glow_line_sampler.h"

namespace glow {

struct GlowSurfaceHit {
  double t = 0.0;       // ray distance to the level set
  Vec3 normal{0.0};     // unit normal of the level set, facing out of the active region
};

// Sphere tracing of f(x) = min over strands of (r(x) - R(s(x))), the distance to the curve minus
// the active radius (Hart 1996). f is not a distance function (R varies along s), so each safe
// step is f / (1 + |R'(s)|), with R' taken where the ray passes the strand; a step goes further,
// up to 8 safe steps, where a Newton step on every strand's own f says its entry is further still
// (glow_level_set.cpp says where that provably steps over nothing, and what guards it elsewhere).
// Only strands the ray passes
// within 1.5 R of (by its closest approach to each segment) are traced, from where it first comes
// that close: a feature buffer, so a rare entry missed on a strongly bent segment only shows the
// surface behind for that sample.
// `crossings`: the camera ray's, up to its first surface (RayCrossings::find), shared with its
// line integral.
std::optional<GlowSurfaceHit> traceActiveRegion(const GlowLight& glow, const RayCrossings& crossings);

}  // namespace glow
