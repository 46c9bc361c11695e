#pragma once
// What every mesh reader builds its TriangleMesh with. Memory is checked before it is taken
// (core/memory_budget.h): a header's declared counts in reserve(), and every growth of the
// arrays of a format without counts (OBJ), so no file can make a reader allocate past the budget.
#include <cstdint>
#include <span>
#include <string>

#include "scene/triangle_mesh.h"

namespace glow {

// What one vertex and one triangle cost through the pipeline, not only in TriangleMesh: the
// world-space copy, sharpness, normals and adjacency of the strand stage, and the Embree BVH.
// Measured with bench/mesh_memory (docs/testing.md "Resource limits").
inline constexpr uint64_t kMeshBytesPerVertex = 200;
inline constexpr uint64_t kMeshBytesPerTriangle = 200;

class MeshBuilder {
 public:
  explicit MeshBuilder(std::string name) : name_(std::move(name)) {}

  // The sizes a header declares, after the reader checked them against the file's size.
  void reserve(uint64_t vertices, uint64_t triangles);
  void addVertex(const Vec3& p);
  size_t vertexCount() const { return mesh_.positions.size(); }
  // Fans a polygon whose corners the reader has validated (at least 3, each < vertexCount()).
  void addPolygon(std::span<const uint32_t> corners);
  void warn(const std::string& message) { mesh_.warnings.push_back(message); }
  TriangleMesh take() { return std::move(mesh_); }

 private:
  void requireFor(uint64_t vertices, uint64_t triangles) const;
  std::string name_;
  TriangleMesh mesh_;
};

}  // namespace glow
