// Viewport camera moves keep the geometry a user expects.
#include "scene/camera_moves.h"

#include <gtest/gtest.h>

namespace glow {
namespace {

CameraSettings camera() {
  CameraSettings c;
  c.position = {0, 1, 5};
  c.target = {0, 1, 0};
  return c;
}

TEST(CameraMoves, OrbitKeepsTheDistanceAndTheTarget) {
  const CameraSettings c = orbitCamera(camera(), 0.7, 0.3);
  EXPECT_NEAR(glm::length(c.position - c.target), 5.0, 1e-12);
  EXPECT_EQ(c.target, camera().target);
  // A quarter turn of yaw about +y takes +z to +x.
  const CameraSettings q = orbitCamera(camera(), kPi / 2, 0.0);
  EXPECT_NEAR(q.position.x, 5.0, 1e-12);
  EXPECT_NEAR(q.position.z, 0.0, 1e-12);
}

TEST(CameraMoves, OrbitPitchStopsShortOfThePole) {
  const CameraSettings c = orbitCamera(camera(), 0.0, 10.0);
  const double elevation = std::asin((c.position.y - c.target.y) / 5.0);
  EXPECT_NEAR(elevation, glm::radians(89.0), 1e-9);
}

TEST(CameraMoves, PanMovesPositionAndTargetTogetherInTheViewPlane) {
  const CameraSettings c = panCamera(camera(), 0.1, 0.0);
  EXPECT_NEAR(c.position.x - camera().position.x, 0.5, 1e-12);  // 0.1 of the distance 5, to the right
  EXPECT_EQ(c.position - c.target, camera().position - camera().target);
}

TEST(CameraMoves, DollyScalesTheDistance) {
  const CameraSettings c = dollyCamera(camera(), 0.5);
  EXPECT_NEAR(glm::length(c.position - c.target), 2.5, 1e-12);
}

TEST(CameraMoves, FrameBoundsFitsTheBoundingSphereInTheFieldOfView) {
  const CameraSettings c = frameBounds(camera(), Vec3(-1, -1, -1), Vec3(1, 1, 1));
  EXPECT_EQ(c.target, Vec3(0.0));
  const double distance = glm::length(c.position - c.target);
  EXPECT_NEAR(std::sin(glm::radians(c.fov_deg) / 2) * distance, std::sqrt(3.0), 1e-12);
}

}  // namespace
}  // namespace glow
