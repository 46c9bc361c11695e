#pragma once
// The scene's surfaces in an Embree 3 BVH: every mesh in world space as one triangle geometry
// (positions narrowed to float, as Embree needs), closest-hit and any-hit queries for single
// rays. Shading normals are interpolated from per-corner normals that average the faces around a
// vertex within a crease angle, so a 48-segment tube refracts like a cylinder while the
// chamfers of a box stay sharp.
#include <embree3/rtcore.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "render/ray.h"
#include "scene/triangle_mesh.h"

namespace glow {

// The process's Embree device (one thread pool, shared with TBB). Created on first use.
RTCDevice embreeDevice();

// A ray in Embree's single-precision form: origin and direction narrowed to float, the interval
// [0, tfar] with tfar rounded up (a float query never stops short of the double ray's end),
// every mask bit, no hit yet. The one conversion the surface and glow BVHs and the benchmarks use.
RTCRayHit toEmbreeRayHit(const Ray& ray, double tfar);

struct SurfaceHit {
  double t = 0.0;
  Vec3 position{0.0};
  Vec3 geometricNormal{0.0};  // unit, from the winding (outward for the procedural meshes)
  Vec3 shadingNormal{0.0};    // unit, on the same side as the geometric normal
  uint32_t mesh = 0;          // index into the meshes the scene was built from
  uint32_t triangle = 0;
};

class EmbreeScene {
 public:
  // Faces between which the normal turns by less than this are smoothed (degrees).
  static constexpr double kCreaseAngleDeg = 30.0;

  explicit EmbreeScene(std::span<const TriangleMesh> worldMeshes);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  std::optional<SurfaceHit> intersect(const Ray& ray) const;
  // True when any surface lies on the ray in (0, ray.tMax).
  bool occluded(const Ray& ray) const;

  RTCScene handle() const { return scene_; }  // raw access for the ray-rate benchmark

  // Rays (intersect and occluded queries) the calling thread has traced through any
  // EmbreeScene so far: the renderer's ray count per pass, against the raw Embree rate.
  static uint64_t raysTracedByThisThread();

 private:
  RTCScene scene_ = nullptr;
  std::vector<std::vector<Vec3f>> cornerNormals_;  // per mesh, 3 per triangle
};

// Per-corner normals of a mesh (3 per triangle), exposed for the tests.
std::vector<Vec3f> smoothCornerNormals(const TriangleMesh& mesh, double creaseAngleDeg);

}  // namespace glow
