#pragma once
// The inverse of generateRay (camera.h) for the pinhole and orthographic cameras: where on the
// film [0,1]^2 a world point appears. The editor draws its overlays (strands, roots, the
// selection) with it, so they sit exactly on the rendered image.
#include <optional>

#include "render/camera.h"

namespace glow {

struct FilmPoint {
  Vec2 film;     // [0,1]^2 when on the image, (0,0) top-left
  double depth;  // distance along the view axis
};

inline std::optional<FilmPoint> projectToFilm(const Camera& camera, const Vec3& world) {
  struct Projector {
    const Vec3& p;
    std::optional<FilmPoint> operator()(const PerspectiveCamera& c) const {
      const Vec3 d = p - c.position;
      const double z = glm::dot(d, c.frame.z);
      if (z <= 1e-9) return std::nullopt;
      const Vec2 screen(glm::dot(d, c.frame.x) / (z * c.tanHalfFovY), glm::dot(d, c.frame.y) / (z * c.tanHalfFovY));
      // screenPoint: ((2 fx - 1) aspect, 1 - 2 fy).
      return FilmPoint{Vec2((screen.x / c.aspect + 1.0) * 0.5, (1.0 - screen.y) * 0.5), z};
    }
    std::optional<FilmPoint> operator()(const OrthographicCamera& c) const {
      const Vec3 d = p - c.position;
      const Vec2 screen(glm::dot(d, c.frame.x) / c.halfHeight, glm::dot(d, c.frame.y) / c.halfHeight);
      return FilmPoint{Vec2((screen.x / c.aspect + 1.0) * 0.5, (1.0 - screen.y) * 0.5), glm::dot(d, c.frame.z)};
    }
  };
  return std::visit(Projector{world}, camera);
}

}  // namespace glow
