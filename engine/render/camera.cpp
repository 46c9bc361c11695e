#include "render/camera.h"

#include "core/error.h"
#include "render/sampling.h"

namespace glow {

namespace {

// Right-handed view frame: z towards the target, y as close to `up` as z allows.
Frame lookAt(const Vec3& position, const Vec3& target, const Vec3& up) {
  const Vec3 forward = target - position;
  const double len = glm::length(forward);
  if (!(len > 0.0)) throw GlowError("camera: position and target coincide, the view is undefined");
  Frame f;
  f.z = forward / len;
  Vec3 right = glm::cross(f.z, up);
  if (glm::length(right) < 1e-9) {
    // `up` is parallel to the view direction: any perpendicular up gives a valid, rolled view.
    right = glm::cross(f.z, std::abs(f.z.y) < 0.9 ? Vec3(0, 1, 0) : Vec3(1, 0, 0));
  }
  f.x = glm::normalize(right);
  f.y = glm::cross(f.x, f.z);
  return f;
}

// Film point in [0,1)^2 (y down) to the screen window [-aspect, aspect] x [-1, 1] (y up).
Vec2 screenPoint(const Vec2& film, double aspect) {
  return Vec2((2.0 * film.x - 1.0) * aspect, 1.0 - 2.0 * film.y);
}

}  // namespace

Camera makeCamera(const CameraSettings& s, int filmWidth, int filmHeight) {
  const Frame frame = lookAt(s.position, s.target, s.up);
  const double aspect = static_cast<double>(filmWidth) / static_cast<double>(filmHeight);
  if (s.projection == Projection::Orthographic)
    return OrthographicCamera{s.position, frame, 0.5 * s.ortho_height, aspect};
  PerspectiveCamera c;
  c.position = s.position;
  c.frame = frame;
  c.tanHalfFovY = std::tan(0.5 * glm::radians(s.fov_deg));
  c.aspect = aspect;
  if (s.projection == Projection::ThinLens) {
    c.lensRadius = s.aperture_radius;
    c.focusDistance = s.focus_distance > 0.0 ? s.focus_distance : glm::length(s.target - s.position);
  }
  return c;
}

namespace {

struct RayGenerator {
  const Vec2& film;
  const Vec2& lens;

  // Pinhole: the ray through the film point on the plane z = 1. Thin lens (pbrt-v4 section
  // 5.2.3): the ray from a point on the lens through the point where the pinhole ray meets the
  // plane of focus, so that plane is sharp and everything else blurs with the aperture.
  Ray operator()(const PerspectiveCamera& c) const {
    const Vec2 p = screenPoint(film, c.aspect) * c.tanHalfFovY;
    Vec3 dir = glm::normalize(Vec3(p.x, p.y, 1.0));
    Vec3 origin(0.0);
    if (c.lensRadius > 0.0) {
      const Vec2 l = c.lensRadius * sampleUniformDiskConcentric(lens);
      const Vec3 focus = (c.focusDistance / dir.z) * dir;
      origin = Vec3(l.x, l.y, 0.0);
      dir = glm::normalize(focus - origin);
    }
    return Ray{c.position + c.frame.toWorld(origin), c.frame.toWorld(dir), kInfinity};
  }

  // Orthographic (pbrt-v4 section 5.2.1): parallel rays from the film plane through the camera.
  Ray operator()(const OrthographicCamera& c) const {
    const Vec2 p = screenPoint(film, c.aspect) * c.halfHeight;
    return Ray{c.position + c.frame.toWorld(Vec3(p.x, p.y, 0.0)), c.frame.z, kInfinity};
  }
};

}  // namespace

Ray generateRay(const Camera& camera, const Vec2& film, const Vec2& lens) {
  return std::visit(RayGenerator{film, lens}, camera);
}

}  // namespace glow
