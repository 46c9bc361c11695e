#include "pipeline/sharpness_view.h"

#include <algorithm>

#include <tbb/parallel_for.h>

#include "core/colormap.h"
#include "render/camera.h"

namespace glow {

namespace {

// Barycentric weights of p in triangle (a, b, c), by areas in the triangle's plane.
Vec3 barycentric(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 n = glm::cross(b - a, c - a);
  const double area = glm::dot(n, n);
  if (area <= 0.0) return Vec3(1.0 / 3.0);
  const double wa = glm::dot(glm::cross(c - b, p - b), n) / area;
  const double wb = glm::dot(glm::cross(a - c, p - c), n) / area;
  return Vec3(wa, wb, 1.0 - wa - wb);
}

}  // namespace

std::vector<float> renderSharpnessView(const SceneStages& stages, int width, int height) {
  std::vector<float> rgb(static_cast<size_t>(width) * height * 3, 0.0f);
  const Camera camera = makeCamera(stages.scene.camera, width, height);
  const auto& sharpness = stages.strands->sharpness;
  std::vector<double> maxS(sharpness.size(), 0.0);
  for (size_t m = 0; m < sharpness.size(); ++m)
    if (sharpness[m] && !sharpness[m]->sharpness.empty())
      maxS[m] = *std::max_element(sharpness[m]->sharpness.begin(), sharpness[m]->sharpness.end());
  tbb::parallel_for(0, height, [&](int y) {
    for (int x = 0; x < width; ++x) {
      const Ray ray = generateRay(camera, Vec2((x + 0.5) / width, (y + 0.5) / height), Vec2(0.5));
      const auto hit = stages.render->surfaces->intersect(ray);
      Vec3 colour(0.02);
      if (hit) {
        const uint32_t m = hit->mesh;
        const SurfaceSharpness* s = m < sharpness.size() ? sharpness[m].get() : nullptr;
        // Shade lightly by the view angle so the shape reads.
        const double shade = 0.35 + 0.65 * std::abs(glm::dot(hit->shadingNormal, ray.direction));
        if (s && maxS[m] > 0.0) {
          const TriangleMesh& mesh = *stages.geometry.meshes[m];
          const auto& t = mesh.triangles[hit->triangle];
          const Mat4 toWorld = stages.scene.meshes[m].transform.matrix();
          const Vec3 w = barycentric(hit->position, transformPoint(toWorld, mesh.positions[t[0]]),
                                     transformPoint(toWorld, mesh.positions[t[1]]),
                                     transformPoint(toWorld, mesh.positions[t[2]]));
          const double value = w.x * s->sharpness[t[0]] + w.y * s->sharpness[t[1]] + w.z * s->sharpness[t[2]];
          colour = viridis(value / maxS[m]) * shade;
        } else {
          colour = Vec3(0.5 * shade);
        }
      }
      float* px = &rgb[(static_cast<size_t>(y) * width + x) * 3];
      for (int c = 0; c < 3; ++c) px[c] = static_cast<float>(colour[c]);
    }
  });
  return rgb;
}

}  // namespace glow
