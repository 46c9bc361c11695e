#include "render/embree_scene.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "core/error.h"
#include "render/query_log.h"

namespace glow {

namespace {

void throwOnDeviceError(RTCDevice device, const char* what) {
  const RTCError err = rtcGetDeviceError(device);
  if (err != RTC_ERROR_NONE)
    throw GlowError(std::string("Embree: ") + what + " failed (RTCError " + std::to_string(static_cast<int>(err)) + ")");
}

}  // namespace

RTCDevice embreeDevice() {
  static RTCDevice device = [] {
    RTCDevice d = rtcNewDevice(nullptr);
    if (!d) throw GlowError("Embree: cannot create a device");
    return d;
  }();
  return device;
}

std::vector<Vec3f> smoothCornerNormals(const TriangleMesh& mesh, double creaseAngleDeg) {
  const size_t nf = mesh.triangles.size();
  std::vector<Vec3> faceNormal(nf);
  std::vector<std::vector<uint32_t>> facesAt(mesh.positions.size());
  for (size_t f = 0; f < nf; ++f) {
    const Vec3 n = faceAreaNormal(mesh, f);
    const double len = glm::length(n);
    faceNormal[f] = len > 0.0 ? n / len : Vec3(0.0);
    for (uint32_t v : mesh.triangles[f]) facesAt[v].push_back(static_cast<uint32_t>(f));
  }
  // Angle at vertex slot c of face f: the Thurmer-Wuthrich weight, independent of tessellation.
  auto cornerAngle = [&](size_t f, int c) {
    const auto& t = mesh.triangles[f];
    const Vec3 a = mesh.positions[t[(c + 1) % 3]] - mesh.positions[t[c]];
    const Vec3 b = mesh.positions[t[(c + 2) % 3]] - mesh.positions[t[c]];
    const double la = glm::length(a), lb = glm::length(b);
    if (la == 0.0 || lb == 0.0) return 0.0;
    return std::acos(std::clamp(glm::dot(a, b) / (la * lb), -1.0, 1.0));
  };
  const double cosCrease = std::cos(glm::radians(creaseAngleDeg));
  std::vector<Vec3f> corners(3 * nf);
  for (size_t f = 0; f < nf; ++f) {
    for (int c = 0; c < 3; ++c) {
      const uint32_t v = mesh.triangles[f][c];
      Vec3 sum(0.0);
      for (uint32_t g : facesAt[v]) {
        if (glm::dot(faceNormal[g], faceNormal[f]) < cosCrease) continue;
        int slot = 0;
        while (mesh.triangles[g][slot] != v) ++slot;
        sum += cornerAngle(g, slot) * faceNormal[g];
      }
      const double len = glm::length(sum);
      corners[3 * f + c] = Vec3f(len > 0.0 ? sum / len : faceNormal[f]);
    }
  }
  return corners;
}

EmbreeScene::EmbreeScene(std::span<const TriangleMesh> worldMeshes) {
  RTCDevice device = embreeDevice();
  scene_ = rtcNewScene(device);
  rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_HIGH);
  cornerNormals_.reserve(worldMeshes.size());
  for (size_t m = 0; m < worldMeshes.size(); ++m) {
    const TriangleMesh& mesh = worldMeshes[m];
    cornerNormals_.push_back(smoothCornerNormals(mesh, kCreaseAngleDeg));
    if (mesh.triangles.empty()) continue;
    RTCGeometry geom = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
    auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), mesh.positions.size()));
    auto* indices = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
        geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), mesh.triangles.size()));
    throwOnDeviceError(device, "allocating geometry buffers");
    for (size_t i = 0; i < mesh.positions.size(); ++i)
      for (int k = 0; k < 3; ++k) vertices[3 * i + k] = static_cast<float>(mesh.positions[i][k]);
    for (size_t i = 0; i < mesh.triangles.size(); ++i)
      for (int k = 0; k < 3; ++k) indices[3 * i + k] = mesh.triangles[i][k];
    rtcCommitGeometry(geom);
    rtcAttachGeometryByID(scene_, geom, static_cast<unsigned>(m));
    rtcReleaseGeometry(geom);
  }
  rtcCommitScene(scene_);
  throwOnDeviceError(device, "building the BVH");
}

EmbreeScene::~EmbreeScene() {
  if (scene_) rtcReleaseScene(scene_);
}

namespace {
thread_local uint64_t raysTraced = 0;
}  // namespace

uint64_t EmbreeScene::raysTracedByThisThread() { return raysTraced; }

RTCRayHit toEmbreeRayHit(const Ray& ray, double tfar) {
  RTCRayHit rh{};
  rh.ray.org_x = static_cast<float>(ray.origin.x);
  rh.ray.org_y = static_cast<float>(ray.origin.y);
  rh.ray.org_z = static_cast<float>(ray.origin.z);
  rh.ray.dir_x = static_cast<float>(ray.direction.x);
  rh.ray.dir_y = static_cast<float>(ray.direction.y);
  rh.ray.dir_z = static_cast<float>(ray.direction.z);
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = std::isinf(tfar) ? std::numeric_limits<float>::infinity()
                                 : std::nextafter(static_cast<float>(tfar), std::numeric_limits<float>::infinity());
  rh.ray.mask = 0xffffffffu;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rh;
}

std::optional<SurfaceHit> EmbreeScene::intersect(const Ray& ray) const {
  ++raysTraced;
  recordRayQuery(RayQuery::SurfaceClosestHit, ray);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh = toEmbreeRayHit(ray, ray.tMax);
  rtcIntersect1(scene_, &context, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return std::nullopt;

  SurfaceHit hit;
  hit.t = rh.ray.tfar;
  hit.position = ray.at(hit.t);
  hit.mesh = rh.hit.geomID;
  hit.triangle = rh.hit.primID;
  // Embree's unnormalised Ng points out of the counter-clockwise side, as faceAreaNormal does.
  hit.geometricNormal = glm::normalize(Vec3(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z));
  const Vec3f* n = &cornerNormals_[hit.mesh][3 * static_cast<size_t>(hit.triangle)];
  const double u = rh.hit.u, v = rh.hit.v;
  const Vec3 shading = (1.0 - u - v) * Vec3(n[0]) + u * Vec3(n[1]) + v * Vec3(n[2]);
  const double len = glm::length(shading);
  hit.shadingNormal = len > 0.0 ? shading / len : hit.geometricNormal;
  if (glm::dot(hit.shadingNormal, hit.geometricNormal) < 0.0) hit.shadingNormal = hit.geometricNormal;
  return hit;
}

bool EmbreeScene::occluded(const Ray& ray) const {
  ++raysTraced;
  recordRayQuery(RayQuery::SurfaceAnyHit, ray);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRay r = toEmbreeRayHit(ray, ray.tMax).ray;
  rtcOccluded1(scene_, &context, &r);
  return r.tfar < 0.0f;  // Embree sets tfar to -inf on a hit
}

}  // namespace glow
