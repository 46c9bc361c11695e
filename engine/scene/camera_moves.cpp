#include "scene/camera_moves.h"

#include <algorithm>

namespace glow {

namespace {

Vec3 worldUp(const CameraSettings& c) {
  const double len = glm::length(c.up);
  return len > 0.0 ? c.up / len : Vec3(0, 1, 0);
}

Vec3 rotateAbout(const Vec3& v, const Vec3& axis, double angle) {
  return Vec3(glm::rotate(Mat4(1.0), angle, axis) * Vec4(v, 0.0));
}

}  // namespace

CameraSettings orbitCamera(CameraSettings c, double yaw, double pitch) {
  const Vec3 up = worldUp(c);
  Vec3 offset = c.position - c.target;
  offset = rotateAbout(offset, up, yaw);
  const double distance = glm::length(offset);
  // Elevation of the view above the horizon; keep it within (-89, 89) degrees.
  const double elevation = std::asin(std::clamp(glm::dot(offset, up) / distance, -1.0, 1.0));
  const double limit = glm::radians(89.0);
  const double newElevation = std::clamp(elevation + pitch, -limit, limit);
  const Vec3 right = glm::normalize(glm::cross(up, offset));
  offset = rotateAbout(offset, right, -(newElevation - elevation));
  c.position = c.target + offset;
  return c;
}

CameraSettings panCamera(CameraSettings c, double dx, double dy) {
  const Vec3 forward = c.target - c.position;
  const double distance = glm::length(forward);
  const Vec3 right = glm::normalize(glm::cross(forward, worldUp(c)));
  const Vec3 up = glm::cross(right, forward / distance);
  const double scale = c.projection == Projection::Orthographic ? c.ortho_height : distance;
  const Vec3 move = scale * (dx * right + dy * up);
  c.position += move;
  c.target += move;
  return c;
}

CameraSettings dollyCamera(CameraSettings c, double factor) {
  factor = std::clamp(factor, 1e-3, 1e3);
  if (c.projection == Projection::Orthographic) {
    c.ortho_height = std::clamp(c.ortho_height * factor, 1e-6, 1e6);
    return c;
  }
  const Vec3 offset = c.position - c.target;
  const double distance = std::clamp(glm::length(offset) * factor, 1e-4, 1e6);
  c.position = c.target + glm::normalize(offset) * distance;
  return c;
}

CameraSettings frameBounds(CameraSettings c, const Vec3& lo, const Vec3& hi) {
  const Vec3 centre = 0.5 * (lo + hi);
  const double radius = std::max(0.5 * glm::length(hi - lo), 1e-3);
  const Vec3 direction = glm::normalize(c.position - c.target);
  const double halfFov = glm::radians(c.fov_deg) * 0.5;
  const double distance = radius / std::sin(halfFov);
  c.target = centre;
  c.position = centre + direction * distance;
  if (c.projection == Projection::Orthographic) c.ortho_height = 2.0 * radius;
  return c;
}

}  // namespace glow
