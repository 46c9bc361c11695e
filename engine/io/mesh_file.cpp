#include "io/mesh_file.h"

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/file_access.h"
#include "io/mesh_readers/mesh_readers.h"

namespace glow {

TriangleMesh loadMeshFile(const std::string& path) {
  const std::optional<MeshFormat> format = meshFormatOf(path);
  if (!format)
    failPath(path, "unsupported mesh format \"" + displayPath(std::filesystem::path(path).extension().string()) +
                       "\" (allowed: " + kMeshExtensions + ")");
  const std::string bytes = readRegularFile(path, kMaxMeshBytes, "mesh file");
  TriangleMesh mesh = parseMesh(*format, bytes, path);
  if (mesh.triangles.empty()) mesh.warnings.push_back(displayPath(path) + ": the mesh has no faces");
  return mesh;
}

void writeColouredPly(const std::string& path, const TriangleMesh& mesh, const std::vector<Vec3>& colours,
                      const std::string& scalarName, const std::vector<double>& scalars) {
  writeFileAtomically(path, [&](std::ostream& out) {
    out.precision(9);
    out << "ply\nformat ascii 1.0\ncomment written by glow\n";
    out << "element vertex " << mesh.positions.size() << "\n";
    out << "property float x\nproperty float y\nproperty float z\n";
    out << "property uchar red\nproperty uchar green\nproperty uchar blue\n";
    out << "property float " << scalarName << "\n";
    out << "element face " << mesh.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
    auto byte = [](double c) { return static_cast<int>(std::lround(255.0 * std::clamp(c, 0.0, 1.0))); };
    for (size_t i = 0; i < mesh.positions.size(); ++i) {
      const Vec3& p = mesh.positions[i];
      out << p.x << ' ' << p.y << ' ' << p.z << ' ' << byte(colours[i].x) << ' ' << byte(colours[i].y) << ' '
          << byte(colours[i].z) << ' ' << scalars[i] << '\n';
    }
    for (const auto& t : mesh.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  });
}

}  // namespace glow
