#include "scene/triangle_mesh.h"

#include "scene/transform.h"

namespace glow {

TriangleMesh transformed(const TriangleMesh& mesh, const Mat4& toWorld) {
  TriangleMesh out = mesh;
  for (Vec3& p : out.positions) p = transformPoint(toWorld, p);
  return out;
}

}  // namespace glow
