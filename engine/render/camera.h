#pragma once
// Cameras from the preset's CameraSettings (pbrt-v4 chapter 5): a perspective camera, pinhole or
// thin lens, and an orthographic one. One value type per kind, one std::variant for the concept.
//
// Film coordinates are (x, y) in [0,1)^2 from the top-left corner of the image, so pixel (i, j)
// covers [i/W, (i+1)/W) x [j/H, (j+1)/H). Exposure is not applied here: the film holds scene
// radiance and the image writers scale by exposureScale(), so an exposure change needs no
// re-render.
#include <variant>

#include "render/frame.h"
#include "render/ray.h"
#include "scene/camera_settings.h"

namespace glow {

struct PerspectiveCamera {
  Vec3 position{0.0};
  Frame frame;               // z forward, x right, y up (world space)
  double tanHalfFovY = 0.0;  // film half-height at distance 1
  double aspect = 1.0;       // width / height
  double lensRadius = 0.0;   // 0: pinhole
  double focusDistance = 1.0;
};

struct OrthographicCamera {
  Vec3 position{0.0};
  Frame frame;
  double halfHeight = 1.0;
  double aspect = 1.0;
};

using Camera = std::variant<PerspectiveCamera, OrthographicCamera>;

// Throws GlowError when the settings do not define a view (position on the target).
Camera makeCamera(const CameraSettings& settings, int filmWidth, int filmHeight);

// A primary ray through film point `film`, lens sample `lens` in [0,1)^2 (thin lens only).
Ray generateRay(const Camera& camera, const Vec2& film, const Vec2& lens);

// 2^exposure_ev: the scale from scene radiance to image values.
inline double exposureScale(const CameraSettings& settings) { return std::exp2(settings.exposure_ev); }

}  // namespace glow
