#include "io/mesh_readers/mesh_builder.h"

#include <algorithm>

#include "core/memory_budget.h"

namespace glow {

void MeshBuilder::requireFor(uint64_t vertices, uint64_t triangles) const {
  requireMemory(addBytes(bytesFor(vertices, kMeshBytesPerVertex), bytesFor(triangles, kMeshBytesPerTriangle)),
                name_ + ": a mesh of " + std::to_string(vertices) + " vertices and " + std::to_string(triangles) +
                    " triangles");
}

void MeshBuilder::reserve(uint64_t vertices, uint64_t triangles) {
  requireFor(vertices, triangles);
  mesh_.positions.reserve(vertices);
  mesh_.triangles.reserve(triangles);
}

void MeshBuilder::addVertex(const Vec3& p) {
  auto& v = mesh_.positions;
  if (v.size() == v.capacity()) {
    const uint64_t next = std::max<uint64_t>(1024, 2 * v.capacity());
    requireFor(next, mesh_.triangles.size());
    v.reserve(next);
  }
  v.push_back(p);
}

void MeshBuilder::addPolygon(std::span<const uint32_t> corners) {
  auto& t = mesh_.triangles;
  const size_t added = corners.size() - 2;
  if (t.size() + added > t.capacity()) {
    const uint64_t next = std::max<uint64_t>({uint64_t(1024), 2 * t.capacity(), t.size() + added});
    requireFor(mesh_.positions.size(), next);
    t.reserve(next);
  }
  for (size_t i = 1; i + 1 < corners.size(); ++i) t.push_back({corners[0], corners[i], corners[i + 1]});
}

}  // namespace glow
