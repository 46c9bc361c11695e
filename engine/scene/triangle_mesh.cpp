#include "scene/triangle_mesh.h"

#include <utility>

#include "scene/transform.h"

namespace glow {

TriangleMesh transformed(const TriangleMesh& mesh, const Mat4& toWorld) {
  TriangleMesh out = mesh;
  for (Vec3& p : out.positions) p = transformPoint(toWorld, p);
  if (glm::determinant(Mat3(toWorld)) < 0.0)
    for (auto& t : out.triangles) std::swap(t[1], t[2]);
  return out;
}

}  // namespace glow
