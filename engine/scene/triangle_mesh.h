#pragma once
// An indexed triangle mesh in object space: the geometry every stage reads. Polygons are fanned
// into triangles on load; fanning a planar polygon adds no sharpness (all its normals agree).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/math.h"

namespace glow {

struct TriangleMesh {
  std::vector<Vec3> positions;
  std::vector<std::array<uint32_t, 3>> triangles;
  // What loading had to repair or skip (dropped faces, ...), shown to the user, never silent.
  std::vector<std::string> warnings;
};

// Unnormalised face normal (x1-x0) x (x2-x0): its length is twice the triangle's area.
inline Vec3 faceAreaNormal(const TriangleMesh& m, size_t face) {
  const auto& t = m.triangles[face];
  const Vec3& a = m.positions[t[0]];
  return glm::cross(m.positions[t[1]] - a, m.positions[t[2]] - a);
}

// The mesh in world space. A transform with negative determinant mirrors the mesh, which would
// turn every face normal inwards: its triangles are re-wound so normals stay outward. Every
// world-space user (the surfaces' BVH, the strands' sharpness and growth direction, the proxy
// view) goes through here, so they agree about which side is out.
TriangleMesh transformed(const TriangleMesh& mesh, const Mat4& toWorld);

}  // namespace glow
