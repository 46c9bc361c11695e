// The camera (render/camera.h) and the Embree scene (render/embree_scene.h): rays where the
// settings say, hits where the geometry is, normals outward, occlusion, smooth shading normals
// that keep sharp edges.
#include <gtest/gtest.h>

#include "core/error.h"
#include "core/rng.h"
#include "render/camera.h"
#include "render/embree_scene.h"
#include "render/render_scene.h"
#include "scene/procedural_mesh.h"
#include "test_scenes.h"

namespace glow {
namespace {

TEST(Camera, PinholeCentreRayLooksAtTheTargetAndCornersSpanTheFieldOfView) {
  CameraSettings s;
  s.position = Vec3(1, 2, 3);
  s.target = Vec3(0, 0.5, 0);
  s.fov_deg = 60.0;
  const Camera camera = makeCamera(s, 200, 100);
  const Ray centre = generateRay(camera, Vec2(0.5), Vec2(0.5));
  EXPECT_NEAR(glm::length(centre.direction - glm::normalize(s.target - s.position)), 0.0, 1e-12);
  EXPECT_EQ(centre.origin, s.position);
  const Ray top = generateRay(camera, Vec2(0.5, 0.0), Vec2(0.5));
  EXPECT_NEAR(glm::degrees(std::acos(glm::dot(top.direction, centre.direction))), 30.0, 1e-9);
  // y = 0 is the top of the image: that ray points more along +up.
  EXPECT_GT(top.direction.y, centre.direction.y);
  const Ray right = generateRay(camera, Vec2(1.0, 0.5), Vec2(0.5));
  EXPECT_NEAR(std::tan(std::acos(glm::dot(right.direction, centre.direction))), 2.0 * std::tan(glm::radians(30.0)), 1e-9);
}

TEST(Camera, ThinLensRaysMeetOnThePlaneOfFocus) {
  CameraSettings s;
  s.projection = Projection::ThinLens;
  s.position = Vec3(0, 0, 5);
  s.target = Vec3(0, 0, 0);
  s.aperture_radius = 0.2;
  s.focus_distance = 0.0;  // the target's distance
  const Camera camera = makeCamera(s, 64, 64);
  const Vec2 film(0.3, 0.6);
  Vec3 focus(0.0);
  for (int i = 0; i < 16; ++i) {
    const Ray r = generateRay(camera, film, Vec2((i % 4 + 0.5) / 4, (i / 4 + 0.5) / 4));
    const double t = (0.0 - r.origin.z) / r.direction.z;  // the plane z = 0 is 5 away
    const Vec3 p = r.at(t);
    if (i == 0) focus = p;
    EXPECT_NEAR(glm::length(p - focus), 0.0, 1e-9);
    EXPECT_LE(glm::length(Vec2(r.origin.x, r.origin.y)), 0.2 + 1e-12);
  }
}

TEST(Camera, OrthographicRaysAreParallelAndCoverTheFilmHeight) {
  CameraSettings s;
  s.projection = Projection::Orthographic;
  s.position = Vec3(0, 0, 5);
  s.target = Vec3(0, 0, 0);
  s.ortho_height = 3.0;
  const Camera camera = makeCamera(s, 100, 50);
  const Ray a = generateRay(camera, Vec2(0.0, 0.0), Vec2(0.5)), b = generateRay(camera, Vec2(1.0, 1.0), Vec2(0.5));
  EXPECT_EQ(a.direction, b.direction);
  EXPECT_NEAR(a.origin.y - b.origin.y, 3.0, 1e-12);
  EXPECT_NEAR(b.origin.x - a.origin.x, 6.0, 1e-12);
}

TEST(Camera, DegenerateViewIsAnError) {
  CameraSettings s;
  s.target = s.position;
  EXPECT_THROW(makeCamera(s, 10, 10), GlowError);
  s.target = s.position + Vec3(0, -1, 0);  // looking straight down with up = +y: still a view
  EXPECT_NO_THROW(makeCamera(s, 10, 10));
}

TEST(EmbreeScene, HitsAreWhereTheGeometryIsWithOutwardNormals) {
  const TriangleMesh cube = buildProceduralMesh(CubeMesh{2.0, 1});
  const std::vector<TriangleMesh> meshes = {cube};
  const EmbreeScene scene(meshes);
  const Vec3 dirs[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (const Vec3& d : dirs) {
    const auto hit = scene.intersect(Ray{-5.0 * d + Vec3(0.1, 0.2, 0.3) * (Vec3(1.0) - glm::abs(d)), d, kInfinity});
    ASSERT_TRUE(hit.has_value());
    EXPECT_NEAR(hit->t, 4.0, 1e-5);
    EXPECT_NEAR(glm::dot(hit->geometricNormal, -d), 1.0, 1e-6);  // outward: facing the ray
    EXPECT_NEAR(glm::dot(hit->shadingNormal, -d), 1.0, 1e-6);    // flat face, sharp edges
    EXPECT_EQ(hit->mesh, 0u);
  }
  EXPECT_FALSE(scene.intersect(Ray{Vec3(0, 5, 0), Vec3(0, 1, 0), kInfinity}).has_value());
  EXPECT_TRUE(scene.occluded(Ray{Vec3(0, 5, 0), Vec3(0, -1, 0), 10.0}));
  EXPECT_FALSE(scene.occluded(Ray{Vec3(0, 5, 0), Vec3(0, -1, 0), 3.9}));
}

TEST(EmbreeScene, ShadingNormalsAreSmoothOnASphereAndWoundOutwardUnderMirroring) {
  Scene s;
  Transform mirrored;
  mirrored.scale = Vec3(-1, 1, 1);  // negative determinant: winding must be flipped
  s.meshes.push_back(testing::sceneMesh("ball", SphereMesh{1.0, 3}, DiffuseMaterial{}, mirrored));
  const auto meshes = worldMeshes(s, loadSceneGeometry(s));
  const EmbreeScene scene(meshes);
  Pcg32 rng(2);
  for (int i = 0; i < 200; ++i) {
    const Vec3 d = glm::normalize(Vec3(rng.nextSigned(), rng.nextSigned(), rng.nextSigned()));
    const auto hit = scene.intersect(Ray{-3.0 * d, d, kInfinity});
    ASSERT_TRUE(hit.has_value());
    const Vec3 radial = glm::normalize(hit->position);
    EXPECT_GT(glm::dot(hit->geometricNormal, radial), 0.95);
    // Interpolated corner normals follow the sphere much better than the faces do.
    EXPECT_GT(glm::dot(hit->shadingNormal, radial), 0.9995);
  }
}

}  // namespace
}  // namespace glow
