// Projecting a point on a camera ray lands on the film point the ray was generated from.
#include "render/film_projection.h"

#include <gtest/gtest.h>

namespace glow {
namespace {

TEST(FilmProjection, InvertsGenerateRayForPinholeAndOrthographic) {
  for (Projection projection : {Projection::Pinhole, Projection::Orthographic}) {
    CameraSettings s;
    s.projection = projection;
    s.position = {1, 2, 3};
    s.target = {-1, 0.5, -2};
    const Camera camera = makeCamera(s, 320, 180);
    for (const Vec2 film : {Vec2(0.1, 0.2), Vec2(0.5, 0.5), Vec2(0.93, 0.71)}) {
      const Ray ray = generateRay(camera, film, Vec2(0.5));
      const auto p = projectToFilm(camera, ray.at(4.0));
      ASSERT_TRUE(p.has_value());
      EXPECT_NEAR(p->film.x, film.x, 1e-12);
      EXPECT_NEAR(p->film.y, film.y, 1e-12);
    }
  }
}

}  // namespace
}  // namespace glow
